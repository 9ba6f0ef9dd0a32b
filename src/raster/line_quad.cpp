// The line's parallelogram (line_quad.h): the end decisions, the corners and the edges.

#include "raster/line_quad.h"

#include "raster/fixed_point.h"

#include <algorithm>
#include <cmath>

namespace swgl::raster {

namespace {

// std::round(value * 256) without libm's call: truncate, then step away from zero when the dropped
// part is a half or more. Exact for any value whose product fits 64 bits: a float minus its integer
// part loses nothing, and from 2^23 up every float is an integer.
int64_t snapHalfAway(float value) {
    const float scaled = value * float(kSubpixelOne);
    const int64_t truncated = int64_t(scaled);
    const float dropped = scaled - float(truncated);
    return truncated + int64_t(dropped >= 0.5f) - int64_t(dropped <= -0.5f);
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
// the pixel when it crosses the diamond on its way out of (start) or into (end) the pixel. Every test
// is evaluated and the answers combined without branches: which way each goes depends on where the
// line happens to end, so branches would mispredict about every other line.
bool endLightsPixel(const EndPoint& p, float majorDelta, float minorDelta, float slope, bool xMajor,
                    bool first) {
    const bool insideDiamond = std::fabs(p.along) + std::fabs(p.across) < 0.5f;
    // `majorDelta` and `minorDelta` are start - end, as llvmpipe's setup computes them. Its x- and
    // y-major tests negate different sides, which matters for offsets of exactly 0.
    const bool pointsBackwards = xMajor ? nonNegative(p.along) == nonNegative(-majorDelta)
                                        : nonNegative(-p.along) == nonNegative(majorDelta);
    const bool acrossAgrees = xMajor ? nonNegative(-p.across) == nonNegative(minorDelta)
                                     : nonNegative(p.across) == nonNegative(-minorDelta);
    const float intersect = p.fracAcross + p.along * slope;
    // Only the y-major end test admits an intersection at exactly 0.
    const bool admitsZero = !xMajor && !first;
    const bool crosses = (intersect < 1.0f) & (admitsZero ? intersect >= 0.0f : intersect > 0.0f);
    // The start: lit unless it points backwards, at once when the offset across disagrees, else when the
    // line crosses. The end: the mirror image.
    const bool decided =
        first ? (!pointsBackwards) & ((!acrossAgrees) | crosses) : pointsBackwards & (acrossAgrees | crosses);
    return insideDiamond ? first : decided;
}

} // namespace

int lineWidthInPixels(float width) {
    return std::max(1, int(std::lround(std::min(width, 1.0e6f))));
}

// Coordinates are swapped for y-major lines so that one routine handles both; llvmpipe's y-major code
// mirrors its x-major code except where noted.
LineQuad makeLineQuad(YDownPoint a, YDownPoint b, int width) {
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
    quad.xMajor = xMajor;
    quad.width = width;
    for (int i = 0; i < 4; ++i) {
        quad.x[i] = xMajor ? major[i] : minor[i];
        quad.y[i] = xMajor ? minor[i] : major[i];
    }
    return quad;
}

} // namespace swgl::raster
