// Triangle coverage: the tie rule and sub-pixel snapping measured on Mesa 22 OSMesa (llvmpipe), and
// the watertightness of shared edges.

#include "raster/raster.h"
#include "test_framebuffer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace swgl::raster::test {
namespace {

void fillRect(const RasterState& s, TestFramebuffer& fb, float x0, float y0, float x1, float y1) {
    fillTriangle(s, fb, vertex(x0, y0), vertex(x1, y0), vertex(x1, y1));
    fillTriangle(s, fb, vertex(x0, y0), vertex(x1, y1), vertex(x0, y1));
}

TEST(Coverage, EdgesThroughPixelCentresKeepLeftAndBottom) {
    // Mesa: the square (2.5,2.5)-(6.5,6.5) lights columns 2..5 and rows 2..5, either winding.
    for (bool clockwise : {false, true}) {
        TestFramebuffer fb(16, 16);
        RasterState s;
        if (clockwise) {
            fillTriangle(s, fb, vertex(2.5, 2.5), vertex(6.5, 6.5), vertex(6.5, 2.5));
            fillTriangle(s, fb, vertex(2.5, 2.5), vertex(2.5, 6.5), vertex(6.5, 6.5));
        } else {
            fillRect(s, fb, 2.5, 2.5, 6.5, 6.5);
        }
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x)
                EXPECT_EQ(fb.lit(x, y), x >= 2 && x <= 5 && y >= 2 && y <= 5) << x << "," << y;
    }
}

TEST(Coverage, DiagonalTiesFollowLeftRightRule) {
    // Mesa: (1,1),(5,1),(1,5): hypotenuse is a right edge, centres with x+y == 6 are out.
    TestFramebuffer fb(8, 8);
    RasterState s;
    fillTriangle(s, fb, vertex(1, 1), vertex(5, 1), vertex(1, 5));
    EXPECT_EQ(fb.litCount(), 6);
    EXPECT_FALSE(fb.lit(4, 1));
    EXPECT_TRUE(fb.lit(3, 1));
    // Mesa: (5,1),(5,5),(1,5): hypotenuse is a left edge, centres with x+y == 6 are in.
    TestFramebuffer fb2(8, 8);
    fillTriangle(s, fb2, vertex(5, 1), vertex(5, 5), vertex(1, 5));
    EXPECT_EQ(fb2.litCount(), 10);
    EXPECT_TRUE(fb2.lit(4, 1));
    EXPECT_TRUE(fb2.lit(1, 4));
}

TEST(Coverage, SnapRoundsHalfStepsToEven) {
    // Mesa: a right edge at 2.5 + e/512 lights pixel 2 only for e = 3, 5, 7 (not 1, -1, -3):
    // (x - 0.5) * 256 = 512.5 rounds to 512 (on the centre, excluded), 513.5 rounds to 514.
    const std::pair<int, bool> cases[] = {{1, false},  {3, true}, {-1, false},
                                          {-3, false}, {5, true}, {7, true}};
    for (auto [e, expected] : cases) {
        const float edge = 2.5f + float(e) / 512.0f;
        TestFramebuffer fb(8, 8);
        RasterState s;
        fillRect(s, fb, 0.5f, 0.5f, edge, 1.5f);
        EXPECT_EQ(fb.lit(2, 0), expected) << "right edge e=" << e;
        EXPECT_TRUE(fb.lit(1, 0));
        TestFramebuffer fb2(8, 8);
        fillRect(s, fb2, 0.5f, 0.5f, 1.5f, edge);
        EXPECT_EQ(fb2.lit(0, 2), expected) << "top edge e=" << e;
    }
}

// Draws each triangle alone and counts, per pixel, how many triangles lit it.
std::vector<int> coverageCounts(const std::vector<RasterVertex>& tris, int w, int h) {
    std::vector<int> counts(size_t(w) * h, 0);
    TestFramebuffer fb(w, h);
    RasterState s;
    for (size_t i = 0; i + 2 < tris.size(); i += 3) {
        fb.clearColor();
        fillTriangle(s, fb, tris[i], tris[i + 1], tris[i + 2]);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                counts[size_t(y) * w + x] += fb.lit(x, y);
    }
    return counts;
}

