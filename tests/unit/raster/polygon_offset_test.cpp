// Polygon offset (polygon_offset.h): the factor/units rule and its use by drawTriangle, with values
// measured on Mesa 22 llvmpipe (libOSMesa.so.8, 24-bit depth).
#include "raster/polygon_offset.h"
#include "test_framebuffer.h"

#include <gtest/gtest.h>

namespace swgl::raster::test {
namespace {

// Depth is written only with the depth test on; GL_ALWAYS keeps every fragment.
RasterState depthWriting() {
    RasterState state;
    state.depthTest = true;
    state.depthFunc = CompareFunc::Always;
    return state;
}

TEST(PolygonOffset, UnitsAreTwiceTheDepthStepOnAFlatTriangle) {
    const RasterVertex a = vertex(2, 2, 0.5f), b = vertex(60, 3, 0.5f), c = vertex(10, 14, 0.5f);
    EXPECT_FLOAT_EQ(polygonOffsetOf(0, 1, a, b, c), float(2.0 / 16777215.0));
    EXPECT_FLOAT_EQ(polygonOffsetOf(0, -3, a, b, c), float(-6.0 / 16777215.0));
    EXPECT_FLOAT_EQ(polygonOffsetOf(5, 0, a, b, c), 0.0f); // no slope: the factor adds nothing
}

TEST(PolygonOffset, FactorScalesTheLargerDepthGradient) {
    // z = 0.01 x + 0.002 y: the larger gradient is |dz/dx| = 0.01.
    const auto at = [](float x, float y) { return vertex(x, y, 0.01f * x + 0.002f * y); };
    EXPECT_NEAR(polygonOffsetOf(2, 0, at(0, 0), at(40, 0), at(0, 30)), 0.02f, 1e-6f);
    // Steeper in y: dz/dy = -0.03 dominates, taken by magnitude.
    const auto steepY = [](float x, float y) { return vertex(x, y, 0.5f + 0.001f * x - 0.03f * y); };
    EXPECT_NEAR(polygonOffsetOf(1, 0, steepY(0, 0), steepY(10, 0), steepY(0, 10)), 0.03f, 1e-6f);
}

TEST(PolygonOffset, DegenerateTriangleGetsOnlyUnits) {
    const RasterVertex a = vertex(1, 1, 0.1f), b = vertex(2, 2, 0.9f), c = vertex(3, 3, 0.5f);
    EXPECT_FLOAT_EQ(polygonOffsetOf(100, 1, a, b, c), float(2.0 / 16777215.0));
}

TEST(PolygonOffset, FilledTriangleDepthMatchesMesa) {
    // Mesa 22 llvmpipe: a flat triangle at z = 0.5 reads 8388608; with units 1, 2, -3, 1000 it reads
    // 8388609, 8388611, 8388602, 8390607.
    const float units[] = {0, 1, 2, -3, 1000};
    const uint32_t expected[] = {8388608, 8388609, 8388611, 8388602, 8390607};
    for (int i = 0; i < 5; ++i) {
        TestFramebuffer fb(64, 16);
        RasterState state = depthWriting();
        state.offsetFill = true;
        state.offsetUnits = units[i];
        fillTriangle(state, fb, vertex(2, 2, 0.5f), vertex(60, 3, 0.5f), vertex(10, 14, 0.5f));
        EXPECT_EQ(fb.depthAt(10, 5), expected[i]) << "units " << units[i];
    }
}

TEST(PolygonOffset, OffsetIsOffUnlessEnabledAndClampsPerFragment) {
    TestFramebuffer plain(64, 16), offset(64, 16), disabled(64, 16);
    RasterState state = depthWriting();
    state.offsetUnits = 1000;
    fillTriangle(state, disabled, vertex(2, 2, 0.5f), vertex(60, 3, 0.5f), vertex(10, 14, 0.5f));
    EXPECT_EQ(disabled.depthAt(10, 5), 8388608u);
    // A huge offset saturates at the far plane instead of wrapping (Mesa reads 16777215).
    state.offsetFill = true;
    state.offsetFactor = 100;
    state.offsetUnits = 0;
    fillTriangle(state, offset, vertex(2, 2, 0.9f), vertex(60, 3, 0.99f), vertex(10, 14, 0.95f));
    EXPECT_EQ(offset.depthAt(10, 5), 0xFFFFFFu);
    state.offsetFactor = -100;
    fillTriangle(state, plain, vertex(2, 2, 0.01f), vertex(60, 3, 0.2f), vertex(10, 14, 0.05f));
    EXPECT_EQ(plain.depthAt(10, 5), 0u);
}

TEST(PolygonOffset, ApplyAddsToEveryVertexUnclamped) {
    RasterVertex v[2] = {vertex(0, 0, 0.25f), vertex(1, 1, 0.995f)};
    applyDepthOffset(0.01f, v, 2);
    EXPECT_FLOAT_EQ(v[0].z, 0.26f);
    EXPECT_FLOAT_EQ(v[1].z, 1.005f); // Mesa keeps the vertex past 1; fragments clamp
}

} // namespace
} // namespace swgl::raster::test
