// drawSolidLine walks a line's parallelogram along its major axis (line.cpp). Its pixels must be
// exactly those whose centres the four edges of line_quad.h cover inside llvmpipe's bounding box, on
// every row subset; and the shortcut for simple fragment states must store the bytes writeFragment
// stores.

#include "raster/fixed_point.h"
#include "raster/fragment_ops.h"
#include "raster/line_quad.h"
#include "raster/line_stipple.h"
#include "test_framebuffer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace swgl::raster {
namespace {

using test::TestFramebuffer;

constexpr int kWidth = 40, kHeight = 30;

// A line end: mostly anywhere around the framebuffer, sometimes on a pixel centre or edge (where the
// diamond rule and the tie rules decide), sometimes a hair away from the other end.
RasterVertex randomEnd(std::mt19937& random) {
    std::uniform_real_distribution<float> across(-6.0f, float(kWidth) + 6.0f),
        down(-6.0f, float(kHeight) + 6.0f), unit(0.0f, 1.0f), colour(-0.2f, 1.2f);
    RasterVertex v = test::vertex(across(random), down(random), unit(random) * 1.1f - 0.05f);
    if (random() % 4 == 0) {
        v.x = std::round(v.x * 2.0f) / 2.0f;
        v.y = std::round(v.y * 2.0f) / 2.0f;
    }
    v.invW = random() % 3 == 0 ? 1.0f : 0.05f + unit(random) * 2.0f;
    for (int c = 0; c < 4; ++c)
        v.varyings[c] = colour(random);
    return v;
}

RasterVertex nearby(std::mt19937& random, const RasterVertex& from) {
    std::uniform_real_distribution<float> offset(-1.5f, 1.5f), tiny(-0.01f, 0.01f);
    RasterVertex v = from;
    const bool hair = random() % 2 == 0;
    v.x += hair ? tiny(random) : offset(random);
    v.y += hair ? tiny(random) : offset(random);
    if (random() % 3 == 0) v.y = from.y + (v.x - from.x) * (random() % 2 ? 1.0f : -1.0f); // 45 degrees
    return v;
}

// The covered pixels, computed plainly: every pixel centre of the box, every edge.
std::vector<bool> coveredPixels(const RasterState& state, const RasterVertex& v0, const RasterVertex& v1) {
    std::vector<bool> covered(size_t(kWidth) * kHeight, false);
    if (v0.x == v1.x && v0.y == v1.y) return covered;
    const float height = float(kHeight);
    const LineQuad quad =
        makeLineQuad({v0.x, height - v0.y}, {v1.x, height - v1.y}, lineWidthInPixels(state.lineWidth));
    const int64_t minX = *std::min_element(quad.x, quad.x + 4), maxX = *std::max_element(quad.x, quad.x + 4);
    const int64_t minY = *std::min_element(quad.y, quad.y + 4), maxY = *std::max_element(quad.y, quad.y + 4);
    const PixelBounds clip = scissorBounds(state, {kWidth, kHeight, nullptr, nullptr, nullptr});
    for (int y = clip.y0; y < clip.y1; ++y) {
        const int64_t rowDown = kHeight - 1 - y;
        for (int x = clip.x0; x < clip.x1; ++x) {
            // llvmpipe's box: centres from the corners' minimum (x) or just past it (y, bottom-edge rule).
            const int64_t cx = int64_t(x) * kSubpixelOne, cy = rowDown * kSubpixelOne;
            if (cx < minX || cx >= maxX || cy <= minY || cy > maxY) continue;
            bool inside = true;
            for (int i = 0; i < 4; ++i) {
                const EdgeFunction e = quadEdge(quad, i);
                inside = inside && e.c + e.stepX * x + e.stepY * rowDown >= 0;
            }
            covered[size_t(y) * kWidth + x] = inside;
        }
    }
    return covered;
}

TEST(LineWalk, DrawsExactlyTheCoveredPixelsOnEveryRowSubset) {
    std::mt19937 random(20261213);
    int litTotal = 0;
    for (int trial = 0; trial < 4000; ++trial) {
        RasterState state;
        state.lineWidth = float(1 + random() % 4) + (random() % 4 == 0 ? 0.5f : 0.0f);
        state.scissorTest = random() % 4 == 0;
        state.scissor = {int(random() % kWidth) - 4, int(random() % kHeight) - 4, int(random() % kWidth),
                         int(random() % kHeight)};
        const RasterVertex v0 = randomEnd(random);
        const RasterVertex v1 = random() % 3 == 0 ? nearby(random, v0) : randomEnd(random);
        const std::vector<bool> expected = coveredPixels(state, v0, v1);
        // The whole framebuffer, then three workers' bands of four rows, each only on its own rows.
        TestFramebuffer whole(kWidth, kHeight);
        drawSolidLine(state, whole.view(), test::vertex(v0.x, v0.y), test::vertex(v1.x, v1.y),
                      test::vertex(v1.x, v1.y), RowSubset{});
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                ASSERT_EQ(whole.lit(x, y), expected[size_t(y) * kWidth + x])
                    << "trial " << trial << " pixel " << x << "," << y << ": " << v0.x << "," << v0.y
                    << " -> " << v1.x << "," << v1.y << " width " << state.lineWidth;
                litTotal += whole.lit(x, y);
            }
        TestFramebuffer banded(kWidth, kHeight);
        for (int worker = 0; worker < 3; ++worker) {
            const RowSubset rows{worker, 3, 2};
            TestFramebuffer own(kWidth, kHeight);
            drawSolidLine(state, own.view(), test::vertex(v0.x, v0.y), test::vertex(v1.x, v1.y),
                          test::vertex(v1.x, v1.y), rows);
            drawSolidLine(state, banded.view(), test::vertex(v0.x, v0.y), test::vertex(v1.x, v1.y),
                          test::vertex(v1.x, v1.y), rows);
            for (int y = 0; y < kHeight; ++y)
                for (int x = 0; x < kWidth; ++x)
                    ASSERT_TRUE(!own.lit(x, y) || rows.owns(y)) << "trial " << trial;
        }
        ASSERT_EQ(banded.color, whole.color) << "trial " << trial;
    }
    EXPECT_GT(litTotal, 40000); // the lines draw something
}