TEST(Coverage, JitteredGridCoversEveryPixelOnce) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
    constexpr int kCells = 8, kSize = 64;
    const float cell = float(kSize) / kCells;
    RasterVertex grid[kCells + 1][kCells + 1];
    for (int j = 0; j <= kCells; ++j) {
        for (int i = 0; i <= kCells; ++i) {
            // Border vertices stay outside the framebuffer so the mesh covers all of it.
            const bool border = i == 0 || j == 0 || i == kCells || j == kCells;
            const float x = i * cell + (border ? (i == 0        ? -1.0f
                                                  : i == kCells ? 1.0f
                                                                : 0)
                                               : jitter(rng) * cell);
            const float y = j * cell + (border ? (j == 0        ? -1.0f
                                                  : j == kCells ? 1.0f
                                                                : 0)
                                               : jitter(rng) * cell);
            grid[j][i] = vertex(x, y);
        }
    }
    std::vector<RasterVertex> tris;
    for (int j = 0; j < kCells; ++j) {
        for (int i = 0; i < kCells; ++i) {
            const RasterVertex &a = grid[j][i], &b = grid[j][i + 1], &c = grid[j + 1][i + 1],
                               &d = grid[j + 1][i];
            if ((i + j) % 2) {
                tris.insert(tris.end(), {a, b, c, a, c, d});
                // The mesh must not fold over itself, or the test would prove nothing.
                ASSERT_GT(snappedTriangleArea(a, b, c), 0);
                ASSERT_GT(snappedTriangleArea(a, c, d), 0);
            } else {
                tris.insert(tris.end(), {a, b, d, b, d, c}); // second one clockwise
                ASSERT_GT(snappedTriangleArea(a, b, d), 0);
                ASSERT_LT(snappedTriangleArea(b, d, c), 0);
            }
        }
    }
    for (int count : coverageCounts(tris, kSize, kSize))
        ASSERT_EQ(count, 1);
}

TEST(Coverage, FansAroundPixelCentresAndCornersCoverOnce) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> angleJitter(-0.2f, 0.2f);
    for (float cx : {16.0f, 16.5f, 16.25f}) {
        const float cy = cx;
        constexpr int kSpokes = 13;
        std::vector<RasterVertex> rim;
        for (int k = 0; k < kSpokes; ++k) {
            const float angle = (float(k) + angleJitter(rng)) * 6.2831853f / kSpokes;
            rim.push_back(vertex(cx + 40 * std::cos(angle), cy + 40 * std::sin(angle)));
        }
        std::vector<RasterVertex> tris;
        for (int k = 0; k < kSpokes; ++k)
            tris.insert(tris.end(), {vertex(cx, cy), rim[k], rim[(k + 1) % kSpokes]});
        for (int count : coverageCounts(tris, 32, 32))
            ASSERT_EQ(count, 1) << "centre " << cx;
    }
}

TEST(Coverage, SharedEdgesOnTheGridCoverOnce) {
    // Vertices on exact pixel centres and corners: the tie rule alone decides.
    std::vector<RasterVertex> tris;
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) {
            const float x0 = -0.5f + 4.5f * i, y0 = -0.5f + 4.5f * j, x1 = x0 + 4.5f, y1 = y0 + 4.5f;
            tris.insert(tris.end(), {vertex(x0, y0), vertex(x1, y0), vertex(x1, y1)});
            tris.insert(tris.end(), {vertex(x0, y0), vertex(x1, y1), vertex(x0, y1)});
        }
    }
    const std::vector<int> counts = coverageCounts(tris, 16, 16);
    for (int count : counts)
        ASSERT_EQ(count, 1);
}

