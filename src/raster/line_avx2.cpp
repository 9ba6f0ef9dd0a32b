// drawThinLineEightWide (line_eight_wide.h): eight major-axis steps at a time in lanes, over the run of
// steps both end edges admit (liveMajors): the walk's first covered pixels (in closed form), the box,
// the rows owned, parameter, depth, the depth test and colour, every lane rounding as the scalar code
// does. This file alone is compiled with -mavx2 (and without FMA contraction), and only called when the CPU
// has AVX2 (line.cpp asks hasEightWidePath first).

#include "raster/line_eight_wide.h"

#include "raster/fixed_point.h"
#include "raster/line_quad_lanes.h"

#include <climits>
#include <cstdlib>
#include <cstring>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace swgl::raster {

#if defined(__AVX2__)

namespace {

constexpr int kLanes = 8;
// Bands of rows tracked per line (a bit each): a line spanning more is left to the scalar walk.
constexpr int kMaxBands = 32;

__m256 select(__m256 mask, __m256 whenSet, __m256 otherwise) {
    return _mm256_blendv_ps(otherwise, whenSet, mask);
}

// value > 0 ? min(value, 1) : 0, NaN -> 0: floatToUnorm8's and depthToUnorm24's clamp.
__m256 clampUnit(__m256 value) {
    return _mm256_and_ps(_mm256_cmp_ps(value, _mm256_setzero_ps(), _CMP_GT_OQ),
                         _mm256_min_ps(value, _mm256_set1_ps(1.0f)));
}

// lineParameterAt: std::clamp(value, 0, 1), NaN passing through as it does there.
__m256 clampParameter(__m256 value) {
    const __m256 one = _mm256_set1_ps(1.0f);
    const __m256 upper = select(_mm256_cmp_ps(one, value, _CMP_LT_OQ), one, value);
    return select(_mm256_cmp_ps(upper, _mm256_setzero_ps(), _CMP_LT_OQ), _mm256_setzero_ps(), upper);
}

// lineColorBytes in each lane: the colour's unorm8 bytes packed as they lie in memory.
__m256i colorBytes(const ThinLine& line, __m256 t) {
    __m256 weight0 = _mm256_setzero_ps(), weight1 = _mm256_setzero_ps(), w = _mm256_setzero_ps();
    if (line.target->perspective) {
        weight0 = _mm256_mul_ps(_mm256_set1_ps(line.invW0), _mm256_sub_ps(_mm256_set1_ps(1.0f), t));
        weight1 = _mm256_mul_ps(_mm256_set1_ps(line.invW1), t);
        w = _mm256_div_ps(_mm256_set1_ps(1.0f), _mm256_add_ps(weight0, weight1));
    }
    __m256i packed = _mm256_setzero_si256();
    for (int channel = 0; channel < 4; ++channel) {
        const __m256 from = _mm256_set1_ps(line.color0[channel]), to = _mm256_set1_ps(line.color1[channel]);
        const __m256 value =
            line.target->perspective
                ? _mm256_mul_ps(_mm256_add_ps(_mm256_mul_ps(from, weight0), _mm256_mul_ps(to, weight1)), w)
                : _mm256_add_ps(from, _mm256_mul_ps(_mm256_sub_ps(to, from), t));
        const __m256i unorm8 = _mm256_cvtps_epi32(_mm256_mul_ps(clampUnit(value), _mm256_set1_ps(255.0f)));
        packed = _mm256_or_si256(packed, _mm256_slli_epi32(unorm8, 8 * channel));
    }
    return packed;
}

// compareUnsigned in each lane: the outcomes a depth function accepts (bit 0 less, 1 equal, 2
// greater), as lane masks made once per line.
struct DepthAccepts {
    __m256i less, equal, greater;
    explicit DepthAccepts(CompareFunc func)
        : less(acceptsBit(func, 0)), equal(acceptsBit(func, 1)), greater(acceptsBit(func, 2)) {}
    static __m256i acceptsBit(CompareFunc func, int bit) {
        return _mm256_set1_epi32(-int((int(func) >> bit) & 1));
    }
    __m256i passes(__m256i fragment, __m256i stored) const {
        const __m256i isLess = _mm256_cmpgt_epi32(stored, fragment),
                      isGreater = _mm256_cmpgt_epi32(fragment, stored);
        const __m256i isEqual = _mm256_cmpeq_epi32(fragment, stored);
        return _mm256_or_si256(
            _mm256_or_si256(_mm256_and_si256(isLess, less), _mm256_and_si256(isEqual, equal)),
            _mm256_and_si256(isGreater, greater));
    }
};

// Bit k: whether `rows` owns band firstBand + k.
uint32_t ownedBands(const RowSubset& rows, int firstBand, int bandCount) {
    uint32_t owned = 0;
    for (int k = 0; k < bandCount; ++k)
        owned |= uint32_t(rows.owns((firstBand + k) << rows.bandShift)) << k;
    return owned;
}

} // namespace

