// Perspective division and the viewport transform.

#include "geometry/viewport.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swgl::geometry {
namespace {

ClipVertex vertexAt(float x, float y, float z, float w) {
    ClipVertex v{};
    v.clipPos = {x, y, z, w};
    for (int i = 0; i < kMaxVaryings; ++i)
        v.varyings[i] = 0.25f * i;
    return v;
}

TEST(Viewport, MapsNdcCornersToTheRectangle) {
    const Viewport viewport{10, 20, 200, 100, 0.0, 1.0};
    const raster::RasterVertex low = toWindow(vertexAt(-2, -2, -2, 2), viewport, 4);
    EXPECT_FLOAT_EQ(low.x, 10.0f);
    EXPECT_FLOAT_EQ(low.y, 20.0f);
    EXPECT_FLOAT_EQ(low.z, 0.0f);
    EXPECT_FLOAT_EQ(low.invW, 0.5f);
    const raster::RasterVertex high = toWindow(vertexAt(1, 1, 1, 1), viewport, 4);
    EXPECT_FLOAT_EQ(high.x, 210.0f);
    EXPECT_FLOAT_EQ(high.y, 120.0f);
    EXPECT_FLOAT_EQ(high.z, 1.0f);
    const raster::RasterVertex centre = toWindow(vertexAt(0, 0, 0, 4), viewport, 4);
    EXPECT_FLOAT_EQ(centre.x, 110.0f);
    EXPECT_FLOAT_EQ(centre.y, 70.0f);
    EXPECT_FLOAT_EQ(centre.z, 0.5f);
}

TEST(Viewport, DepthRangeAndVaryings) {
    const Viewport viewport{0, 0, 64, 64, 0.25, 0.75};
    const raster::RasterVertex v = toWindow(vertexAt(0, 0, -1, 1), viewport, 3);
    EXPECT_FLOAT_EQ(v.z, 0.25f);
    EXPECT_FLOAT_EQ(toWindow(vertexAt(0, 0, 1, 1), viewport, 3).z, 0.75f);
    EXPECT_EQ(v.varyings[0], 0.0f);
    EXPECT_EQ(v.varyings[2], 0.5f);
    EXPECT_EQ(v.varyings[3], 0.0f); // beyond numVaryings: zero
}

TEST(Viewport, TransformHoldsMesaFloats) {
    const ViewportTransform t = viewportTransform(Viewport{3, 5, 101, 51, 0.0, 1.0, 80});
    EXPECT_EQ(t.scale[0], 50.5f);
    EXPECT_EQ(t.translate[0], 53.5f);
    EXPECT_EQ(t.scale[1], -25.5f); // top-down surface
    EXPECT_EQ(t.translate[1], 80.0f - 30.5f);
    EXPECT_EQ(t.scale[2], 0.5f);
    EXPECT_EQ(t.translate[2], 0.5f);
}

TEST(Viewport, TopDownSurfaceMirrorsBackToBottomUp) {
    Viewport bottomUp{0, 0, 64, 48, 0.0, 1.0};
    Viewport topDown = bottomUp;
    topDown.surfaceHeight = 48;
    const ClipVertex v = vertexAt(0.3f, -0.6f, 0.1f, 1.0f);
    EXPECT_NEAR(toWindow(v, topDown, 0).y, toWindow(v, bottomUp, 0).y, 1e-5f);
    EXPECT_FLOAT_EQ(toWindow(vertexAt(0, 1, 0, 1), topDown, 0).y, 48.0f);
}

TEST(Viewport, ShadedVerticesFuseClipperVerticesDoNot) {
    Viewport viewport{0, 0, 3, 3, 0.0, 1.0};
    viewport.fusedMultiplyAdd = true;
    // Pick an x where one rounding and two roundings differ.
    const float scale = 1.5f, translate = 1.5f;
    float x = 0.1f;
    while (std::fma(x, scale, translate) == x * scale + translate)
        x = std::nextafter(x, 1.0f);
    ClipVertex v = vertexAt(x, 0, 0, 1);
    EXPECT_EQ(toWindow(v, viewport, 0).x, std::fma(x, scale, translate));
    v.clipGenerated = true;
    EXPECT_EQ(toWindow(v, viewport, 0).x, x * scale + translate);
    viewport.fusedMultiplyAdd = false;
    v.clipGenerated = false;
    EXPECT_EQ(toWindow(v, viewport, 0).x, x * scale + translate);
}

} // namespace
} // namespace swgl::geometry
