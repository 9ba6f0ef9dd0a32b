// The line's parallelogram (line_quad.h): the end decisions, the corners and the edges.

#include "raster/line_quad.h"

#include "raster/fixed_point.h"
#include "raster/line_eight_wide.h"
#include "raster/line_quad_lanes.h"
#include "raster/simple_span.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace swgl::raster {

namespace {

// Four coordinates at once: SSE2 has neither a floor nor a rounding instruction, and done one at a
// time the floors and snaps were a third of a line's setup. |value| stays below 2^22 (the caller's
// isUsableCoordinate, a pixel's shift and the flip to y down), so 256 times it fits 32-bit lanes.
struct FourCoordinates {
    float value[4];
};

#if defined(__SSE2__)
// std::floor of each lane: truncation, stepped down by one where it rounded a negative value up.
__m128 floorLanes(__m128 value) {
    const __m128 truncated = _mm_cvtepi32_ps(_mm_cvttps_epi32(value));
    const __m128 roundedUp = _mm_cmpgt_ps(truncated, value);
    return _mm_sub_ps(truncated, _mm_and_ps(roundedUp, _mm_set1_ps(1.0f)));
}

// std::round(value * 256) of each lane (snapHalfAway below).
__m128i snapLanesHalfAway(__m128 value) {
    const __m128 scaled = _mm_mul_ps(value, _mm_set1_ps(float(kSubpixelOne)));
    const __m128i truncated = _mm_cvttps_epi32(scaled);
    const __m128 dropped = _mm_sub_ps(scaled, _mm_cvtepi32_ps(truncated));
    // The comparisons' all-ones lanes are -1: subtract the upward step, add the downward one.
    const __m128i up = _mm_castps_si128(_mm_cmpge_ps(dropped, _mm_set1_ps(0.5f)));
    const __m128i down = _mm_castps_si128(_mm_cmple_ps(dropped, _mm_set1_ps(-0.5f)));
    return _mm_add_epi32(_mm_sub_epi32(truncated, up), down);
}
#endif

// std::floor of each.
FourCoordinates floorOf(const FourCoordinates& in) {
    FourCoordinates out;
#if defined(__SSE2__)
    _mm_storeu_ps(out.value, floorLanes(_mm_loadu_ps(in.value)));
#else
    for (int i = 0; i < 4; ++i)
        out.value[i] = std::floor(in.value[i]);
#endif
    return out;
}

// std::round(value * 256) of each, without libm: truncate, then step away from zero when the dropped
// part is a half or more. Exact: a float minus its integer part loses nothing, and from 2^23 up every
// float is an integer.
void snapHalfAway(const FourCoordinates& in, int64_t out[4]) {
#if defined(__SSE2__)
    int32_t snapped[4];
    _mm_storeu_si128(reinterpret_cast<__m128i*>(snapped), snapLanesHalfAway(_mm_loadu_ps(in.value)));
    for (int i = 0; i < 4; ++i)
        out[i] = snapped[i];
#else
    for (int i = 0; i < 4; ++i) {
        const float scaled = in.value[i] * float(kSubpixelOne);
        const int64_t truncated = int64_t(scaled);
        const float dropped = scaled - float(truncated);
        out[i] = truncated + int64_t(dropped >= 0.5f) - int64_t(dropped <= -0.5f);
    }
#endif
}
bool nonNegative(float value) {
    return value >= 0.0f;
}

// condition ? whenSet : otherwise, in bitwise operations: the compiler kept branches for these
// selects, and which way they go changes from line to line (x- or y-major, the ends' positions).
bool pick(bool condition, bool whenSet, bool otherwise) {
    return (condition & whenSet) | (!condition & otherwise);
}
float pick(bool condition, float whenSet, float otherwise) {
    const uint32_t mask = 0u - uint32_t(condition);
    return std::bit_cast<float>((std::bit_cast<uint32_t>(whenSet) & mask) |
                                (std::bit_cast<uint32_t>(otherwise) & ~mask));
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
[[gnu::always_inline]] inline bool endLightsPixel(const EndPoint& p, float majorDelta, float minorDelta,
                                                  float slope, bool xMajor, bool first) {
    const bool insideDiamond = std::fabs(p.along) + std::fabs(p.across) < 0.5f;
    // `majorDelta` and `minorDelta` are start - end, as llvmpipe's setup computes them. Its x- and
    // y-major tests negate different sides, which matters for offsets of exactly 0.
    const bool pointsBackwards = pick(xMajor, nonNegative(p.along) == nonNegative(-majorDelta),
                                      nonNegative(-p.along) == nonNegative(majorDelta));
    const bool acrossAgrees = pick(xMajor, nonNegative(-p.across) == nonNegative(minorDelta),
                                   nonNegative(p.across) == nonNegative(-minorDelta));
    const float intersect = p.fracAcross + p.along * slope;
    // Only the y-major end test admits an intersection at exactly 0.
    const bool admitsZero = !xMajor && !first;
    const bool crosses = (intersect < 1.0f) & pick(admitsZero, intersect >= 0.0f, intersect > 0.0f);
    // The start: lit unless it points backwards, at once when the offset across disagrees, else when the
    // line crosses. The end: the mirror image.
    const bool decided =
        first ? (!pointsBackwards) & ((!acrossAgrees) | crosses) : pointsBackwards & (acrossAgrees | crosses);
    return pick(insideDiamond, first, decided);
}

// The quad of snapped ends (major and minor coordinates, first from the end llvmpipe starts at), as
// LineQuadLanes lays its corners out.
LineQuad quadOfEnds(bool xMajor, int width, int64_t firstMajor, int64_t lastMajor, int64_t firstMinor,
                    int64_t lastMinor) {
    LineQuad quad;
    quad.xMajor = xMajor;
    quad.width = width;
    // Stored one corner coordinate at a time: gathered into arrays first, the compiler copied them with
    // 16-byte loads of pairs just stored as 8-byte words, which stall (store forwarding fails).
    int64_t* major = xMajor ? quad.x : quad.y;
    int64_t* minor = xMajor ? quad.y : quad.x;
    const int64_t halfWidth = int64_t(width) * kSubpixelOne / 2;
    major[0] = major[3] = firstMajor;
    major[1] = major[2] = lastMajor;
    minor[0] = firstMinor - halfWidth;
    minor[1] = lastMinor - halfWidth;
    minor[2] = lastMinor + halfWidth;
    minor[3] = firstMinor + halfWidth;
    return quad;
}

} // namespace

// Coordinates are swapped for y-major lines so that one routine handles both; llvmpipe's y-major code
// mirrors its x-major code except where noted.
LineQuad makeLineQuad(YDownPoint a, YDownPoint b, int width) {
    const bool xMajor = std::fabs(a.x - b.x) >= std::fabs(a.y - b.y);
    // major/minor coordinates of both ends
    float aMajor = pick(xMajor, a.x, a.y), aMinor = pick(xMajor, a.y, a.x);
    float bMajor = pick(xMajor, b.x, b.y), bMinor = pick(xMajor, b.y, b.x);
    const float majorDelta = aMajor - bMajor, minorDelta = aMinor - bMinor;
    const float slope = minorDelta / majorDelta;
    const FourCoordinates floors = floorOf({{aMajor, aMinor, bMajor, bMinor}});
    const float aMinorFraction = aMinor - floors.value[1], bMinorFraction = bMinor - floors.value[3];
    EndPoint start{aMajor - floors.value[0] - 0.5f, aMinorFraction - 0.5f, aMinorFraction};
    EndPoint end{bMajor - floors.value[2] - 0.5f, bMinorFraction - 0.5f, bMinorFraction};
    end.across = pick(end.across == -0.5f && minorDelta < 0.0f, 0.5f, end.across);
    const bool drawStart = endLightsPixel(start, majorDelta, minorDelta, slope, xMajor, true);
    const bool drawEnd = endLightsPixel(end, majorDelta, minorDelta, slope, xMajor, false);

    // Would the end edges reach each end's pixel centre unmoved? x-major: the right end edge is
    // the inclusive one; y-major (bottom-edge fill rule, y down): the lower one. If the answer
    // disagrees with the diamond rule, that end moves along the line to its pixel's far side.
    const bool increasing = majorDelta < 0.0f; // the line runs towards larger major coordinates
    const auto reaches = [&](float along, bool startEnd) {
        const bool forward = startEnd == increasing; // start of an increasing line, end of a decreasing one
        return pick(xMajor, pick(forward, along <= 0.0f, along > 0.0f),
                    pick(forward, along < 0.0f, along >= 0.0f));
    };
    const float towardsFarSide = pick(increasing, -0.5f, 0.5f);
    const float startShift =
        pick(reaches(start.along, true) != drawStart, -start.along + towardsFarSide, 0.0f);
    const float endShift = pick(reaches(end.along, false) != drawEnd, -end.along + towardsFarSide, 0.0f);

    aMajor += startShift;
    aMinor += startShift * slope;
    bMajor += endShift;
    bMinor += endShift * slope;
    int64_t snapped[4];
    snapHalfAway({{aMajor - 0.5f, aMinor - 0.5f, bMajor - 0.5f, bMinor - 0.5f}}, snapped);
    // llvmpipe orders the corners from the right-hand (x-major) or upper (y-major) end.
    const bool swapEnds = xMajor ? majorDelta < 0.0f : majorDelta > 0.0f;
    return quadOfEnds(xMajor, width, snapped[swapEnds ? 2 : 0], snapped[swapEnds ? 0 : 2],
                      snapped[swapEnds ? 3 : 1], snapped[swapEnds ? 1 : 3]);
}

#if defined(__SSE2__)

namespace {

// QuadLanes' policy for four SSE2 lanes.
struct FourLines {
    using Floats = __m128;
    using Ints = __m128i;
    static constexpr int kWidth = 4;
    static Floats set1(float value) { return _mm_set1_ps(value); }
    static Floats add(Floats a, Floats b) { return _mm_add_ps(a, b); }
    static Floats sub(Floats a, Floats b) { return _mm_sub_ps(a, b); }
    static Floats mul(Floats a, Floats b) { return _mm_mul_ps(a, b); }
    static Floats div(Floats a, Floats b) { return _mm_div_ps(a, b); }
    static Floats less(Floats a, Floats b) { return _mm_cmplt_ps(a, b); }
    static Floats lessEqual(Floats a, Floats b) { return _mm_cmple_ps(a, b); }
    static Floats greater(Floats a, Floats b) { return _mm_cmpgt_ps(a, b); }
    static Floats greaterEqual(Floats a, Floats b) { return _mm_cmpge_ps(a, b); }
    static Floats equal(Floats a, Floats b) { return _mm_cmpeq_ps(a, b); }
    static Floats bitAnd(Floats a, Floats b) { return _mm_and_ps(a, b); }
    static Floats bitOr(Floats a, Floats b) { return _mm_or_ps(a, b); }
    static Floats bitXor(Floats a, Floats b) { return _mm_xor_ps(a, b); }
    static Floats andNot(Floats a, Floats b) { return _mm_andnot_ps(a, b); }
    static Floats floor(Floats value) { return floorLanes(value); }
    static Ints snapHalfAway(Floats value) { return snapLanesHalfAway(value); }
    static Ints asInts(Floats mask) { return _mm_castps_si128(mask); }
    static Ints selectInts(Ints mask, Ints whenSet, Ints otherwise) {
        return _mm_or_si128(_mm_and_si128(mask, whenSet), _mm_andnot_si128(mask, otherwise));
    }
    static void loadPoints(const YDownPoint* points, Floats& x, Floats& y) {
        x = _mm_setr_ps(points[0].x, points[1].x, points[2].x, points[3].x);
        y = _mm_setr_ps(points[0].y, points[1].y, points[2].y, points[3].y);
    }
    static void storeInts(int32_t* out, Ints value) {
        _mm_store_si128(reinterpret_cast<__m128i*>(out), value);
    }
};

} // namespace

void makeLineQuads(const YDownPoint a[kLineLanes], const YDownPoint b[kLineLanes], int width,
                   LineQuadLanes& out) {
    out.width = width;
    if (hasEightWidePath() && makeLineQuadsEightWide(a, b, out)) return;
    for (int first = 0; first < kLineLanes; first += FourLines::kWidth)
        QuadLanes<FourLines>::make(a + first, b + first, first, out);
}

#else

void makeLineQuads(const YDownPoint a[kLineLanes], const YDownPoint b[kLineLanes], int width,
                   LineQuadLanes& out) {
    out.width = width;
    for (int k = 0; k < kLineLanes; ++k) {
        const LineQuad quad = makeLineQuad(a[k], b[k], width);
        const int64_t* major = quad.xMajor ? quad.x : quad.y;
        const int64_t* minor = quad.xMajor ? quad.y : quad.x;
        const int64_t halfWidth = int64_t(width) * kSubpixelOne / 2;
        out.firstMajor[k] = int32_t(major[0]);
        out.lastMajor[k] = int32_t(major[1]);
        out.firstMinor[k] = int32_t(minor[0] + halfWidth);
        out.lastMinor[k] = int32_t(minor[1] + halfWidth);
        out.xMajor[k] = quad.xMajor ? -1 : 0;
    }
}

#endif

LineQuad LineQuadLanes::quad(int k) const {
    return quadOfEnds(xMajor[k] != 0, width, firstMajor[k], lastMajor[k], firstMinor[k], lastMinor[k]);
}

} // namespace swgl::raster
