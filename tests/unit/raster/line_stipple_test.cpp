// Line stipple (line_stipple.cpp): the pattern bit rule, and rows of pixels measured on Mesa 22
// llvmpipe (libOSMesa.so.8) for lines and a strip.
#include "raster/line_stipple.h"
#include "test_framebuffer.h"

#include <gtest/gtest.h>

#include <string>

namespace swgl::raster::test {
namespace {

std::string row(const TestFramebuffer& fb, int y) {
    std::string s;
    for (int x = 0; x < fb.width; ++x)
        s += fb.lit(x, y) ? '#' : '.';
    return s;
}

RasterState stippled(int factor, uint16_t pattern) {
    RasterState state;
    state.lineStipple = true;
    state.lineStippleFactor = factor;
    state.lineStipplePattern = pattern;
    return state;
}

TEST(LineStipple, BitRuleRepeatsEachBitFactorTimes) {
    EXPECT_TRUE(stippleBitSet(0, 0x0001, 1));
    EXPECT_FALSE(stippleBitSet(1, 0x0001, 1));
    EXPECT_TRUE(stippleBitSet(2, 0x0001, 3));
    EXPECT_FALSE(stippleBitSet(3, 0x0001, 3));
    EXPECT_TRUE(stippleBitSet(16, 0x0001, 1)); // the pattern repeats every 16 steps
    EXPECT_TRUE(stippleBitSet(15, 0x8000, 1));
}

TEST(LineStipple, HorizontalLinesMatchMesa) {
    TestFramebuffer fb(64, 16);
    drawLine(stippled(1, 0x0F0F), fb.view(), vertex(1.5f, 2.5f), vertex(62.5f, 2.5f), vertex(0, 0));
    EXPECT_EQ(row(fb, 2), ".####....####....####....####....####....####....####....####...");
    fb.clearColor();
    drawLine(stippled(3, 0x00FF), fb.view(), vertex(1.5f, 2.5f), vertex(62.5f, 2.5f), vertex(0, 0));
    EXPECT_EQ(row(fb, 2), ".########################........................#############..");
    fb.clearColor(); // drawn right to left, the pattern starts at the right end
    drawLine(stippled(1, 0x0F0F), fb.view(), vertex(62.5f, 9.5f), vertex(1.5f, 9.5f), vertex(0, 0));
    EXPECT_EQ(row(fb, 9), "...####....####....####....###.....####....####....####....####.");
}

TEST(LineStipple, CounterContinuesAlongAStrip) {
    // Mesa: strip (1.5, 2.5) - (10.5, 2.5) - (20.7, 2.5), pattern 0x0F0F: the second segment goes on
    // where the first (9 steps) stopped.
    TestFramebuffer fb(32, 4);
    const RasterState state = stippled(1, 0x0F0F);
    int counter = 0;
    drawLine(state, fb.view(), vertex(1.5f, 2.5f), vertex(10.5f, 2.5f), vertex(0, 0), &counter);
    EXPECT_EQ(counter, 9);
    drawLine(state, fb.view(), vertex(10.5f, 2.5f), vertex(20.7f, 2.5f), vertex(0, 0), &counter);
    EXPECT_EQ(counter, 20);
    EXPECT_EQ(row(fb, 2), ".####....####....###............");
}

TEST(LineStipple, DisabledStippleDrawsTheWholeLineAndKeepsTheCounter) {
    TestFramebuffer fb(16, 4);
    RasterState state = stippled(1, 0x0000);
    state.lineStipple = false;
    int counter = 5;
    drawLine(state, fb.view(), vertex(0.5f, 1.5f), vertex(15.5f, 1.5f), vertex(0, 0), &counter);
    EXPECT_EQ(fb.litCount(), 15);
    EXPECT_EQ(counter, 5);
}

TEST(LineStipple, VerticalLineStepsAlongY) {
    // Mesa: (5.5, 0.5) - (5.5, 15.5) with 0x0F0F lights rows 0-3 and 8-11.
    TestFramebuffer fb(8, 16);
    drawLine(stippled(1, 0x0F0F), fb.view(), vertex(5.5f, 0.5f), vertex(5.5f, 15.5f), vertex(0, 0));
    for (int y = 0; y < 15; ++y)
        EXPECT_EQ(fb.lit(5, y), (y & 4) == 0) << "row " << y;
}

} // namespace
} // namespace swgl::raster::test
