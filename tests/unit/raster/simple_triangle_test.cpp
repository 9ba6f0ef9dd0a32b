// The queue's fast path for simple targets (drawSimpleTriangleEightWide) against drawTriangle: random
// triangles under random simple states must leave the same bytes in colour and depth.

#include "raster/simple_span.h"
#include "test_framebuffer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace swgl::raster {
namespace {

using test::TestFramebuffer;

// A vertex in the queue's layout: x, y, z, 1/w, then R, G, B, A (and four floats of padding the
// fast path must not read as colour).
struct QueuedVertex {
    float floats[12];
};

QueuedVertex queued(const RasterVertex& v) {
    QueuedVertex out{{v.x, v.y, v.z, v.invW, v.varyings[0], v.varyings[1], v.varyings[2], v.varyings[3], 7.0f,
                      -3.0f, 0.25f, 9.0f}};
    return out;
}

RasterState randomSimpleState(std::mt19937& random, int width, int height) {
    RasterState state;
    state.depthTest = random() % 4 != 0;
    state.depthFunc = CompareFunc(random() % 8);
    state.depthWrite = random() % 3 != 0;
    state.flatShading = random() % 4 == 0;
    state.perspectiveCorrect = random() % 3 != 0;
    state.numVaryings = 4 + 4 * int(random() % 2);
    state.offsetFill = random() % 3 == 0;
    state.offsetFactor = float(int(random() % 5) - 2);
    state.offsetUnits = float(int(random() % 200) - 100);
    state.scissorTest = random() % 3 == 0;
    state.scissor = {int(random() % width) - 4, int(random() % height) - 4, int(random() % width),
                     int(random() % height)};
    return state;
}

RasterVertex randomVertex(std::mt19937& random, float centreX, float centreY, float reach) {
    std::uniform_real_distribution<float> offset(-reach, reach), unit(0.0f, 1.0f), colour(-0.2f, 1.2f);
    RasterVertex v{};
    v.x = centreX + offset(random);
    v.y = centreY + offset(random);
    v.z = unit(random) * 1.1f - 0.05f;
    // 1/w of 1 on every corner sometimes: drawTriangle then interpolates linearly.
    v.invW = random() % 3 == 0 ? 1.0f : 0.05f + unit(random) * 2.0f;
    for (int c = 0; c < 4; ++c)
        v.varyings[c] = colour(random);
    // Now and then a corner far out (usable, or beyond kMaxWindowCoordinate) or not a number.
    const float farOut[3] = {2.0e6f, -3.0e6f, std::numeric_limits<float>::quiet_NaN()};
    if (random() % 64 == 0) (random() % 2 ? v.x : v.y) = farOut[random() % 3];
    return v;
}

TEST(SimpleTriangle, MatchesDrawTriangleOnRandomTrianglesAndStates) {
    if (!hasEightWidePath()) GTEST_SKIP() << "no AVX2 here: the fast path does not exist";
    constexpr int kWidth = 67, kHeight = 53;
    std::mt19937 random(20261213);
    std::uniform_real_distribution<float> centreX(-4.0f, kWidth + 4.0f), centreY(-4.0f, kHeight + 4.0f);
    int fastDraws = 0;
    for (int round = 0; round < 300; ++round) {
        const RasterState state = randomSimpleState(random, kWidth, kHeight);
        TestFramebuffer expected(kWidth, kHeight), actual(kWidth, kHeight);
        const SimpleTriangleTarget target = simpleTriangleTargetOf(state, actual.view());
        ASSERT_TRUE(target.usable);
        // Sub-pixel, small and large triangles, overlapping so that the depth test decides.
        const float reach = round % 3 == 0 ? 1.5f : round % 3 == 1 ? 6.0f : 40.0f;
        for (int i = 0; i < 40; ++i) {
            const float x = centreX(random), y = centreY(random);
            const RasterVertex v[4] = {randomVertex(random, x, y, reach), randomVertex(random, x, y, reach),
                                       randomVertex(random, x, y, reach), randomVertex(random, x, y, reach)};
            const RasterVertex& provoking = state.flatShading ? v[3] : v[0];
            drawTriangle(state, expected.view(), v[0], v[1], v[2], provoking);
            const QueuedVertex corners[4] = {queued(v[0]), queued(v[1]), queued(v[2]), queued(v[3])};
            const float* const cornerFloats[3] = {corners[0].floats, corners[1].floats, corners[2].floats};
            if (drawSimpleTriangleEightWide(target, cornerFloats, corners[3].floats, {})) {
                ++fastDraws;
            } else {
                drawTriangle(state, actual.view(), v[0], v[1], v[2], provoking);
            }
        }
        ASSERT_EQ(expected.color, actual.color) << "round " << round;
        ASSERT_EQ(expected.depth, actual.depth) << "round " << round;
    }
    EXPECT_GT(fastDraws, 300 * 40 / 2); // most triangles are small enough for the fast path
}

// drawSimpleTriangleEightWide for one triangle, or drawTriangle where it declines: what the queue did
// before batches.
void drawOneAtATime(const RasterState& state, TestFramebuffer& fb, const RasterVertex v[4],
                    const QueuedVertex corners[4], const RowSubset& rows) {
    const SimpleTriangleTarget target = simpleTriangleTargetOf(state, fb.view());
    const float* const cornerFloats[3] = {corners[0].floats, corners[1].floats, corners[2].floats};
    if (drawSimpleTriangleEightWide(target, cornerFloats, corners[3].floats, rows)) return;
    drawTriangle(state, fb.view(), v[0], v[1], v[2], state.flatShading ? v[3] : v[0], rows);
}

// The batched set-up (lanes of up to eight triangles) against one triangle at a time: batches of every
// size, triangles within and beyond the lanes' 64-pixel bound, clockwise and not, degenerate, far out
// and NaN corners, on every row and on one worker's of two.
TEST(SimpleTriangle, BatchesMatchOneTriangleAtATime) {
    if (!hasEightWidePath()) GTEST_SKIP() << "no AVX2 here: the fast path does not exist";
    constexpr int kWidth = 150, kHeight = 97;
    std::mt19937 random(20261214);
    std::uniform_real_distribution<float> centreX(-4.0f, kWidth + 4.0f), centreY(-4.0f, kHeight + 4.0f);
    int batchedTriangles = 0, leftToDrawTriangle = 0;
    for (int round = 0; round < 400; ++round) {
        const RasterState state = randomSimpleState(random, kWidth, kHeight);
        TestFramebuffer expected(kWidth, kHeight), actual(kWidth, kHeight);
        const SimpleTriangleTarget target = simpleTriangleTargetOf(state, actual.view());
        ASSERT_TRUE(target.usable);
        const RowSubset rows = round % 3 == 0 ? RowSubset{int(random() % 2), 2, 4} : RowSubset{};
        const float reaches[5] = {1.5f, 6.0f, 30.0f, 90.0f, 250.0f};
        for (int batch = 0; batch < 12; ++batch) {
            const int count = 1 + int(random() % kSimpleTriangleBatch);
            RasterVertex v[kSimpleTriangleBatch][4];
            QueuedVertex corners[kSimpleTriangleBatch][4];
            for (int i = 0; i < count; ++i) {
                const float x = centreX(random), y = centreY(random), reach = reaches[random() % 5];
                for (int k = 0; k < 4; ++k)
                    v[i][k] = randomVertex(random, x, y, reach);
                // Corners on a quarter-pixel grid now and then: edges through pixel centres, where
                // the fill rule decides.
                if (random() % 3 == 0)
                    for (RasterVertex& corner : v[i]) {
                        corner.x = std::round(corner.x * 4.0f) / 4.0f;
                        corner.y = std::round(corner.y * 4.0f) / 4.0f;
                    }
                if (random() % 16 == 0) v[i][2] = v[i][1]; // no area
                for (int k = 0; k < 4; ++k)
                    corners[i][k] = queued(v[i][k]);
                drawOneAtATime(state, expected, v[i], corners[i], rows);
            }
            const float* cornerFloats[kSimpleTriangleBatch][3];
            const float* provoking[kSimpleTriangleBatch];
            for (int i = 0; i < count; ++i) {
                for (int k = 0; k < 3; ++k)
                    cornerFloats[i][k] = corners[i][k].floats;
                provoking[i] = corners[i][3].floats;
            }
            // As the queue does: a triangle the batch leaves goes to drawTriangle, the rest to the next
            // batch.
            for (int first = 0; first < count;) {
                const int drawn = drawSimpleTrianglesEightWide(target, cornerFloats + first,
                                                               provoking + first, count - first, rows);
                batchedTriangles += drawn;
                first += drawn;
                if (first == count) break;
                ++leftToDrawTriangle;
                const RasterVertex* left = v[first];
                drawTriangle(state, actual.view(), left[0], left[1], left[2],
                             state.flatShading ? left[3] : left[0], rows);
                ++first;
            }
        }
        ASSERT_EQ(expected.color, actual.color) << "round " << round;
        ASSERT_EQ(expected.depth, actual.depth) << "round " << round;
    }
    EXPECT_GT(batchedTriangles, 400 * 12 * 2);
    EXPECT_GT(leftToDrawTriangle, 0); // the large ones
}

TEST(SimpleTriangle, TargetsOutsideTheSimplePathAreNotUsable) {
    TestFramebuffer fb(8, 8);
    RasterState blended;
    blended.blend.enabled = true;
    EXPECT_FALSE(simpleTriangleTargetOf(blended, fb.view()).usable);
    RasterState colourElsewhere;
    colourElsewhere.colorVarying = 4;
    colourElsewhere.numVaryings = 8;
    EXPECT_FALSE(simpleTriangleTargetOf(colourElsewhere, fb.view()).usable);
    RasterState maskedRed;
    maskedRed.colorWrite[0] = false;
    EXPECT_FALSE(simpleTriangleTargetOf(maskedRed, fb.view()).usable);
}

} // namespace
} // namespace swgl::raster