bool drawThinLineEightWide(const ThinLine& line, const LineEdges& edges, const RowSubset& rows) {
    if (line.majorBegin >= line.majorEnd || line.minorBegin >= line.minorEnd) return true;
    const MajorRange live = liveMajors(edges, line.majorBegin, line.majorEnd);
    if (live.begin >= live.end) return true;
    const FirstCovered first(edges.lowerSide, live.begin);
    ThinLineStart start;
    start.liveBegin = live.begin;
    start.liveEnd = live.end;
    start.minor0 = int32_t(first.minor());
    start.value0 = double(first.value());
    start.stepMajor = double(first.edge().stepMajor);
    start.stepMinor = double(first.edge().stepMinor);
    // The walk's doubles are exact only for integers below 2^53 (drawThinLineFrom).
    const int64_t stepBound =
        (live.end - live.begin + kLanes) * (std::abs(first.edge().stepMajor) + first.edge().stepMinor);
    if (live.end - live.begin > (int64_t(1) << 24) || stepBound >= (int64_t(1) << 50)) return false;
    return drawThinLineFrom(line, start, rows);
}

bool drawThinLineFrom(const ThinLine& line, const ThinLineStart& start, const RowSubset& rows) {
    const SimpleLineTarget& target = *line.target;
    if (line.majorBegin >= line.majorEnd || line.minorBegin >= line.minorEnd) return true;
    if (start.liveBegin >= start.liveEnd) return true;
    // Pixel indices are 32-bit lanes (and the gather's offsets).
    if (int64_t(target.rowWidth) * target.height > INT32_MAX) return false;
    // The rows the box spans (GL, upwards), and which of their bands are this worker's.
    const int64_t rowDownBegin = line.xMajor ? line.minorBegin : line.majorBegin;
    const int64_t rowDownEnd = line.xMajor ? line.minorEnd : line.majorEnd;
    const int firstBand = int(target.height - rowDownEnd) >> rows.bandShift;
    const int lastBand = int(target.height - 1 - rowDownBegin) >> rows.bandShift;
    // Most lines lie in one band; where it is this worker's, no step needs the band test.
    const bool everyRowOwned = rows.workerCount == 1 || (firstBand == lastBand && rows.ownsBand(firstBand));
    if (!everyRowOwned && lastBand - firstBand >= kMaxBands) return false;
    const __m256i owned =
        _mm256_set1_epi32(everyRowOwned ? 0 : int(ownedBands(rows, firstBand, lastBand - firstBand + 1)));

    // The lower side's first covered minor at major liveBegin + k is minor0 - floor((value0 + k
    // stepMajor) / stepMinor), value0 in [0, stepMinor) being its edge value at (liveBegin, minor0): the
    // closed form of FirstCovered's additions, every step's independent of the others' (a walker
    // carried from block to block made each block wait for the previous one's division). Numerators
    // and products are integers, exact in doubles below 2^53 (the callers' bounds), and then so is the
    // floor of their quotient.
    const MajorRange live{start.liveBegin, start.liveEnd};
    const int32_t minor0 = start.minor0;
    const __m256d value0 = _mm256_set1_pd(start.value0);
    const __m256d stepMajorLanes = _mm256_set1_pd(start.stepMajor);
    const __m256d stepMinorLanes = _mm256_set1_pd(start.stepMinor);
    const __m256d laneSteps[2] = {_mm256_setr_pd(0.0, 1.0, 2.0, 3.0), _mm256_setr_pd(4.0, 5.0, 6.0, 7.0)};
    const auto acrossAt = [&](__m256d stepsFromStart) {
        const __m256d numerator = _mm256_add_pd(value0, _mm256_mul_pd(stepsFromStart, stepMajorLanes));
        return _mm256_cvttpd_epi32(_mm256_floor_pd(_mm256_div_pd(numerator, stepMinorLanes)));
    };

    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const __m256i liveEnd = _mm256_set1_epi32(int32_t(live.end));
    const __m256i minorBegin = _mm256_set1_epi32(int(line.minorBegin) - 1);
    const __m256i minorEnd = _mm256_set1_epi32(int(line.minorEnd));
    const __m256i topRow = _mm256_set1_epi32(target.height - 1);
    const __m256i rowWidth = _mm256_set1_epi32(target.rowWidth);
    const __m256 majorStart = _mm256_set1_ps(line.majorStart), majorDelta = _mm256_set1_ps(line.majorDelta);
    const __m256i flatColor =
        _mm256_set1_epi32(int(uint32_t(line.flatColor[0]) | uint32_t(line.flatColor[1]) << 8 |
                              uint32_t(line.flatColor[2]) << 16 | uint32_t(line.flatColor[3]) << 24));

    const DepthAccepts depthAccepts(target.depthFunc);

    for (int64_t blockMajor = live.begin; blockMajor < live.end; blockMajor += kLanes) {
        const __m256d blockStep = _mm256_set1_pd(double(blockMajor - live.begin));
        const __m128i across0 = acrossAt(_mm256_add_pd(blockStep, laneSteps[0]));
        const __m128i across1 = acrossAt(_mm256_add_pd(blockStep, laneSteps[1]));
        const __m256i minor =
            _mm256_sub_epi32(_mm256_set1_epi32(minor0), _mm256_setr_m128i(across0, across1));
        const __m256i major = _mm256_add_epi32(_mm256_set1_epi32(int32_t(blockMajor)), lane);
        const __m256i inBox =
            _mm256_and_si256(_mm256_cmpgt_epi32(minor, minorBegin), _mm256_cmpgt_epi32(minorEnd, minor));
        const __m256i stepLive = _mm256_cmpgt_epi32(liveEnd, major);
        const __m256i y = _mm256_sub_epi32(topRow, line.xMajor ? minor : major);
        const __m256i x = line.xMajor ? major : minor;
        __m256i pass = _mm256_and_si256(inBox, stepLive);
        if (!everyRowOwned) {
            const __m256i band =
                _mm256_sub_epi32(_mm256_srai_epi32(y, rows.bandShift), _mm256_set1_epi32(firstBand));
            const __m256i one = _mm256_set1_epi32(1);
            pass = _mm256_and_si256(
                pass, _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_srlv_epi32(owned, band), one), one));
        }
        if (_mm256_testz_si256(pass, pass)) continue;

        const __m256i key = line.xMajor ? major : y;
        const __m256 offset =
            _mm256_sub_ps(_mm256_add_ps(_mm256_cvtepi32_ps(key), _mm256_set1_ps(0.5f)), majorStart);
        const __m256 t = clampParameter(_mm256_div_ps(offset, majorDelta));
        const __m256 depth =
            _mm256_add_ps(_mm256_set1_ps(line.depthStart), _mm256_mul_ps(_mm256_set1_ps(line.depthDelta), t));
        const __m256i depth24 =
            _mm256_cvtps_epi32(_mm256_mul_ps(clampUnit(depth), _mm256_set1_ps(float(kDepthMax))));
        const __m256i index = _mm256_add_epi32(_mm256_mullo_epi32(y, rowWidth), x);
        __m256i stored = _mm256_setzero_si256();
        if (target.depth) {
            // Only the live lanes are read: the others may lie outside the framebuffer.
            stored = _mm256_mask_i32gather_epi32(_mm256_setzero_si256(),
                                                 reinterpret_cast<const int*>(target.depth), index, pass, 4);
            const __m256i storedDepth = _mm256_and_si256(stored, _mm256_set1_epi32(int(kDepthMax)));
            pass = _mm256_and_si256(pass, depthAccepts.passes(depth24, storedDepth));
        }
        int passBits = _mm256_movemask_ps(_mm256_castsi256_ps(pass));
        if (passBits == 0) continue;

        const __m256i rgba = target.flat ? flatColor : colorBytes(line, t);
        alignas(32) int32_t indices[kLanes], depths[kLanes], storedWords[kLanes], colors[kLanes];
        _mm256_store_si256(reinterpret_cast<__m256i*>(indices), index);
        _mm256_store_si256(reinterpret_cast<__m256i*>(depths), depth24);
        _mm256_store_si256(reinterpret_cast<__m256i*>(storedWords), stored);
        _mm256_store_si256(reinterpret_cast<__m256i*>(colors), rgba);
        const bool writeDepth = target.depth && target.depthWrite;
        for (; passBits != 0; passBits &= passBits - 1) {
            const int k = __builtin_ctz(unsigned(passBits));
            const size_t pixel = size_t(uint32_t(indices[k]));
            if (writeDepth)
                target.depth[pixel] = (uint32_t(storedWords[k]) & ~kDepthMax) | uint32_t(depths[k]);
            std::memcpy(target.color + pixel * 4, &colors[k], 4);
        }
    }
    return true;
}

