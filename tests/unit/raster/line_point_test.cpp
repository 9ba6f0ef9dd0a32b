// Lines and points against pixel sets measured on Mesa 22 OSMesa (llvmpipe).

#include "raster/fixed_point.h"
#include "raster/raster.h"
#include "test_framebuffer.h"

#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <utility>

namespace swgl::raster::test {
namespace {

using PixelSet = std::set<std::pair<int, int>>;

PixelSet litPixels(const TestFramebuffer& fb) {
    PixelSet pixels;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x)
            if (fb.lit(x, y)) pixels.insert({x, y});
    return pixels;
}

PixelSet row(int y, int x0, int x1) {
    PixelSet pixels;
    for (int x = x0; x <= x1; ++x)
        pixels.insert({x, y});
    return pixels;
}

struct LineCase {
    float x0, y0, x1, y1;
    PixelSet expected;
};

TEST(Line, MatchesMesaPixelSets) {
    const LineCase cases[] = {
        {1, 2.3f, 6, 2.3f, row(2, 1, 5)},
        {6, 2.3f, 1, 2.3f, row(2, 1, 5)},
        {1.5f, 2.5f, 6.5f, 2.5f, row(2, 1, 5)},
        {6.5f, 2.5f, 1.5f, 2.5f, row(2, 2, 6)},
        {1, 3, 6, 3, row(2, 1, 5)}, // on a row border: the lower row
        {0.5f, 3, 7.5f, 3, row(2, 0, 6)},
        {1.2f, 1.2f, 7.7f, 5.1f, {{1, 1}, {2, 1}, {3, 2}, {4, 3}, {5, 3}, {6, 4}, {7, 4}}},
        {7.7f, 5.1f, 1.2f, 1.2f, {{1, 1}, {2, 1}, {3, 2}, {4, 3}, {5, 3}, {6, 4}, {7, 4}}},
        {2.3f, 1, 2.3f, 6, {{2, 1}, {2, 2}, {2, 3}, {2, 4}, {2, 5}}},
        {3, 6, 3, 1, {{2, 1}, {2, 2}, {2, 3}, {2, 4}, {2, 5}}},
        {1.5f, 6.5f, 1.5f, 1.5f, {{1, 2}, {1, 3}, {1, 4}, {1, 5}, {1, 6}}},
        {1, 1, 6, 6, {{1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 5}}},
        {1, 1, 5, 6, {{1, 1}, {2, 2}, {2, 3}, {3, 4}, {4, 5}}},
        {2, 2.5f, 6, 4.5f, {{2, 2}, {3, 3}, {4, 3}, {5, 4}}},
        {1.7f, 2.2f, 5.2f, 3.9f, {{2, 2}, {3, 3}, {4, 3}}},
        {3.1f, 0.4f, 4.9f, 7.6f, {{3, 0}, {3, 1}, {3, 2}, {3, 3}, {4, 4}, {4, 5}, {4, 6}, {4, 7}}},
        // Diamond exit at the ends.
        {1.6f, 1.5f, 4.6f, 1.5f, row(1, 1, 3)},
        {4.6f, 1.5f, 1.6f, 1.5f, row(1, 2, 4)},
        {1.6f, 1.9f, 4.6f, 1.9f, row(1, 2, 4)},
        {1.9f, 1.5f, 4.9f, 1.5f, row(1, 1, 3)},
        {1.2f, 1.5f, 1.8f, 1.5f, {}},
        {1.4f, 1.4f, 1.6f, 1.6f, {}},
        {1, 1, 1.25f, 1.2f, {}},
    };
    for (const LineCase& c : cases) {
        TestFramebuffer fb(16, 8);
        RasterState s;
        drawLine(s, fb.view(), vertex(c.x0, c.y0), vertex(c.x1, c.y1), vertex(c.x1, c.y1));
        EXPECT_EQ(litPixels(fb), c.expected) << c.x0 << "," << c.y0 << " -> " << c.x1 << "," << c.y1;
    }
}

TEST(Line, InterpolatesColourAndDepthAndClipsToScissor) {
    TestFramebuffer fb(16, 4);
    RasterState s;
    s.depthTest = true;
    s.depthFunc = CompareFunc::Always;
    drawLine(s, fb.view(), vertex(0, 1.5f, 0.0f, 0), vertex(16, 1.5f, 1.0f, 1), vertex(16, 1.5f));
    EXPECT_EQ(fb.pixel(7, 1)[0], floatToUnorm8(7.5f / 16));
    EXPECT_EQ(fb.depthAt(7, 1), depthToUnorm24(7.5f / 16));
    s.scissorTest = true;
    s.scissor = {2, 0, 3, 4};
    fb.clearColor();
    drawLine(s, fb.view(), vertex(-1.0e6f, 2.5f), vertex(1.0e6f, 2.5f), vertex(0, 0));
    EXPECT_EQ(litPixels(fb), row(2, 2, 4));
}

// GL_FLAT takes the colour from the provoking vertex, but the fog distance is still interpolated
// (GL 1.5 section 2.14.7): a black line fogged towards white from distance 0 to 1 brightens along it.
TEST(Line, FlatShadingInterpolatesTheFogDistance) {
    TestFramebuffer fb(16, 4);
    RasterState s;
    s.flatShading = true;
    s.numVaryings = 5;
    s.shading.enabled = true;
    s.shading.fogDistanceVarying = 4;
    s.shading.fog = {true, FogMode::Linear, 1, 0, 1, {1, 1, 1, 1}};
    RasterVertex start = vertex(0, 1.5f, 0.5f, 0, 0, 0), end = vertex(16, 1.5f, 0.5f, 1, 1, 1);
    start.varyings[4] = 0;
    end.varyings[4] = 1;
    drawLine(s, fb.view(), start, end, start); // the provoking vertex is black
    EXPECT_EQ(fb.pixel(3, 1)[0], floatToUnorm8(3.5f / 16));
    EXPECT_EQ(fb.pixel(12, 1)[0], floatToUnorm8(12.5f / 16));
    EXPECT_EQ(fb.pixel(12, 1)[1], fb.pixel(12, 1)[0]); // the colour is black everywhere, fogged alike
}

TEST(Line, NonFiniteOrHugeEndpointsAreSafe) {
    TestFramebuffer fb(8, 8);
    RasterState s;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    drawLine(s, fb.view(), vertex(nan, 1), vertex(5, 5), vertex(5, 5));
    drawLine(s, fb.view(), vertex(1e30f, 1), vertex(5, 5), vertex(5, 5));
    EXPECT_EQ(fb.litCount(), 0);
}

TEST(Point, MatchesMesaPixelChoice) {
    // Mesa 22: snap without the half-pixel offset; halves round up in x and down in y.
    const struct {
        float x, y;
        int px, py;
    } cases[] = {
        {2.0f, 2.0f, 2, 2},
        {2.5f, 2.5f, 2, 2},
        {2.99f, 2.99f, 2, 2},
        {3.0f, 2.5f, 3, 2},
        {2.5f, 3.0f, 2, 3},
        {2.001953125f, 2.001953125f, 2, 2},
        {2.998046875f, 2.998046875f, 3, 2},
    };
    for (const auto& c : cases) {
        TestFramebuffer fb(8, 8);
        RasterState s;
        drawPoint(s, fb.view(), vertex(c.x, c.y));
        EXPECT_EQ(litPixels(fb), (PixelSet{{c.px, c.py}})) << c.x << "," << c.y;
    }
}

TEST(Point, OutsideScissorOrBufferOrNaNDrawsNothing) {
    TestFramebuffer fb(8, 8);
    RasterState s;
    drawPoint(s, fb.view(), vertex(-0.5f, 3));
    drawPoint(s, fb.view(), vertex(8.0f, 3));
    drawPoint(s, fb.view(), vertex(std::numeric_limits<float>::quiet_NaN(), 3));
    s.scissorTest = true;
    s.scissor = {0, 0, 2, 2};
    drawPoint(s, fb.view(), vertex(3, 3));
    EXPECT_EQ(fb.litCount(), 0);
    drawPoint(s, fb.view(), vertex(1, 1, 0.5f, 0.2f, 0.4f, 0.6f, 0.8f));
    EXPECT_EQ(fb.pixel(1, 1)[2], floatToUnorm8(0.6f));
}

} // namespace
} // namespace swgl::raster::test
