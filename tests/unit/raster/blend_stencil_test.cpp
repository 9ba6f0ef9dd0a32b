// Blending, logic op, stencil and alpha test arithmetic. Blending is checked against a plain
// double-precision reference (within one unit) and against llvmpipe's measured rounding exactly.

#include "raster/blend.h"
#include "raster/fragment_ops.h"
#include "raster/stencil.h"
#include "test_framebuffer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace swgl::raster {
namespace {

using test::TestFramebuffer;
using test::vertex;

TEST(Blend, MultiplyIsWithinOneOfExactAndMatchesMesaCases) {
    for (unsigned a = 0; a < 256; ++a) {
        for (unsigned b = 0; b < 256; ++b) {
            const double exact = a * b / 255.0;
            ASSERT_LE(std::fabs(multiplyUnorm8(a, b) - exact), 0.51) << a << " * " << b;
        }
        EXPECT_EQ(multiplyUnorm8(a, 255), a); // one is exact
        EXPECT_EQ(multiplyUnorm8(a, 0), 0);
    }
    // Measured on Mesa 22 llvmpipe: DST_COLOR * 208 with dst 236 gives 192, not the rounded 193.
    EXPECT_EQ(multiplyUnorm8(208, 236), 192);
    EXPECT_EQ(multiplyUnorm8(191, 253), 189);
}

uint8_t blendOne(BlendState blend, const uint8_t src[4], const uint8_t dst[4], int channel) {
    uint8_t color[4] = {src[0], src[1], src[2], src[3]};
    blend.enabled = true;
    blendPixel(blend, dst, color);
    return color[channel];
}

TEST(Blend, EquationsAgainstDoubleReference) {
    std::srand(7);
    BlendState blend;
    blend.srcRGB = blend.srcAlpha = BlendFactor::SrcAlpha;
    blend.dstRGB = blend.dstAlpha = BlendFactor::OneMinusSrcAlpha;
    for (int i = 0; i < 2000; ++i) {
        const uint8_t src[4] = {uint8_t(std::rand()), uint8_t(std::rand()), uint8_t(std::rand()),
                                uint8_t(std::rand())};
        const uint8_t dst[4] = {uint8_t(std::rand()), uint8_t(std::rand()), uint8_t(std::rand()),
                                uint8_t(std::rand())};
        const double s = src[0] / 255.0, d = dst[0] / 255.0, as = src[3] / 255.0;
        const double reference[5] = {std::min(1.0, s * as + d * (1 - as)),
                                     std::max(0.0, s * as - d * (1 - as)),
                                     std::max(0.0, d * (1 - as) - s * as), std::min(s, d), std::max(s, d)};
        for (int e = 0; e < 5; ++e) {
            blend.equationRGB = blend.equationAlpha = BlendEquation(e);
            // Two rounded products: at most one unit from the exact value.
            EXPECT_LE(std::fabs(blendOne(blend, src, dst, 0) - reference[e] * 255.0), 1.01)
                << "equation " << e;
        }
    }
}

TEST(Blend, FactorsIncludingConstantAndSaturate) {
    const uint8_t src[4] = {200, 100, 50, 100};
    const uint8_t dst[4] = {10, 20, 30, 200};
    BlendState blend;
    blend.constantColor[0] = 51;
    blend.constantColor[3] = 153;
    blend.srcRGB = blend.srcAlpha = BlendFactor::SrcAlphaSaturate; // min(100, 255 - 200) = 55; alpha: 1
    blend.dstRGB = blend.dstAlpha = BlendFactor::Zero;
    EXPECT_EQ(blendOne(blend, src, dst, 0), multiplyUnorm8(200, 55));
    EXPECT_EQ(blendOne(blend, src, dst, 3), 100);
    blend.srcRGB = BlendFactor::ConstantColor;
    blend.dstRGB = BlendFactor::OneMinusConstantAlpha;
    EXPECT_EQ(blendOne(blend, src, dst, 0), multiplyUnorm8(200, 51) + multiplyUnorm8(10, 102));
    blend.srcRGB = BlendFactor::One;
    blend.dstRGB = BlendFactor::One;
    const uint8_t bright[4] = {250, 0, 0, 0};
    EXPECT_EQ(blendOne(blend, bright, dst, 0), 255); // saturates
}

TEST(LogicOp, AllSixteenOps) {
    const uint8_t s = 0xCA, d = 0x5C;
    const uint8_t expected[16] = {0x00,
                                  uint8_t(s & d),
                                  uint8_t(s & ~d),
                                  s,
                                  uint8_t(~s & d),
                                  d,
                                  uint8_t(s ^ d),
                                  uint8_t(s | d),
                                  uint8_t(~(s | d)),
                                  uint8_t(~(s ^ d)),
                                  uint8_t(~d),
                                  uint8_t(s | ~d),
                                  uint8_t(~s),
                                  uint8_t(~s | d),
                                  uint8_t(~(s & d)),
                                  0xFF};
    for (int op = 0; op < 16; ++op) {
        uint8_t color[4] = {s, s, s, s};
        const uint8_t dst[4] = {d, d, d, d};
        applyLogicOp(LogicOp(op), dst, color);
        EXPECT_EQ(color[0], expected[op]) << "op " << op;
    }
}

TEST(Stencil, OpsSaturateOrWrapAndHonourWriteMask) {
    StencilState stencil;
    stencil.ref = 0x42;
    EXPECT_EQ(applyStencilOp(stencil, StencilOp::Incr, 255), 255);
    EXPECT_EQ(applyStencilOp(stencil, StencilOp::IncrWrap, 255), 0);
    EXPECT_EQ(applyStencilOp(stencil, StencilOp::Decr, 0), 0);
    EXPECT_EQ(applyStencilOp(stencil, StencilOp::DecrWrap, 0), 255);
    EXPECT_EQ(applyStencilOp(stencil, StencilOp::Invert, 0x0F), 0xF0);
    EXPECT_EQ(applyStencilOp(stencil, StencilOp::Replace, 7), 0x42);
    EXPECT_EQ(applyStencilOp(stencil, StencilOp::Zero, 7), 0);
    EXPECT_EQ(applyStencilOp(stencil, StencilOp::Keep, 7), 7);
    stencil.writeMask = 0x0F;
    EXPECT_EQ(applyStencilOp(stencil, StencilOp::Replace, 0xF0), 0xF2);
}

TEST(Stencil, ReferenceOnTheLeftThroughTheValueMask) {
    StencilState stencil;
    stencil.ref = 0x13;
    stencil.valueMask = 0x0F;
    stencil.func = CompareFunc::Less; // 3 < (stored & 15)
    EXPECT_TRUE(stencilTestPasses(stencil, 0x04));
    EXPECT_FALSE(stencilTestPasses(stencil, 0xF3));
    stencil.func = CompareFunc::Equal;
    EXPECT_TRUE(stencilTestPasses(stencil, 0xA3));
}

TEST(Stencil, DepthResultChoosesTheOperation) {
    TestFramebuffer fb(4, 1);
    RasterState state;
    state.depthTest = true;
    state.stencil.enabled = true;
    state.stencil.func = CompareFunc::Equal;
    state.stencil.ref = 1;
    state.stencil.fail = StencilOp::Invert;
    state.stencil.depthFail = StencilOp::DecrWrap;
    state.stencil.depthPass = StencilOp::IncrWrap;
    fb.stencil = {1, 1, 0, 1};
    fb.depth = {0xFFFFFF, 0, 0xFFFFFF, 0xFFFFFF};
    for (int x = 0; x < 3; ++x)
        writeFragment(state, fb.view(), {x, 0, 0x800000, vertex(0, 0).varyings});
    EXPECT_EQ(fb.stencil[0], 2);   // stencil and depth pass
    EXPECT_EQ(fb.stencil[1], 0);   // depth fails
    EXPECT_EQ(fb.stencil[2], 255); // stencil fails: inverted, colour untouched
    EXPECT_TRUE(fb.lit(0, 0));
    EXPECT_FALSE(fb.lit(1, 0) || fb.lit(2, 0) || fb.lit(3, 0));
}

TEST(AlphaTest, ComparesFloatAlphaWithReference) {
    TestFramebuffer fb(2, 1);
    RasterState state;
    state.alphaTest = true;
    state.alphaFunc = CompareFunc::Greater;
    state.alphaRef = 0.5f;
    const RasterVertex transparent = vertex(0, 0, 0.5f, 1, 1, 1, 0.5f);
    const RasterVertex opaque = vertex(0, 0, 0.5f, 1, 1, 1, 0.75f);
    writeFragment(state, fb.view(), {0, 0, 0, transparent.varyings});
    writeFragment(state, fb.view(), {1, 0, 0, opaque.varyings});
    EXPECT_FALSE(fb.lit(0, 0));
    EXPECT_TRUE(fb.lit(1, 0));
}

} // namespace
} // namespace swgl::raster
