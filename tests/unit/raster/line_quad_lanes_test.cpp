// makeLineQuads (kLineLanes lines in AVX2 or SSE2 lanes) against makeLineQuad one line at a time: the same
// corners, orientation and width for random lines, many of them with ends on the pixel grid's centres, edges
// and quarter points (where the diamond-exit decisions and the snapping turn), axis-aligned, diagonal,
// a fraction of a pixel long, and far from the origin. And setUpThinLines (a one-pixel-wide quad's box
// and walk start in lanes) against the general walk's set-up from the quad's edges.

#include "raster/line_eight_wide.h"
#include "raster/line_quad.h"
#include "raster/line_walk.h"
#include "raster/simple_span.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace swgl::raster {
namespace {

float randomCoordinate(std::mt19937& random, float range) {
    std::uniform_real_distribution<float> anywhere(-range, range);
    switch (random() % 4) {
    case 0:
        return std::round(anywhere(random) * 4) / 4; // quarter points: centres, edges, between
    case 1:
        return std::round(anywhere(random)) + 0.5f; // a pixel centre
    default:
        return anywhere(random);
    }
}

YDownPoint randomEnd(std::mt19937& random, const YDownPoint& other, float range) {
    switch (random() % 6) {
    case 0:
        return {other.x + randomCoordinate(random, 8), other.y}; // horizontal
    case 1:
        return {other.x, other.y + randomCoordinate(random, 8)}; // vertical
    case 2: {
        const float step = randomCoordinate(random, 8);
        return {other.x + step, other.y + (random() % 2 ? step : -step)}; // diagonal
    }
    case 3:
        return {other.x + randomCoordinate(random, 1), other.y + randomCoordinate(random, 1)}; // short
    default:
        return {randomCoordinate(random, range), randomCoordinate(random, range)};
    }
}

TEST(LineQuadLanes, SameQuadsAsOneAtATime) {
    std::mt19937 random(4242);
    for (int trial = 0; trial < 200000; ++trial) {
        const float range = trial % 10 == 0 ? 4.0e6f : 300.0f;
        const int width = 1 + int(random() % 4);
        YDownPoint a[kLineLanes], b[kLineLanes];
        for (int k = 0; k < kLineLanes; ++k) {
            a[k] = {randomCoordinate(random, range), randomCoordinate(random, range)};
            b[k] = randomEnd(random, a[k], range);
            if (a[k].x == b[k].x && a[k].y == b[k].y) b[k].x += 1.0f; // makeLineQuad wants distinct ends
        }
        LineQuadLanes quads;
        makeLineQuads(a, b, width, quads);
        for (int k = 0; k < kLineLanes; ++k) {
            const LineQuad lane = quads.quad(k), one = makeLineQuad(a[k], b[k], width);
            ASSERT_EQ(lane.xMajor, one.xMajor) << trial;
            ASSERT_EQ(lane.width, one.width) << trial;
            for (int corner = 0; corner < 4; ++corner) {
                ASSERT_EQ(lane.x[corner], one.x[corner])
                    << "trial " << trial << " (" << a[k].x << ", " << a[k].y << ") to (" << b[k].x << ", "
                    << b[k].y << ")";
                ASSERT_EQ(lane.y[corner], one.y[corner]) << trial;
            }
        }
    }
}

// What drawSolidLineQuad and drawThinLineEightWide compute for a one-pixel-wide quad: the box within
// `clip`, then the live steps and the lower side's first covered pixel from the quad's edges.
struct WalkSetUp {
    bool draws = false;
    ThinLine line;
    ThinLineStart start;
};

WalkSetUp setUpFromEdges(const LineQuad& quad, const PixelBounds& clip, int height) {
    WalkSetUp out;
    const int64_t minX = *std::min_element(quad.x, quad.x + 4), maxX = *std::max_element(quad.x, quad.x + 4);
    const int64_t minY = *std::min_element(quad.y, quad.y + 4), maxY = *std::max_element(quad.y, quad.y + 4);
    const int64_t x0 = std::max<int64_t>(clip.x0, (minX + kSubpixelOne - 1) >> kSubpixelBits);
    const int64_t x1 = std::min<int64_t>(clip.x1, (maxX + kSubpixelOne - 1) >> kSubpixelBits);
    const int64_t rowDown0 = std::max<int64_t>(height - clip.y1, (minY + kSubpixelOne) >> kSubpixelBits);
    const int64_t rowDown1 = std::min<int64_t>(height - clip.y0, (maxY + kSubpixelOne) >> kSubpixelBits);
    ThinLine& line = out.line;
    line.majorBegin = quad.xMajor ? x0 : rowDown0;
    line.majorEnd = quad.xMajor ? x1 : rowDown1;
    line.minorBegin = quad.xMajor ? rowDown0 : x0;
    line.minorEnd = quad.xMajor ? rowDown1 : x1;
    if (line.majorBegin >= line.majorEnd || line.minorBegin >= line.minorEnd) return out;
    const std::optional<LineEdges> edges = lineEdgesOf(quad);
    if (!edges) return out;
    const MajorRange live = liveMajors(*edges, line.majorBegin, line.majorEnd);
    if (live.begin >= live.end) return out;
    const FirstCovered first(edges->lowerSide, live.begin);
    out.draws = true;
    out.start.liveBegin = live.begin;
    out.start.liveEnd = live.end;
    out.start.minor0 = int32_t(first.minor());
    out.start.value0 = double(first.value());
    out.start.stepMajor = double(first.edge().stepMajor);
    out.start.stepMinor = double(first.edge().stepMinor);
    return out;
}

TEST(ThinLineSetUp, SameAsFromTheQuadsEdges) {
    if (!hasEightWidePath()) GTEST_SKIP() << "no AVX2";
    std::mt19937 random(4243);
    int compared = 0, drawn = 0;
    for (int trial = 0; trial < 100000; ++trial) {
        // Mostly lines near a framebuffer a few hundred pixels high; some far out or thousands long.
        const float range = trial % 10 == 0 ? 4.0e6f : trial % 10 == 1 ? 2100.0f : 300.0f;
        const int height = 1 + int(random() % 600);
        PixelBounds clip;
        clip.x0 = int(random() % 300);
        clip.x1 = clip.x0 + int(random() % 400);
        clip.y0 = int(random() % unsigned(height));
        clip.y1 = clip.y0 + int(random() % unsigned(height - clip.y0 + 1));
        YDownPoint a[kLineLanes], b[kLineLanes];
        for (int k = 0; k < kLineLanes; ++k) {
            a[k] = {randomCoordinate(random, range), randomCoordinate(random, range)};
            b[k] = randomEnd(random, a[k], range);
            if (a[k].x == b[k].x && a[k].y == b[k].y) b[k].x += 1.0f;
        }
        LineQuadLanes quads;
        makeLineQuads(a, b, 1, quads);
        ThinLine lines[kLineLanes];
        ThinLineStart starts[kLineLanes];
        const int setUp = setUpThinLines(quads, clip, height, lines, starts);
        for (int k = 0; k < kLineLanes; ++k) {
            const LineQuad quad = quads.quad(k);
            const int64_t majorExtent = std::abs(quad.xMajor ? quad.x[0] - quad.x[1] : quad.y[0] - quad.y[1]);
            const int64_t minorExtent = std::abs(quad.xMajor ? quad.y[0] - quad.y[1] : quad.x[0] - quad.x[1]);
            // Lanes shorter than 4096 pixels both ways are set up; others may be left.
            const bool short4096 = majorExtent < (1 << 20) && minorExtent < (1 << 20);
            ASSERT_EQ(bool((setUp >> k) & 1), short4096) << trial;
            if (!short4096) continue;
            const WalkSetUp expected = setUpFromEdges(quad, clip, height);
            const ThinLine& line = lines[k];
            const ThinLineStart& start = starts[k];
            const bool draws = line.majorBegin < line.majorEnd && line.minorBegin < line.minorEnd &&
                               start.liveBegin < start.liveEnd;
            ++compared;
            const auto where = [&] {
                return testing::Message() << "trial " << trial << " (" << a[k].x << ", " << a[k].y << ") to ("
                                          << b[k].x << ", " << b[k].y << ")";
            };
            ASSERT_EQ(draws, expected.draws) << where();
            if (!draws) continue;
            ++drawn;
            ASSERT_EQ(line.xMajor, quad.xMajor) << where();
            ASSERT_EQ(line.majorBegin, expected.line.majorBegin) << where();
            ASSERT_EQ(line.majorEnd, expected.line.majorEnd) << where();
            ASSERT_EQ(line.minorBegin, expected.line.minorBegin) << where();
            ASSERT_EQ(line.minorEnd, expected.line.minorEnd) << where();
            ASSERT_EQ(start.liveBegin, expected.start.liveBegin) << where();
            ASSERT_EQ(start.liveEnd, expected.start.liveEnd) << where();
            ASSERT_EQ(start.minor0, expected.start.minor0) << where();
            ASSERT_EQ(start.value0, expected.start.value0) << where();
            ASSERT_EQ(start.stepMajor, expected.start.stepMajor) << where();
            ASSERT_EQ(start.stepMinor, expected.start.stepMinor) << where();
        }
    }
    // Not vacuous: most lanes are compared, and many draw (most random lines miss the clip box).
    EXPECT_GT(compared, 350000);
    EXPECT_GT(drawn, 25000);
}

} // namespace
} // namespace swgl::raster
