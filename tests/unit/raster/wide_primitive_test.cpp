// Wide points and lines against pixel sets measured on Mesa 22 llvmpipe (64x64 OSMesa surface,
// glOrtho(0, 64, 0, 64) so object coordinates are window coordinates).

#include "raster/fragment_ops.h"
#include "raster/raster.h"
#include "test_framebuffer.h"

#include <gtest/gtest.h>

#include <set>
#include <utility>
#include <vector>

namespace swgl::raster {
namespace {

using test::TestFramebuffer;
using test::vertex;
using PixelSet = std::set<std::pair<int, int>>;

PixelSet litPixels(const TestFramebuffer& fb) {
    PixelSet lit;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x)
            if (fb.lit(x, y)) lit.insert({x, y});
    return lit;
}

struct PointCase {
    float size, x, y;
    PixelSet expected;
};

TEST(WidePoints, MatchMesaSquares) {
    const PointCase cases[] = {
        {0.5f, 20.4375f, 20.34375f, {{20, 20}}},
        {1.5f, 20.0625f, 20.734375f, {{20, 20}}}, // 1.5 rounds down to one pixel
        {1.6f, 38.25f, 22.75f, {{37, 22}, {38, 22}, {37, 23}, {38, 23}}},
        {2.0f, 29.125f, 35.125f, {{28, 34}, {29, 34}, {28, 35}, {29, 35}}},
        {2.5f, 20.625f, 20.609375f, {{20, 20}, {21, 20}, {20, 21}, {21, 21}}}, // 2.5 draws 2
        {3.0f,
         21.75f,
         42.5f,
         {{20, 41}, {21, 41}, {22, 41}, {20, 42}, {21, 42}, {22, 42}, {20, 43}, {21, 43}, {22, 43}}},
    };
    for (const PointCase& c : cases) {
        TestFramebuffer fb(64, 64);
        RasterState state;
        state.pointSize = c.size;
        drawPoint(state, fb.view(), vertex(c.x, c.y));
        EXPECT_EQ(litPixels(fb), c.expected) << "size " << c.size << " at " << c.x << ", " << c.y;
    }
}

TEST(WidePoints, ClippedByScissorAndSurface) {
    TestFramebuffer fb(8, 8);
    RasterState state;
    state.pointSize = 5.0f;
    drawPoint(state, fb.view(), vertex(0.5f, 0.5f)); // 5x5 centred on pixel (0, 0): 3x3 on the surface
    EXPECT_EQ(fb.litCount(), 9);
    fb.clearColor();
    state.scissorTest = true;
    state.scissor = {1, 1, 8, 8};
    drawPoint(state, fb.view(), vertex(0.5f, 0.5f));
    EXPECT_EQ(fb.litCount(), 4);
}

struct LineCase {
    float width, x0, y0, x1, y1;
    std::vector<std::pair<int, int>> expected;
};

// Includes a line whose centres fall exactly on the ideal edges (slope tie goes up for a rising
// x-major line) and a y-major line whose moved start corner tips the tie at its last row.
const LineCase kLineCases[] = {
    {3.0f, 9.5f, 36.5f, 22.5f, 42.0f, {{9, 35},  {10, 35}, {9, 36},  {10, 36}, {11, 36}, {12, 36}, {9, 37},
                                       {10, 37}, {11, 37}, {12, 37}, {13, 37}, {14, 37}, {11, 38}, {12, 38},
                                       {13, 38}, {14, 38}, {15, 38}, {16, 38}, {17, 38}, {13, 39}, {14, 39},
                                       {15, 39}, {16, 39}, {17, 39}, {18, 39}, {19, 39}, {15, 40}, {16, 40},
                                       {17, 40}, {18, 40}, {19, 40}, {20, 40}, {21, 40}, {18, 41}, {19, 41},
                                       {20, 41}, {21, 41}, {20, 42}, {21, 42}}},
    {4.0f,
     19.75f,
     24.0f,
     42.875f,
     53.25f,
     {{18, 24}, {19, 24}, {20, 24}, {21, 24}, {19, 25}, {20, 25}, {21, 25}, {22, 25}, {20, 26}, {21, 26},
      {22, 26}, {23, 26}, {21, 27}, {22, 27}, {23, 27}, {24, 27}, {21, 28}, {22, 28}, {23, 28}, {24, 28},
      {22, 29}, {23, 29}, {24, 29}, {25, 29}, {23, 30}, {24, 30}, {25, 30}, {26, 30}, {24, 31}, {25, 31},
      {26, 31}, {27, 31}, {24, 32}, {25, 32}, {26, 32}, {27, 32}, {25, 33}, {26, 33}, {27, 33}, {28, 33},
      {26, 34}, {27, 34}, {28, 34}, {29, 34}, {27, 35}, {28, 35}, {29, 35}, {30, 35}, {28, 36}, {29, 36},
      {30, 36}, {31, 36}, {28, 37}, {29, 37}, {30, 37}, {31, 37}, {29, 38}, {30, 38}, {31, 38}, {32, 38},
      {30, 39}, {31, 39}, {32, 39}, {33, 39}, {31, 40}, {32, 40}, {33, 40}, {34, 40}, {32, 41}, {33, 41},
      {34, 41}, {35, 41}, {32, 42}, {33, 42}, {34, 42}, {35, 42}, {33, 43}, {34, 43}, {35, 43}, {36, 43},
      {34, 44}, {35, 44}, {36, 44}, {37, 44}, {35, 45}, {36, 45}, {37, 45}, {38, 45}, {36, 46}, {37, 46},
      {38, 46}, {39, 46}, {36, 47}, {37, 47}, {38, 47}, {39, 47}, {37, 48}, {38, 48}, {39, 48}, {40, 48},
      {38, 49}, {39, 49}, {40, 49}, {41, 49}, {39, 50}, {40, 50}, {41, 50}, {42, 50}, {39, 51}, {40, 51},
      {41, 51}, {42, 51}, {40, 52}, {41, 52}, {42, 52}, {43, 52}}},
    {1.5f, 18.5f, 40.5f, 10.5f, 19.0f, {{10, 19}, {11, 19}, {10, 20}, {11, 20}, {10, 21}, {11, 21}, {11, 22},
                                        {12, 22}, {11, 23}, {12, 23}, {12, 24}, {13, 24}, {12, 25}, {13, 25},
                                        {12, 26}, {13, 26}, {13, 27}, {14, 27}, {13, 28}, {14, 28}, {13, 29},
                                        {14, 29}, {14, 30}, {15, 30}, {14, 31}, {15, 31}, {15, 32}, {16, 32},
                                        {15, 33}, {16, 33}, {15, 34}, {16, 34}, {16, 35}, {17, 35}, {16, 36},
                                        {17, 36}, {16, 37}, {17, 37}, {17, 38}, {18, 38}, {17, 39}, {18, 39},
                                        {18, 40}, {19, 40}}},
    {1.0f, 51.5f, 44.5f, 16.5f, 27.0f, {{17, 27}, {18, 28}, {19, 28}, {20, 29}, {21, 29}, {22, 30},
                                        {23, 30}, {24, 31}, {25, 31}, {26, 32}, {27, 32}, {28, 33},
                                        {29, 33}, {30, 34}, {31, 34}, {32, 35}, {33, 35}, {34, 36},
                                        {35, 36}, {36, 37}, {37, 37}, {38, 38}, {39, 38}, {40, 39},
                                        {41, 39}, {42, 40}, {43, 40}, {44, 41}, {45, 41}, {46, 42},
                                        {47, 42}, {48, 43}, {49, 43}, {50, 44}, {51, 44}}},
};

TEST(WideLines, MatchMesaParallelograms) {
    for (const LineCase& c : kLineCases) {
        TestFramebuffer fb(64, 64);
        RasterState state;
        state.lineWidth = c.width;
        const RasterVertex a = vertex(c.x0, c.y0), b = vertex(c.x1, c.y1);
        drawLine(state, fb.view(), a, b, a);
        const PixelSet expected(c.expected.begin(), c.expected.end());
        EXPECT_EQ(litPixels(fb), expected) << "width " << c.width << " from " << c.x0 << ", " << c.y0;
    }
}

TEST(WideLines, HorizontalWidthThreeCoversThreeRows) {
    TestFramebuffer fb(16, 16);
    RasterState state;
    state.lineWidth = 3.0f;
    const RasterVertex a = vertex(2.5f, 8.5f), b = vertex(10.5f, 8.5f);
    drawLine(state, fb.view(), a, b, a);
    EXPECT_EQ(fb.litCount(), 8 * 3);
    EXPECT_TRUE(fb.lit(2, 7) && fb.lit(2, 9) && fb.lit(9, 8));
    EXPECT_FALSE(fb.lit(10, 8) || fb.lit(2, 10) || fb.lit(2, 6));
}

} // namespace
} // namespace swgl::raster
