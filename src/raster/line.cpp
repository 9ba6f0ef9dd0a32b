// Lines (GL 1.5 sections 3.4.1 and 3.4.2), as llvmpipe's line setup draws non-smooth lines of any
// width (lp_setup_line.c; st/mesa leaves wide lines to it, not to draw's wide-line stage).
//
// llvmpipe turns each line into a parallelogram in its y-down framebuffer: an x-major line is
// widened vertically, a y-major one horizontally, by round(width) / 2 pixels each side (util_iround,
// so 1.5 draws 2 pixels and 2.5 draws 3). Its two ends are decided by the diamond-exit rule: an end
// that should (or should not) light its pixel but whose end edge would not (would) reach that
// pixel's centre is moved half a pixel along the line. The four corners are then snapped to
// 1/256 pixel and the parallelogram is filled with the triangle fill rule. Snapping the moved
// corners is why a centre that lies exactly on the ideal line can fall either side of it. All of
// this is computed here in llvmpipe's orientation (y down, height fb.height) and mapped back.
// Checked on 400 random lines of widths 1 to 5 against Mesa 22 llvmpipe. Varyings are interpolated
// along the major axis, perspective-correct through 1/w when asked; depth linearly.

#include "raster/edge.h"
#include "raster/fixed_point.h"
#include "raster/fragment_ops.h"
#include "raster/line_stipple.h"
#include "raster/raster.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace swgl::raster {

