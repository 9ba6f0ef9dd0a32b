// Framebuffer's two colour buffers: the swap trades storages and the back mirrors the front until it
// is written, so reads, partial writes and whole clears must all see the back's true content.

#include "context/framebuffer.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using swgl::context::ColorBuffer;
using swgl::context::Framebuffer;

constexpr int kSide = 4;

void fill(Framebuffer& fb, ColorBuffer buffer, uint8_t value, bool replacesAll = false) {
    uint8_t* color = fb.writableColor(buffer, replacesAll);
    std::fill_n(color, kSide * kSide * 4, value);
}

uint8_t first(const Framebuffer& fb, ColorBuffer buffer) {
    return fb.colorRow(buffer, 0)[0];
}

Framebuffer doubleBuffered() {
    Framebuffer fb(kSide, kSide, 24, 8);
    fb.setDoubleBuffered(true);
    fb.setSeparateFront(true);
    return fb;
}

TEST(Framebuffer, SingleBufferedHasOneColourBuffer) {
    Framebuffer fb(kSide, kSide, 24, 8);
    EXPECT_FALSE(fb.hasSeparateFront());
    fill(fb, ColorBuffer::Front, 7);
    EXPECT_EQ(first(fb, ColorBuffer::Back), 7);
    EXPECT_TRUE(fb.frontChangedSinceShown());
    fb.swapBuffers(); // no back buffer of its own: nothing moves
    EXPECT_EQ(first(fb, ColorBuffer::Front), 7);
}

TEST(Framebuffer, SwapGivesTheFrontTheBackAndKeepsTheBack) {
    Framebuffer fb = doubleBuffered();
    fill(fb, ColorBuffer::Back, 1);
    EXPECT_EQ(first(fb, ColorBuffer::Front), 0);
    EXPECT_FALSE(fb.frontChangedSinceShown()); // back drawing is shown by the swap only
    fb.swapBuffers();
    EXPECT_EQ(first(fb, ColorBuffer::Front), 1);
    EXPECT_EQ(first(fb, ColorBuffer::Back), 1);
    fb.swapBuffers(); // nothing drawn since: still the same frame in both
    EXPECT_EQ(first(fb, ColorBuffer::Front), 1);
    EXPECT_EQ(first(fb, ColorBuffer::Back), 1);
}

TEST(Framebuffer, WritingAfterSwapStartsFromTheBacksContent) {
    Framebuffer fb = doubleBuffered();
    fill(fb, ColorBuffer::Back, 1);
    fb.swapBuffers();
    fill(fb, ColorBuffer::Back, 2);
    fb.swapBuffers(); // the storage the back gets back held 1, not 2
    uint8_t* back = fb.writableColor(ColorBuffer::Back);
    EXPECT_EQ(back[0], 2);
    EXPECT_EQ(first(fb, ColorBuffer::Front), 2);
}

TEST(Framebuffer, WholeClearAfterSwapLeavesTheFront) {
    Framebuffer fb = doubleBuffered();
    fill(fb, ColorBuffer::Back, 1);
    fb.swapBuffers();
    fill(fb, ColorBuffer::Back, 3, true);
    EXPECT_EQ(first(fb, ColorBuffer::Back), 3);
    EXPECT_EQ(first(fb, ColorBuffer::Front), 1);
}

TEST(Framebuffer, FrontDrawingAfterSwapKeepsTheBack) {
    Framebuffer fb = doubleBuffered();
    fill(fb, ColorBuffer::Back, 1);
    fb.swapBuffers();
    fb.markFrontShown();
    fill(fb, ColorBuffer::Front, 4);
    EXPECT_TRUE(fb.frontChangedSinceShown());
    EXPECT_EQ(first(fb, ColorBuffer::Front), 4);
    EXPECT_EQ(first(fb, ColorBuffer::Back), 1);
}

TEST(Framebuffer, DepthStencilRestoredInPlace) {
    Framebuffer fb = doubleBuffered();
    Framebuffer::DepthStencilCopy copy;
    fb.saveDepthStencil(copy);
    swgl::raster::FramebufferView view = fb.view();
    EXPECT_EQ(view.color, nullptr);
    view.depth[0] = 5;
    view.stencil[0] = 6;
    fb.restoreDepthStencil(copy);
    EXPECT_EQ(fb.depthRow(0)[0], 0xFFFFFFu);
    EXPECT_EQ(fb.stencilRow(0)[0], 0);
    EXPECT_EQ(fb.view().depth, view.depth);
}

} // namespace