namespace {

// Four lines in 64-bit lanes: every value below is an integer under 2^53, so each double operation is
// exact.
__m256d selectLanes(__m256d mask, __m256d whenSet, __m256d otherwise) {
    return _mm256_blendv_pd(otherwise, whenSet, mask);
}

// floor(value / 256): the pixel of a 1/256-pixel coordinate (a power of two: the product is exact).
__m256d pixelOf(__m256d subpixels) {
    return _mm256_floor_pd(_mm256_mul_pd(subpixels, _mm256_set1_pd(1.0 / kSubpixelOne)));
}

__m256d lanesOf(const int32_t values[4]) {
    return _mm256_cvtepi32_pd(_mm_load_si128(reinterpret_cast<const __m128i*>(values)));
}

// In its major and minor coordinates (those of LineQuadLanes), a quad one pixel wide has end edges
// that do not step across, so each admits the steps on one side of an end's major coordinate: an
// x-major line the pixel centres p (in 1/256 pixels, 256 p) with lastMajor <= 256 p < firstMajor, a
// y-major one those with firstMajor < 256 p <= lastMajor (quadEdge's fill rule). Those are the box's
// majors when the ends lie in that order, and none otherwise: the live steps are the box's. The lower
// side is edge 0, whose value at step p and minor q is s E - e, E = (firstMinor - lastMinor) (firstMajor
// - 256 p) - (firstMajor - lastMajor) (firstMinor - h - 256 q), s = 1 (x-major) or -1, e = 1 when the
// edge is exclusive (x-major with firstMinor >= lastMinor). It is evaluated from an origin near the
// line, which keeps every product below 2^53 for lines shorter than 4096 pixels. setUpThinLines' lanes
// first .. first + 3.
int setUpFourThinLines(const LineQuadLanes& quads, int first, const PixelBounds& clip, int height,
                       ThinLine lines[4], ThinLineStart starts[4]) {
    const __m256d firstMajor = lanesOf(quads.firstMajor + first),
                  lastMajor = lanesOf(quads.lastMajor + first);
    const __m256d firstMinor = lanesOf(quads.firstMinor + first),
                  lastMinor = lanesOf(quads.lastMinor + first);
    const __m256d xMajor = _mm256_castsi256_pd(
        _mm256_cvtepi32_epi64(_mm_load_si128(reinterpret_cast<const __m128i*>(quads.xMajor + first))));
    const __m256d halfWidth = _mm256_set1_pd(double(int64_t(quads.width) * kSubpixelOne / 2));
    const __m256d one = _mm256_set1_pd(1.0), subpixelOne = _mm256_set1_pd(double(kSubpixelOne));
    const __m256d majorDelta = _mm256_sub_pd(firstMajor, lastMajor);
    const __m256d minorDelta = _mm256_sub_pd(firstMinor, lastMinor);
    const __m256d sign = _mm256_set1_pd(-0.0);
    const __m256d extentBound = _mm256_set1_pd(double(int64_t(1) << 20)); // 4096 pixels
    const __m256d exact =
        _mm256_and_pd(_mm256_cmp_pd(_mm256_andnot_pd(sign, majorDelta), extentBound, _CMP_LT_OQ),
                      _mm256_cmp_pd(_mm256_andnot_pd(sign, minorDelta), extentBound, _CMP_LT_OQ));

    // The box, as drawSolidLineQuad bounds it: centres at or after the corners' least coordinate, rows
    // (y down) one sub-pixel further for the bottom-edge rule.
    const __m256d columnBias = _mm256_set1_pd(double(kSubpixelOne - 1)), rowBias = subpixelOne;
    const __m256d majorBias = selectLanes(xMajor, columnBias, rowBias);
    const __m256d minorBias = selectLanes(xMajor, rowBias, columnBias);
    const __m256d clipColumns[2] = {_mm256_set1_pd(clip.x0), _mm256_set1_pd(clip.x1)};
    const __m256d clipRows[2] = {_mm256_set1_pd(height - clip.y1), _mm256_set1_pd(height - clip.y0)};
    const __m256d lowMajor = selectLanes(xMajor, lastMajor, firstMajor);
    const __m256d highMajor = selectLanes(xMajor, firstMajor, lastMajor);
    const __m256d majorBegin = _mm256_max_pd(selectLanes(xMajor, clipColumns[0], clipRows[0]),
                                             pixelOf(_mm256_add_pd(lowMajor, majorBias)));
    const __m256d majorEnd = _mm256_min_pd(selectLanes(xMajor, clipColumns[1], clipRows[1]),
                                           pixelOf(_mm256_add_pd(highMajor, majorBias)));
    const __m256d minorBegin = _mm256_max_pd(
        selectLanes(xMajor, clipRows[0], clipColumns[0]),
        pixelOf(_mm256_add_pd(_mm256_sub_pd(_mm256_min_pd(firstMinor, lastMinor), halfWidth), minorBias)));
    const __m256d minorEnd = _mm256_min_pd(
        selectLanes(xMajor, clipRows[1], clipColumns[1]),
        pixelOf(_mm256_add_pd(_mm256_add_pd(_mm256_max_pd(firstMinor, lastMinor), halfWidth), minorBias)));
    const __m256d live = _mm256_cmp_pd(majorBegin, majorEnd, _CMP_LT_OQ);

    // Edge 0 from the origin (majorBegin, originMinor).
    const __m256d side = selectLanes(xMajor, one, _mm256_sub_pd(_mm256_setzero_pd(), one));
    const __m256d exclusive =
        _mm256_and_pd(_mm256_and_pd(xMajor, _mm256_cmp_pd(firstMinor, lastMinor, _CMP_GE_OQ)), one);
    const __m256d originMinor = pixelOf(firstMinor);
    const __m256d alongFromOrigin = _mm256_sub_pd(firstMajor, _mm256_mul_pd(subpixelOne, majorBegin));
    const __m256d acrossFromOrigin =
        _mm256_sub_pd(_mm256_sub_pd(firstMinor, halfWidth), _mm256_mul_pd(subpixelOne, originMinor));
    const __m256d atOrigin =
        _mm256_sub_pd(_mm256_mul_pd(side, _mm256_sub_pd(_mm256_mul_pd(minorDelta, alongFromOrigin),
                                                        _mm256_mul_pd(majorDelta, acrossFromOrigin))),
                      exclusive);
    const __m256d stepMajor =
        _mm256_mul_pd(side, _mm256_mul_pd(minorDelta, _mm256_set1_pd(-double(kSubpixelOne))));
    // Positive on live lanes; the others divide by one.
    const __m256d stepMinor =
        selectLanes(live, _mm256_mul_pd(side, _mm256_mul_pd(majorDelta, subpixelOne)), one);
    const __m256d across = _mm256_floor_pd(_mm256_div_pd(atOrigin, stepMinor));
    const __m256d value0 = _mm256_sub_pd(atOrigin, _mm256_mul_pd(stepMinor, across));
    const __m256d minor0 = _mm256_sub_pd(originMinor, across);

    alignas(32) double values[8][4];
    const __m256d results[8] = {majorBegin, majorEnd, minorBegin, minorEnd,
                                minor0,     value0,   stepMajor,  stepMinor};
    for (int i = 0; i < 8; ++i)
        _mm256_store_pd(values[i], results[i]);
    const int exactLanes = _mm256_movemask_pd(exact);
    for (int k = 0; k < 4; ++k) {
        if (!((exactLanes >> k) & 1)) continue; // its values may not even fit the integers
        ThinLine& line = lines[k];
        line.xMajor = quads.xMajor[first + k] != 0;
        line.majorBegin = int64_t(values[0][k]);
        line.majorEnd = int64_t(values[1][k]);
        line.minorBegin = int64_t(values[2][k]);
        line.minorEnd = int64_t(values[3][k]);
        ThinLineStart& start = starts[k];
        start.liveBegin = line.majorBegin; // the live steps are the box's (none when it is empty)
        start.liveEnd = line.majorEnd;
        // Off a live lane the first minor may lie far out, beyond 32 bits; it is never read there.
        start.minor0 = line.majorBegin < line.majorEnd ? int32_t(values[4][k]) : 0;
        start.value0 = values[5][k];
        start.stepMajor = values[6][k];
        start.stepMinor = values[7][k];
    }
    return exactLanes;
}

// QuadLanes' policy for eight AVX2 lanes.
struct EightLines {
    using Floats = __m256;
    using Ints = __m256i;
    static constexpr int kWidth = 8;
    static Floats set1(float value) { return _mm256_set1_ps(value); }
    static Floats add(Floats a, Floats b) { return _mm256_add_ps(a, b); }
    static Floats sub(Floats a, Floats b) { return _mm256_sub_ps(a, b); }
    static Floats mul(Floats a, Floats b) { return _mm256_mul_ps(a, b); }
    static Floats div(Floats a, Floats b) { return _mm256_div_ps(a, b); }
    static Floats less(Floats a, Floats b) { return _mm256_cmp_ps(a, b, _CMP_LT_OS); }
    static Floats lessEqual(Floats a, Floats b) { return _mm256_cmp_ps(a, b, _CMP_LE_OS); }
    static Floats greater(Floats a, Floats b) { return _mm256_cmp_ps(a, b, _CMP_GT_OS); }
    static Floats greaterEqual(Floats a, Floats b) { return _mm256_cmp_ps(a, b, _CMP_GE_OS); }
    static Floats equal(Floats a, Floats b) { return _mm256_cmp_ps(a, b, _CMP_EQ_OQ); }
    static Floats bitAnd(Floats a, Floats b) { return _mm256_and_ps(a, b); }
    static Floats bitOr(Floats a, Floats b) { return _mm256_or_ps(a, b); }
    static Floats bitXor(Floats a, Floats b) { return _mm256_xor_ps(a, b); }
    static Floats andNot(Floats a, Floats b) { return _mm256_andnot_ps(a, b); }
    static Floats floor(Floats value) { return _mm256_floor_ps(value); }
    // std::round(value * 256): truncate, then step away from zero where the dropped part is a half or
    // more (line_quad.cpp's snapHalfAway; the comparisons' all-ones lanes are -1).
    static Ints snapHalfAway(Floats value) {
        const __m256 scaled = _mm256_mul_ps(value, _mm256_set1_ps(float(kSubpixelOne)));
        const __m256i truncated = _mm256_cvttps_epi32(scaled);
        const __m256 dropped = _mm256_sub_ps(scaled, _mm256_cvtepi32_ps(truncated));
        const __m256i up = _mm256_castps_si256(_mm256_cmp_ps(dropped, _mm256_set1_ps(0.5f), _CMP_GE_OS));
        const __m256i down = _mm256_castps_si256(_mm256_cmp_ps(dropped, _mm256_set1_ps(-0.5f), _CMP_LE_OS));
        return _mm256_add_epi32(_mm256_sub_epi32(truncated, up), down);
    }
    static Ints asInts(Floats mask) { return _mm256_castps_si256(mask); }
    static Ints selectInts(Ints mask, Ints whenSet, Ints otherwise) {
        return _mm256_or_si256(_mm256_and_si256(mask, whenSet), _mm256_andnot_si256(mask, otherwise));
    }
    static void loadPoints(const YDownPoint* points, Floats& x, Floats& y) {
        // x0 y0 x1 y1 ... as two vectors of four points, then their evens and odds.
        const __m256 low = _mm256_loadu_ps(&points[0].x), high = _mm256_loadu_ps(&points[4].x);
        const __m256 evens = _mm256_shuffle_ps(low, high, _MM_SHUFFLE(2, 0, 2, 0));
        const __m256 odds = _mm256_shuffle_ps(low, high, _MM_SHUFFLE(3, 1, 3, 1));
        // The shuffles work within 128-bit halves: points 0 1 4 5 2 3 6 7; put them in order.
        x = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(evens), _MM_SHUFFLE(3, 1, 2, 0)));
        y = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(odds), _MM_SHUFFLE(3, 1, 2, 0)));
    }
    static void storeInts(int32_t* out, Ints value) {
        _mm256_store_si256(reinterpret_cast<__m256i*>(out), value);
    }
};

} // namespace

int setUpThinLines(const LineQuadLanes& quads, const PixelBounds& clip, int height,
                   ThinLine lines[kLineLanes], ThinLineStart starts[kLineLanes]) {
    static_assert(kLineLanes == 8);
    return setUpFourThinLines(quads, 0, clip, height, lines, starts) |
           setUpFourThinLines(quads, 4, clip, height, lines + 4, starts + 4) << 4;
}

bool makeLineQuadsEightWide(const YDownPoint a[kLineLanes], const YDownPoint b[kLineLanes],
                            LineQuadLanes& out) {
    QuadLanes<EightLines>::make(a, b, 0, out);
    return true;
}

#else

bool drawThinLineEightWide(const ThinLine&, const LineEdges&, const RowSubset&) {
    return false;
}

int setUpThinLines(const LineQuadLanes&, const PixelBounds&, int, ThinLine[kLineLanes],
                   ThinLineStart[kLineLanes]) {
    return 0;
}

bool makeLineQuadsEightWide(const YDownPoint[kLineLanes], const YDownPoint[kLineLanes], LineQuadLanes&) {
    return false;
}

bool drawThinLineFrom(const ThinLine&, const ThinLineStart&, const RowSubset&) {
    return false;
}

#endif

} // namespace swgl::raster