namespace {

// Fills `out` with the varyings at parameter t in [0, 1] from v0 to v1.
void interpolateLine(const RasterState& state, const RasterVertex& v0, const RasterVertex& v1, float t,
                     int count, float* out) {
    if (state.perspectiveCorrect) {
        const float invW0 = v0.invW * (1.0f - t), invW1 = v1.invW * t;
        const float w = 1.0f / (invW0 + invW1);
        for (int i = 0; i < count; ++i)
            out[i] = (v0.varyings[i] * invW0 + v1.varyings[i] * invW1) * w;
    } else {
        for (int i = 0; i < count; ++i)
            out[i] = v0.varyings[i] + (v1.varyings[i] - v0.varyings[i]) * t;
    }
}

// llvmpipe rounds the width to whole pixels (util_iround: 1.5 -> 2, 2.5 -> 3), at least one.
int lineWidthInPixels(float width) {
    return std::max(1, int(std::lround(std::min(width, 1.0e6f))));
}

struct Point {
    float x, y; // y down
};

// The parallelogram's corners on the 1/256 grid, pixel centres at multiples of 256, y down.
struct LineQuad {
    int64_t x[4], y[4];
};

int64_t snapHalfAway(float value) {
    return int64_t(std::round(value * float(kSubpixelOne)));
}
bool nonNegative(float value) {
    return value >= 0.0f;
}

// Where an end point sits relative to its pixel centre, and the line's slope: the inputs of the
// diamond-exit decisions. `along` is the major-axis offset, `across` the minor one.
struct EndPoint {
    float along, across;
    float fracAcross; // fractional part of the end's minor coordinate
};

// Should the pixel holding the start (first == true) or end point be lit? A point inside the
// diamond |along| + |across| < 1/2 decides alone (start lit, end not); otherwise the line lights
// the pixel when it crosses the diamond on its way out of (start) or into (end) the pixel.
bool endLightsPixel(const EndPoint& p, float majorDelta, float minorDelta, float slope, bool xMajor,
                    bool first) {
    if (std::fabs(p.along) + std::fabs(p.across) < 0.5f) return first;
    // `majorDelta` and `minorDelta` are start - end, as llvmpipe's setup computes them. Its x- and
    // y-major tests negate different sides, which matters for offsets of exactly 0.
    const bool pointsBackwards = xMajor ? nonNegative(p.along) == nonNegative(-majorDelta)
                                        : nonNegative(-p.along) == nonNegative(majorDelta);
    const bool acrossAgrees = xMajor ? nonNegative(-p.across) == nonNegative(minorDelta)
                                     : nonNegative(p.across) == nonNegative(-minorDelta);
    if (first) {
        if (pointsBackwards) return false;
        if (!acrossAgrees) return true;
    } else {
        if (!pointsBackwards) return false;
        if (acrossAgrees) return true;
    }
    const float intersect = p.fracAcross + p.along * slope;
    // Only the y-major end test admits an intersection at exactly 0.
    const bool admitsZero = !xMajor && !first;
    return intersect < 1.0f && (admitsZero ? intersect >= 0.0f : intersect > 0.0f);
}

// Builds the parallelogram of the line from `a` to `b` (y down), `width` whole pixels wide.
// Coordinates are swapped for y-major lines so that one routine handles both; llvmpipe's y-major
// code mirrors its x-major code except where noted.
LineQuad makeLineQuad(Point a, Point b, int width) {
    const bool xMajor = std::fabs(a.x - b.x) >= std::fabs(a.y - b.y);
    // major/minor coordinates of both ends
    float aMajor = xMajor ? a.x : a.y, aMinor = xMajor ? a.y : a.x;
    float bMajor = xMajor ? b.x : b.y, bMinor = xMajor ? b.y : b.x;
    const float majorDelta = aMajor - bMajor, minorDelta = aMinor - bMinor;
    const float slope = minorDelta / majorDelta;
    EndPoint start{aMajor - std::floor(aMajor) - 0.5f, aMinor - std::floor(aMinor) - 0.5f,
                   aMinor - std::floor(aMinor)};
    EndPoint end{bMajor - std::floor(bMajor) - 0.5f, bMinor - std::floor(bMinor) - 0.5f,
                 bMinor - std::floor(bMinor)};
    if (end.across == -0.5f && minorDelta < 0.0f) end.across = 0.5f;
    const bool drawStart = endLightsPixel(start, majorDelta, minorDelta, slope, xMajor, true);
    const bool drawEnd = endLightsPixel(end, majorDelta, minorDelta, slope, xMajor, false);

    // Would the end edges reach each end's pixel centre unmoved? x-major: the right end edge is
    // the inclusive one; y-major (bottom-edge fill rule, y down): the lower one. If the answer
    // disagrees with the diamond rule, that end moves along the line to its pixel's far side.
    const bool increasing = majorDelta < 0.0f; // the line runs towards larger major coordinates
    const auto reaches = [&](float along, bool startEnd) {
        const bool forward = startEnd == increasing; // start of an increasing line, end of a decreasing one
        if (xMajor) return forward ? along <= 0.0f : along > 0.0f;
        return forward ? along < 0.0f : along >= 0.0f;
    };
    const float towardsFarSide = increasing ? -0.5f : 0.5f;
    const float startShift = reaches(start.along, true) != drawStart ? -start.along + towardsFarSide : 0.0f;
    const float endShift = reaches(end.along, false) != drawEnd ? -end.along + towardsFarSide : 0.0f;

    aMajor += startShift;
    aMinor += startShift * slope;
    bMajor += endShift;
    bMinor += endShift * slope;
    const int64_t halfWidth = int64_t(width) * kSubpixelOne / 2;
    const int64_t aMajorFixed = snapHalfAway(aMajor - 0.5f), bMajorFixed = snapHalfAway(bMajor - 0.5f);
    const int64_t aMinorFixed = snapHalfAway(aMinor - 0.5f), bMinorFixed = snapHalfAway(bMinor - 0.5f);
    // llvmpipe orders the corners from the right-hand (x-major) or upper (y-major) end.
    const bool swapEnds = xMajor ? majorDelta < 0.0f : majorDelta > 0.0f;
    const int64_t firstMajor = swapEnds ? bMajorFixed : aMajorFixed,
                  lastMajor = swapEnds ? aMajorFixed : bMajorFixed;
    const int64_t firstMinor = swapEnds ? bMinorFixed : aMinorFixed,
                  lastMinor = swapEnds ? aMinorFixed : bMinorFixed;
    const int64_t major[4] = {firstMajor, lastMajor, lastMajor, firstMajor};
    const int64_t minor[4] = {firstMinor - halfWidth, lastMinor - halfWidth, lastMinor + halfWidth,
                              firstMinor + halfWidth};
    LineQuad quad;
    for (int i = 0; i < 4; ++i) {
        quad.x[i] = xMajor ? major[i] : minor[i];
        quad.y[i] = xMajor ? minor[i] : major[i];
    }
    return quad;
}

// One edge of the quad as an EdgeFunction over y-down pixel centres: covered when >= 0. llvmpipe's
// fill rule (bottom-edge convention): edges with dcdx < 0, or dcdx == 0 and dcdy < 0, are inclusive.
EdgeFunction quadEdge(const LineQuad& q, int i) {
    const int j = (i + 1) % 4;
    const int64_t dcdx = q.y[i] - q.y[j], dcdy = q.x[i] - q.x[j];
    const bool inclusive = dcdx < 0 || (dcdx == 0 && dcdy < 0);
    EdgeFunction e;
    // value(X, Y) = dcdx * (x_i - X) - dcdy * (y_i - Y), > 0 inside; inclusive edges admit 0.
    e.c = dcdx * q.x[i] - dcdy * q.y[i] - (inclusive ? 0 : 1);
    e.stepX = -dcdx * kSubpixelOne;
    e.stepY = dcdy * kSubpixelOne;
    return e;
}

} // namespace