TEST(Coverage, DegenerateAndSliverTriangles) {
    TestFramebuffer fb(16, 16);
    RasterState s;
    fillTriangle(s, fb, vertex(1, 1), vertex(8, 8), vertex(15, 15)); // collinear
    fillTriangle(s, fb, vertex(3, 3), vertex(3, 3), vertex(9, 4));   // repeated vertex
    // Distinct floats that snap to the same sub-pixel: zero snapped area, nothing drawn.
    fillTriangle(s, fb, vertex(2.5f, 2.5f), vertex(2.501f, 2.5f), vertex(2.5f, 2.501f));
    EXPECT_EQ(fb.litCount(), 0);
    EXPECT_EQ(snappedTriangleArea(vertex(2.5f, 2.5f), vertex(2.501f, 2.5f), vertex(2.5f, 2.501f)), 0);
    // A sliver one sub-pixel high whose bottom edge runs through the centres of row 1: the bottom
    // edge and the left end (on a left edge) are in, the right end (on a right edge) is out.
    fillTriangle(s, fb, vertex(0.5f, 1.5f), vertex(10.5f, 1.5f), vertex(10.5f, 1.5f + 1.0f / 256));
    EXPECT_EQ(fb.litCount(), 10);
    for (int x = 0; x < 10; ++x)
        EXPECT_TRUE(fb.lit(x, 1)) << x;
}

TEST(Coverage, SnappedAreaSignAndValue) {
    // Counter-clockwise in y-up window coordinates is positive; units are 1/256 pixel squared.
    EXPECT_EQ(snappedTriangleArea(vertex(0, 0), vertex(1, 0), vertex(0, 1)), 256 * 256);
    EXPECT_EQ(snappedTriangleArea(vertex(0, 0), vertex(0, 1), vertex(1, 0)), -256 * 256);
}

TEST(Coverage, NonFiniteVerticesDrawNothing) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    TestFramebuffer fb(16, 16);
    RasterState s;
    for (float bad : {nan, inf, -inf}) {
        fillTriangle(s, fb, vertex(bad, 1), vertex(10, 1), vertex(1, 10));
        fillTriangle(s, fb, vertex(1, 1), vertex(10, bad), vertex(1, 10));
        EXPECT_EQ(snappedTriangleArea(vertex(1, 1), vertex(bad, 1), vertex(1, 10)), 0);
    }
    EXPECT_EQ(fb.litCount(), 0);
    // NaN depth or colour: clamps to 0, never out of range.
    fillTriangle(s, fb, vertex(0, 0, nan, nan), vertex(16, 0, nan, nan), vertex(0, 16, nan, nan));
    EXPECT_EQ(fb.pixel(1, 1)[0], 0);
}

TEST(Coverage, HugeCoordinatesStayInsideTheBuffer) {
    TestFramebuffer fb(16, 16);
    RasterState s;
    // Within the supported range (2^21): a triangle covering the whole buffer.
    fillTriangle(s, fb, vertex(-1.0e6f, -1.0e6f), vertex(2.0e6f, -1.0e6f), vertex(-1.0e6f, 2.0e6f));
    EXPECT_EQ(fb.litCount(), 16 * 16);
    // Beyond it: dropped, no crash.
    fb.clearColor();
    fillTriangle(s, fb, vertex(-1.0e30f, -1.0e30f), vertex(1.0e30f, -1.0e30f), vertex(0, 1.0e30f));
    EXPECT_EQ(fb.litCount(), 0);
    // A thin, long one through the buffer: exact edges keep it to the right pixels.
    fillTriangle(s, fb, vertex(-2.0e6f, 3.5f), vertex(2.0e6f, 3.5f), vertex(2.0e6f, 4.5f));
    for (int x = 0; x < 16; ++x)
        EXPECT_TRUE(fb.lit(x, 3)) << x;
    EXPECT_FALSE(fb.lit(0, 4));
}

} // namespace
} // namespace swgl::raster::test