namespace swgl::raster {
namespace {

// A random triangle's small-triangle edges and box over a framebuffer (false: not small, or empty).
bool randomSmallTriangle(std::mt19937& random, int width, int height, SmallTriangleEdges* edges,
                         PixelBounds* box) {
    std::uniform_real_distribution<float> centre(-3.0f, float(width) + 3.0f), offset(-9.0f, 9.0f);
    const float x = centre(random), y = centre(random) * float(height) / float(width);
    SnappedPoint p[3];
    for (SnappedPoint& corner : p)
        if (!snapPoint(x + offset(random), y + offset(random), &corner)) return false;
    const int64_t area = snappedArea(p[0], p[1], p[2]);
    if (area == 0) return false;
    if (area < 0) std::swap(p[1], p[2]);
    *box = coverageBounds(p, PixelBounds{0, 0, width, height});
    const EdgeFunction edge[3] = {makeEdge(p[0], p[1]), makeEdge(p[1], p[2]), makeEdge(p[2], p[0])};
    return !box->empty() && toSmallTriangleEdges(edge, *box, edges);
}

Plane randomPlane(std::mt19937& random, float scale) {
    std::uniform_real_distribution<float> value(-scale, scale);
    return Plane{value(random), value(random) * 0.05f, value(random) * 0.05f};
}

// The eight- and sixteen-wide kernels draw the same bytes, also at the row's end (a width that is no
// multiple of sixteen) and under every depth function, flat or not, perspective or not.
TEST(SimpleTriangle, SixteenWideKernelsMatchEightWide) {
    if (!hasSixteenWidePath()) GTEST_SKIP() << "no AVX-512 here";
    constexpr int kWidth = 45, kHeight = 31;
    std::mt19937 random(1213);
    for (int round = 0; round < 200; ++round) {
        TestFramebuffer eight(kWidth, kHeight), sixteen(kWidth, kHeight);
        Plane planes[6] = {randomPlane(random, 1.2f), randomPlane(random, 2.0f), randomPlane(random, 1.2f),
                           randomPlane(random, 1.2f), randomPlane(random, 1.2f), randomPlane(random, 1.2f)};
        planes[1].a0 += 2.5f; // 1/w mostly positive
        const bool flat = random() % 4 == 0, perspective = random() % 2 == 0, depthTest = random() % 4 != 0;
        const CompareFunc func = CompareFunc(random() % 8);
        const bool depthWrite = random() % 3 != 0;
        auto spanOver = [&](TestFramebuffer& fb) {
            return SimpleSpan{
                &planes[0],  &planes[1],  &planes[2],      flat,
                perspective, 0x80402010u, fb.color.data(), depthTest ? fb.depth.data() : nullptr,
                kWidth,      func,        depthWrite};
        };
        for (int i = 0; i < 30; ++i) {
            SmallTriangleEdges edges;
            PixelBounds box;
            if (random() % 4 == 0) {
                // A span, through the span kernels.
                const int py = int(random() % kHeight), x0 = int(random() % kWidth);
                const int x1 = std::min(kWidth, x0 + 1 + int(random() % 40));
                SimpleSpan rowSpan = spanOver(eight);
                rowSpan.colorRow += size_t(py) * kWidth * 4;
                if (rowSpan.depthRow) rowSpan.depthRow += size_t(py) * kWidth;
                shadeSimpleSpanEightWide(rowSpan, py, x0, x1);
                rowSpan = spanOver(sixteen);
                rowSpan.colorRow += size_t(py) * kWidth * 4;
                if (rowSpan.depthRow) rowSpan.depthRow += size_t(py) * kWidth;
                shadeSimpleSpanSixteenWide(rowSpan, py, x0, x1);
                continue;
            }
            if (!randomSmallTriangle(random, kWidth, kHeight, &edges, &box)) continue;
            shadeSmallTriangleEightWide(spanOver(eight), edges, box, {});
            shadeSmallTriangleSixteenWide(spanOver(sixteen), edges, box, {});
        }
        ASSERT_EQ(eight.color, sixteen.color) << "round " << round;
        ASSERT_EQ(eight.depth, sixteen.depth) << "round " << round;
    }
}

} // namespace
} // namespace swgl::raster