// Colours, depths and the depth buffer's upper byte, under random simple states: once through the
// shortcut, once with a passing alpha test, which sends every fragment through writeFragment.
TEST(LineWalk, SimpleStatesStoreWhatWriteFragmentStores) {
    std::mt19937 random(1213);
    TestFramebuffer probe(1, 1);
    int upperBytesLost = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        RasterState state;
        state.lineWidth = float(1 + random() % 3);
        state.depthTest = random() % 4 != 0;
        state.depthFunc = CompareFunc(random() % 8);
        state.depthWrite = random() % 3 != 0;
        state.flatShading = random() % 4 == 0;
        state.perspectiveCorrect = random() % 2 == 0;
        state.numVaryings = 4 + 4 * int(random() % 2);
        RasterState generic = state;
        generic.alphaTest = true;
        generic.alphaFunc = CompareFunc::Always;
        ASSERT_TRUE(isSimpleFragmentPath(state, probe.view()));
        ASSERT_FALSE(isSimpleFragmentPath(generic, probe.view()));

        TestFramebuffer simpleFb(kWidth, kHeight), genericFb(kWidth, kHeight);
        for (size_t i = 0; i < simpleFb.depth.size();
             ++i) // depths to pass and to fail, an upper byte to keep
            simpleFb.depth[i] = genericFb.depth[i] = 0xA5000000u | uint32_t(random() % (kDepthMax + 1));
        for (int line = 0; line < 4; ++line) {
            const RasterVertex v0 = randomEnd(random);
            const RasterVertex v1 = random() % 3 == 0 ? nearby(random, v0) : randomEnd(random);
            const RasterVertex provoking = randomEnd(random);
            drawSolidLine(state, simpleFb.view(), v0, v1, provoking, RowSubset{});
            drawSolidLine(generic, genericFb.view(), v0, v1, provoking, RowSubset{});
        }
        ASSERT_EQ(simpleFb.color, genericFb.color) << "trial " << trial;
        ASSERT_EQ(simpleFb.depth, genericFb.depth) << "trial " << trial;
        for (uint32_t stored : simpleFb.depth)
            upperBytesLost += (stored >> 24) != 0xA5;
    }
    EXPECT_EQ(upperBytesLost, 0);
}

} // namespace
} // namespace swgl::raster
