// makeLineQuads (four lines in SSE2 lanes) against makeLineQuad one line at a time: the same corners,
// orientation and width for random lines, many of them with ends on the pixel grid's centres, edges
// and quarter points (where the diamond-exit decisions and the snapping turn), axis-aligned, diagonal,
// a fraction of a pixel long, and far from the origin.

#include "raster/line_quad.h"

#include <gtest/gtest.h>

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
        YDownPoint a[4], b[4];
        for (int k = 0; k < 4; ++k) {
            a[k] = {randomCoordinate(random, range), randomCoordinate(random, range)};
            b[k] = randomEnd(random, a[k], range);
            if (a[k].x == b[k].x && a[k].y == b[k].y) b[k].x += 1.0f; // makeLineQuad wants distinct ends
        }
        LineQuad lanes[4];
        makeLineQuads(a, b, width, lanes);
        for (int k = 0; k < 4; ++k) {
            const LineQuad one = makeLineQuad(a[k], b[k], width);
            ASSERT_EQ(lanes[k].xMajor, one.xMajor) << trial;
            ASSERT_EQ(lanes[k].width, one.width) << trial;
            for (int corner = 0; corner < 4; ++corner) {
                ASSERT_EQ(lanes[k].x[corner], one.x[corner])
                    << "trial " << trial << " (" << a[k].x << ", " << a[k].y << ") to (" << b[k].x << ", "
                    << b[k].y << ")";
                ASSERT_EQ(lanes[k].y[corner], one.y[corner]) << trial;
            }
        }
    }
}

} // namespace
} // namespace swgl::raster
