// Fragment operations, clears and the conversions, with values measured on Mesa 22 llvmpipe.

#include "raster/fixed_point.h"
#include "raster/fragment_ops.h"
#include "raster/raster.h"
#include "test_framebuffer.h"

#include <gtest/gtest.h>

namespace swgl::raster::test {
namespace {

void fillAll(const RasterState& s, TestFramebuffer& fb, float z, float r = 1, float g = 1, float b = 1,
             float a = 1) {
    const float w = float(fb.width), h = float(fb.height);
    fillTriangle(s, fb, vertex(0, 0, z, r, g, b, a), vertex(w, 0, z, r, g, b, a),
                 vertex(w, h, z, r, g, b, a));
    fillTriangle(s, fb, vertex(0, 0, z, r, g, b, a), vertex(w, h, z, r, g, b, a),
                 vertex(0, h, z, r, g, b, a));
}

TEST(Conversion, ColourRoundsProductToNearestEven) {
    EXPECT_EQ(floatToUnorm8(0.0f), 0);
    EXPECT_EQ(floatToUnorm8(1.0f), 255);
    EXPECT_EQ(floatToUnorm8(0.5f / 255.0f), 0); // Mesa: 0.5 exactly rounds to even 0
    EXPECT_EQ(floatToUnorm8(1.5f / 255.0f), 2); // Mesa: 1.5 -> 2
    EXPECT_EQ(floatToUnorm8(2.5f / 255.0f), 2); // Mesa: 2.5 -> 2
    EXPECT_EQ(floatToUnorm8(0.5f), 128);        // 127.5 -> 128
    EXPECT_EQ(floatToUnorm8(-3.0f), 0);
    EXPECT_EQ(floatToUnorm8(7.0f), 255);
}

TEST(Conversion, DepthMatchesLlvmpipeZ24) {
    // Raw Z24_UNORM_S8_UINT values read back from Mesa's depth buffer.
    EXPECT_EQ(depthToUnorm24(0.0f), 0u);
    EXPECT_EQ(depthToUnorm24(1.0f), 0xFFFFFFu);
    EXPECT_EQ(depthToUnorm24(0.5f), 0x800000u);
    EXPECT_EQ(depthToUnorm24(0x1p-24f), 1u);
    EXPECT_EQ(depthToUnorm24(1.0f - 0x1p-24f), 0xFFFFFEu);
    // Mesa stores 7120880 for this depth; a double-precision product would give 7120881.
    EXPECT_EQ(depthToUnorm24(0.42443758249282837f), 7120880u);
    EXPECT_EQ(depthToUnorm24(1.5f), 0xFFFFFFu);
    EXPECT_EQ(depthToUnorm24(-0.5f), 0u);
}

TEST(DepthTest, AllEightFunctionsAgainstEqualLessAndGreater) {
    struct Case {
        CompareFunc func;
        bool passLess, passEqual, passGreater;
    };
    const Case cases[] = {
        {CompareFunc::Never, false, false, false},      {CompareFunc::Less, true, false, false},
        {CompareFunc::Equal, false, true, false},       {CompareFunc::LessEqual, true, true, false},
        {CompareFunc::Greater, false, false, true},     {CompareFunc::NotEqual, true, false, true},
        {CompareFunc::GreaterEqual, false, true, true}, {CompareFunc::Always, true, true, true},
    };
    for (const Case& c : cases) {
        const std::pair<float, bool> probes[] = {
            {0.25f, c.passLess}, {0.5f, c.passEqual}, {0.75f, c.passGreater}};
        for (auto [z, expected] : probes) {
            TestFramebuffer fb(4, 4);
            RasterState s;
            s.depthTest = true;
            s.depthFunc = CompareFunc::Always;
            fillAll(s, fb, 0.5f, 0, 0, 0, 0);
            s.depthFunc = c.func;
            fillAll(s, fb, z);
            EXPECT_EQ(fb.lit(1, 1), expected) << int(c.func) << " z=" << z;
            EXPECT_EQ(fb.depthAt(1, 1), expected ? depthToUnorm24(z) : 0x800000u);
        }
    }
}

TEST(DepthTest, WriteMaskAndDisabledTestLeaveDepthAlone) {
    TestFramebuffer fb(4, 4);
    RasterState s;
    fillAll(s, fb, 0.25f); // test disabled: no depth write (GL 1.5 4.1.6)
    EXPECT_EQ(fb.depthAt(0, 0), 0xFFFFFFu);
    s.depthTest = true;
    s.depthWrite = false;
    fillAll(s, fb, 0.25f, 0, 1, 0, 1);
    EXPECT_EQ(fb.depthAt(0, 0), 0xFFFFFFu);
    EXPECT_EQ(fb.pixel(0, 0)[1], 255);
    s.depthWrite = true;
    fillAll(s, fb, 0.25f);
    EXPECT_EQ(fb.depthAt(0, 0), depthToUnorm24(0.25f));
}

TEST(DepthTest, InterpolatesLinearlyInWindowSpace) {
    TestFramebuffer fb(8, 8);
    RasterState s;
    s.depthTest = true;
    s.depthFunc = CompareFunc::Always;
    RasterVertex a = vertex(0, 0, 0.0f), b = vertex(8, 0, 1.0f), c = vertex(0, 8, 0.0f);
    a.invW = 1.0f, b.invW = 0.1f, c.invW = 1.0f; // w must not affect depth
    fillTriangle(s, fb, a, b, c);
    EXPECT_EQ(fb.depthAt(3, 1), depthToUnorm24(3.5f / 8.0f));
}

TEST(Varyings, PerspectiveCorrectAndFlat) {
    TestFramebuffer fb(8, 8);
    RasterState s;
    // Red goes 0 -> 1 from x = 0 to 8, with w = 1 at the left and w = 3 at the right.
    RasterVertex a = vertex(0, 0, 0.5f, 0), b = vertex(8, 0, 0.5f, 1), c = vertex(0, 8, 0.5f, 0);
    b.invW = 1.0f / 3.0f;
    fillTriangle(s, fb, a, b, c);
    // At screen fraction t = 4.5/8, perspective-correct red is (t/3) / ((1-t) + t/3).
    const float t = 4.5f / 8.0f, red = (t / 3) / ((1 - t) + t / 3);
    EXPECT_NEAR(fb.pixel(4, 0)[0], red * 255.0f, 0.51f);
    s.perspectiveCorrect = false;
    fillTriangle(s, fb, a, b, c);
    EXPECT_NEAR(fb.pixel(4, 0)[0], t * 255.0f, 0.51f);
    s.flatShading = true;
    const RasterVertex provoking = vertex(0, 0, 0.5f, 0.2f, 0.4f, 0.6f, 0.8f);
    drawTriangle(s, fb.view(), a, b, c, provoking);
    EXPECT_EQ(fb.pixel(4, 0)[0], floatToUnorm8(0.2f));
    EXPECT_EQ(fb.pixel(1, 1)[3], floatToUnorm8(0.8f));
}

TEST(Scissor, LimitsTrianglesAndClears) {
    TestFramebuffer fb(16, 16);
    RasterState s;
    s.scissorTest = true;
    s.scissor = {3, 4, 5, 6};
    fillAll(s, fb, 0.5f);
    EXPECT_EQ(fb.litCount(), 30);
    EXPECT_TRUE(fb.lit(3, 4));
    EXPECT_TRUE(fb.lit(7, 9));
    EXPECT_FALSE(fb.lit(8, 9));
    EXPECT_FALSE(fb.lit(7, 10));
    const uint8_t blue[4] = {0, 0, 255, 255};
    s.scissor = {-5, -5, 7, 7};
    clearColor(s, fb.view(), blue);
    EXPECT_EQ(fb.pixel(1, 1)[2], 255);
    EXPECT_EQ(fb.pixel(2, 2)[2], 0);
    s.scissor = {0, 0, 2147483647, 2147483647}; // x + width overflows int: must not wrap
    clearDepth(s, fb.view(), 0x123456);
    EXPECT_EQ(fb.depthAt(15, 15), 0x123456u);
}

TEST(Masks, ColourMaskPerChannelForDrawsAndClears) {
    TestFramebuffer fb(4, 4);
    RasterState s;
    s.colorWrite[1] = false;
    s.colorWrite[3] = false;
    fillAll(s, fb, 0.5f, 0.2f, 0.4f, 0.6f, 0.8f);
    EXPECT_EQ(fb.pixel(2, 2)[0], floatToUnorm8(0.2f));
    EXPECT_EQ(fb.pixel(2, 2)[1], 0);
    EXPECT_EQ(fb.pixel(2, 2)[2], floatToUnorm8(0.6f));
    EXPECT_EQ(fb.pixel(2, 2)[3], 0);
    const uint8_t grey[4] = {9, 9, 9, 9};
    clearColor(s, fb.view(), grey);
    EXPECT_EQ(fb.pixel(0, 0)[0], 9);
    EXPECT_EQ(fb.pixel(0, 0)[1], 0);
}

TEST(Clear, StencilHonoursWriteMaskAndDepthKeepsHighBits) {
    TestFramebuffer fb(4, 4);
    RasterState s;
    fb.stencil.assign(16, 0xF0);
    clearStencil(s, fb.view(), 0x0F, 0x3C);
    EXPECT_EQ(fb.stencil[5], 0xCC);
    fb.depth.assign(16, 0xAB000000u);
    clearDepth(s, fb.view(), 0xFFFFFF);
    EXPECT_EQ(fb.depth[5], 0xABFFFFFFu);
}

TEST(Framebuffer, NullBuffersAreSkipped) {
    RasterState s;
    s.depthTest = true;
    FramebufferView fb{8, 8, nullptr, nullptr, nullptr};
    drawTriangle(s, fb, vertex(0, 0), vertex(8, 0), vertex(0, 8), vertex(0, 0));
    drawLine(s, fb, vertex(0, 0), vertex(8, 8), vertex(0, 0));
    drawPoint(s, fb, vertex(1, 1));
    const uint8_t rgba[4] = {1, 2, 3, 4};
    clearColor(s, fb, rgba);
    clearDepth(s, fb, 0);
    clearStencil(s, fb, 0, 0xFF);
    SUCCEED();
}

} // namespace
} // namespace swgl::raster::test