void drawLine(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
              const RasterVertex& v1, const RasterVertex& provoking) {
    int stippleCounter = 0;
    drawLine(state, fb, v0, v1, provoking, &stippleCounter);
}

void drawSolidLine(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
                   const RasterVertex& v1, const RasterVertex& provoking, const RowSubset& rows) {
    if (!isUsableCoordinate(v0.x) || !isUsableCoordinate(v0.y) || !isUsableCoordinate(v1.x) ||
        !isUsableCoordinate(v1.y)) {
        return;
    }
    if (state.colorVarying < 0 || state.colorVarying > kMaxVaryings - 4) return;
    const int count = std::clamp(std::max(state.numVaryings, state.colorVarying + 4), 0, kMaxVaryings);
    const float dx = v1.x - v0.x, dy = v1.y - v0.y;
    if (dx == 0.0f && dy == 0.0f) return;
    const float height = float(fb.height);
    const LineQuad quad =
        makeLineQuad({v0.x, height - v0.y}, {v1.x, height - v1.y}, lineWidthInPixels(state.lineWidth));

    // Pixel bounds as llvmpipe computes them (y down): centres at or right of/below the corners'
    // minimum, the y bound one sub-pixel further for the bottom-edge rule.
    const int64_t minX = *std::min_element(quad.x, quad.x + 4), maxX = *std::max_element(quad.x, quad.x + 4);
    const int64_t minY = *std::min_element(quad.y, quad.y + 4), maxY = *std::max_element(quad.y, quad.y + 4);
    const PixelBounds clip = scissorBounds(state, fb);
    const int64_t x0 = std::max<int64_t>(clip.x0, floorDiv(minX + kSubpixelOne - 1, kSubpixelOne));
    const int64_t x1 = std::min<int64_t>(clip.x1, floorDiv(maxX + kSubpixelOne - 1, kSubpixelOne));
    const int64_t rowDown0 =
        std::max<int64_t>(fb.height - clip.y1, floorDiv(minY + kSubpixelOne, kSubpixelOne));
    const int64_t rowDown1 =
        std::min<int64_t>(fb.height - clip.y0, floorDiv(maxY + kSubpixelOne, kSubpixelOne));
    EdgeFunction edges[4];
    for (int i = 0; i < 4; ++i)
        edges[i] = quadEdge(quad, i);

    const bool xMajor = std::fabs(dx) >= std::fabs(dy);
    const float majorStart = xMajor ? v0.x : v0.y, majorDelta = xMajor ? dx : dy;
    float interpolated[kMaxVaryings];
    Fragment fragment;
    fragment.varyings = state.flatShading ? provoking.varyings : interpolated;
    // Hidden fragments skip interpolation when the order of operations allows it (as triangles do).
    const bool earlyDepth = earlyDepthTest(state, fb);
    fragment.depthTestPassed = earlyDepth;
    for (int64_t rowDown = rowDown0; rowDown < rowDown1; ++rowDown) {
        if (!rows.owns(int(fb.height - 1 - rowDown))) continue;
        int64_t spanX0 = x0, spanX1 = x1;
        for (const EdgeFunction& edge : edges)
            clipSpanToEdge(edge.c + edge.stepY * rowDown, edge.stepX, &spanX0, &spanX1);
        fragment.y = int(fb.height - 1 - rowDown);
        for (int64_t px = spanX0; px < spanX1; ++px) {
            fragment.x = int(px);
            const float centre = xMajor ? float(px) + 0.5f : float(fragment.y) + 0.5f;
            const float t = std::clamp((centre - majorStart) / majorDelta, 0.0f, 1.0f);
            fragment.depth24 = depthToUnorm24(v0.z + (v1.z - v0.z) * t);
            if (earlyDepth && !depthTestPasses(state, fb, fragment.x, fragment.y, fragment.depth24)) continue;
            if (!state.flatShading) interpolateLine(state, v0, v1, t, count, interpolated);
            writeFragment(state, fb, fragment);
        }
    }
}

} // namespace swgl::raster
