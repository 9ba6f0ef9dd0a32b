// drawSimpleTrianglesEightWide (simple_span.h): the set-up of up to eight queued triangles of one simple
// target at once, a triangle per lane: snapping, area, box, edge functions and planes, each lane doing
// drawSimpleTriangleEightWide's arithmetic on the same values (the edges' integers exactly, the planes'
// floats in the same order, without contraction), so the kernels draw the same bytes. One triangle at a
// time the set-up took half as long as shading its pixels (lit_spheres 200k: 450 instructions a
// triangle, mostly scalar and branching). A triangle outside the bounds the lanes assume (corners more
// than 64 pixels apart, edge values beyond 32 bits) takes the one-at-a-time code. This file is compiled
// with -mavx2 (without FMA contraction) and only called when the CPU has AVX2.

#include "raster/simple_span.h"

#include "raster/fixed_point.h"
#include "raster/plane.h"
#include "raster/polygon_offset.h"

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace swgl::raster {

#if defined(__AVX2__)

namespace {

constexpr int kLanes = kSimpleTriangleBatch;
static_assert(kLanes == 8);

// rows[i] (eight floats of triangle i) become rows[j] (float j of each triangle).
void transpose(__m256 rows[kLanes]) {
    __m256 low[4], high[4];
    for (int i = 0; i < 4; ++i) {
        low[i] = _mm256_unpacklo_ps(rows[2 * i], rows[2 * i + 1]);
        high[i] = _mm256_unpackhi_ps(rows[2 * i], rows[2 * i + 1]);
    }
    __m256 quads[8];
    for (int i = 0; i < 2; ++i) {
        quads[4 * i + 0] = _mm256_shuffle_ps(low[2 * i], low[2 * i + 1], 0x44);
        quads[4 * i + 1] = _mm256_shuffle_ps(low[2 * i], low[2 * i + 1], 0xEE);
        quads[4 * i + 2] = _mm256_shuffle_ps(high[2 * i], high[2 * i + 1], 0x44);
        quads[4 * i + 3] = _mm256_shuffle_ps(high[2 * i], high[2 * i + 1], 0xEE);
    }
    for (int j = 0; j < 4; ++j) {
        rows[j] = _mm256_permute2f128_ps(quads[j], quads[4 + j], 0x20);
        rows[j + 4] = _mm256_permute2f128_ps(quads[j], quads[4 + j], 0x31);
    }
}

// The queued floats of one corner of every lane's triangle: x, y, z, 1/w, then the colour.
struct CornerLanes {
    __m256 value[8];
};

__m256i selectInt(__m256i mask, __m256i whenSet, __m256i otherwise) {
    return _mm256_blendv_epi8(otherwise, whenSet, mask);
}
__m256 selectFloat(__m256i mask, __m256 whenSet, __m256 otherwise) {
    return _mm256_blendv_ps(otherwise, whenSet, _mm256_castsi256_ps(mask));
}

// What the lanes decided for each triangle.
enum class LaneOutcome : int32_t { Dropped, OneAtATime, Shade };

// Every lane's set-up, stored for the triangle-by-triangle shading loop.
struct BatchSetup {
    alignas(32) int32_t outcome[kLanes];
    alignas(32) int32_t x0[kLanes], y0[kLanes], x1[kLanes], y1[kLanes];
    alignas(32) int32_t atOrigin[3][kLanes], stepX[3][kLanes], stepY[3][kLanes];
    // Planes of z, 1/w and the four colour channels.
    alignas(32) float planeA0[6][kLanes], planeDadx[6][kLanes], planeDady[6][kLanes];
    alignas(32) int32_t perspective[kLanes];
};

// smallEdge (simple_span_avx2.cpp) in lanes, for the edge from a to b; false lanes in `fits` where its
// values over the box would not fit in 32 bits. The products cannot overflow: corners lie within 2^15
// sub-pixels of each other and, where the box holds any pixel, of its origin.
void edgeLanes(__m256i ax, __m256i ay, __m256i bx, __m256i by, __m256i originX, __m256i originY,
               __m256i width, __m256i height, int e, BatchSetup& setup, __m256i& fits) {
    const __m256i dx = _mm256_sub_epi32(bx, ax), dy = _mm256_sub_epi32(by, ay);
    const __m256i zero = _mm256_setzero_si256();
    const __m256i inclusive =
        _mm256_or_si256(_mm256_cmpgt_epi32(zero, dy),
                        _mm256_and_si256(_mm256_cmpeq_epi32(dy, zero), _mm256_cmpgt_epi32(dx, zero)));
    // The all-ones lanes of "not inclusive" are the -1 of the exclusive edge.
    const __m256i atOrigin =
        _mm256_add_epi32(_mm256_sub_epi32(_mm256_mullo_epi32(dy, _mm256_sub_epi32(ax, originX)),
                                          _mm256_mullo_epi32(dx, _mm256_sub_epi32(ay, originY))),
                         _mm256_andnot_si256(inclusive, _mm256_set1_epi32(-1)));
    const __m256i stepX = _mm256_sub_epi32(zero, _mm256_slli_epi32(dy, kSubpixelBits));
    const __m256i stepY = _mm256_slli_epi32(dx, kSubpixelBits);
    // Below 2^32 by the bounds above, so the sum exceeds INT32_MAX exactly when its sign bit is set.
    const __m256i reach = _mm256_add_epi32(
        _mm256_abs_epi32(atOrigin), _mm256_add_epi32(_mm256_mullo_epi32(_mm256_abs_epi32(stepX), width),
                                                     _mm256_mullo_epi32(_mm256_abs_epi32(stepY), height)));
    fits = _mm256_and_si256(fits, _mm256_cmpgt_epi32(reach, _mm256_set1_epi32(-1)));
    _mm256_store_si256(reinterpret_cast<__m256i*>(setup.atOrigin[e]), atOrigin);
    _mm256_store_si256(reinterpret_cast<__m256i*>(setup.stepX[e]), stepX);
    _mm256_store_si256(reinterpret_cast<__m256i*>(setup.stepY[e]), stepY);
}

// Snapping, area, box and edges; returns the lanes to shade.
__m256i setUpCoverage(const SimpleTriangleTarget& target, const CornerLanes corner[3], BatchSetup& setup,
                      __m256i& counterClockwise) {
    const __m256 magnitudeBits = _mm256_castsi256_ps(_mm256_set1_epi32(0x7FFFFFFF));
    const __m256 limit = _mm256_set1_ps(kMaxWindowCoordinate);
    __m256i usable = _mm256_set1_epi32(-1);
    __m256i x[3], y[3];
    for (int k = 0; k < 3; ++k) {
        // |v| <= limit, false for NaN (snapCorners), then snapPoint's rounding.
        for (int axis = 0; axis < 2; ++axis) {
            const __m256 value = corner[k].value[axis];
            usable = _mm256_and_si256(usable, _mm256_castps_si256(_mm256_cmp_ps(
                                                  _mm256_and_ps(value, magnitudeBits), limit, _CMP_LE_OQ)));
            const __m256i snapped = _mm256_cvtps_epi32(_mm256_mul_ps(
                _mm256_sub_ps(value, _mm256_set1_ps(0.5f)), _mm256_set1_ps(float(kSubpixelOne))));
            (axis == 0 ? x[k] : y[k]) = snapped;
        }
    }
    const __m256i dx1 = _mm256_sub_epi32(x[1], x[0]), dx2 = _mm256_sub_epi32(x[2], x[0]);
    const __m256i dy1 = _mm256_sub_epi32(y[1], y[0]), dy2 = _mm256_sub_epi32(y[2], y[0]);
    // Corners within 2^14 sub-pixels of corner 0 (64 pixels), so within 2^15 of each other.
    const __m256i nearBound = _mm256_set1_epi32(1 << 14);
    const __m256i spread = _mm256_max_epi32(_mm256_max_epi32(_mm256_abs_epi32(dx1), _mm256_abs_epi32(dx2)),
                                            _mm256_max_epi32(_mm256_abs_epi32(dy1), _mm256_abs_epi32(dy2)));
    __m256i lanesFit = _mm256_cmpgt_epi32(nearBound, spread);
    // snappedArea, exact in 32 bits for such corners.
    const __m256i area = _mm256_sub_epi32(_mm256_mullo_epi32(dx1, dy2), _mm256_mullo_epi32(dx2, dy1));
    const __m256i zero = _mm256_setzero_si256();
    counterClockwise = _mm256_cmpgt_epi32(area, zero);

    // coverageBounds.
    const __m256i minX = _mm256_min_epi32(_mm256_min_epi32(x[0], x[1]), x[2]);
    const __m256i maxX = _mm256_max_epi32(_mm256_max_epi32(x[0], x[1]), x[2]);
    const __m256i minY = _mm256_min_epi32(_mm256_min_epi32(y[0], y[1]), y[2]);
    const __m256i maxY = _mm256_max_epi32(_mm256_max_epi32(y[0], y[1]), y[2]);
    const auto ceilToPixel = [&](__m256i v) {
        return _mm256_sub_epi32(zero, _mm256_srai_epi32(_mm256_sub_epi32(zero, v), kSubpixelBits));
    };
    const auto floorToPixel = [](__m256i v) { return _mm256_srai_epi32(v, kSubpixelBits); };
    const __m256i one = _mm256_set1_epi32(1);
    const __m256i x0 = _mm256_max_epi32(_mm256_set1_epi32(target.clip.x0), ceilToPixel(minX));
    const __m256i y0 = _mm256_max_epi32(_mm256_set1_epi32(target.clip.y0), ceilToPixel(minY));
    const __m256i x1 =
        _mm256_min_epi32(_mm256_set1_epi32(target.clip.x1), _mm256_add_epi32(floorToPixel(maxX), one));
    const __m256i y1 =
        _mm256_min_epi32(_mm256_set1_epi32(target.clip.y1), _mm256_add_epi32(floorToPixel(maxY), one));
    const __m256i allOnes = _mm256_set1_epi32(-1);
    const __m256i empty = _mm256_or_si256(_mm256_xor_si256(_mm256_cmpgt_epi32(x1, x0), allOnes),
                                          _mm256_xor_si256(_mm256_cmpgt_epi32(y1, y0), allOnes));
    _mm256_store_si256(reinterpret_cast<__m256i*>(setup.x0), x0);
    _mm256_store_si256(reinterpret_cast<__m256i*>(setup.y0), y0);
    _mm256_store_si256(reinterpret_cast<__m256i*>(setup.x1), x1);
    _mm256_store_si256(reinterpret_cast<__m256i*>(setup.y1), y1);

    // A clockwise triangle's edges run from corners 0, 2, 1.
    const __m256i px1 = selectInt(counterClockwise, x[1], x[2]),
                  py1 = selectInt(counterClockwise, y[1], y[2]);
    const __m256i px2 = selectInt(counterClockwise, x[2], x[1]),
                  py2 = selectInt(counterClockwise, y[2], y[1]);
    const __m256i originX = _mm256_slli_epi32(x0, kSubpixelBits),
                  originY = _mm256_slli_epi32(y0, kSubpixelBits);
    const __m256i width = _mm256_add_epi32(_mm256_sub_epi32(x1, x0), _mm256_set1_epi32(16));
    const __m256i height = _mm256_sub_epi32(y1, y0);
    edgeLanes(x[0], y[0], px1, py1, originX, originY, width, height, 0, setup, lanesFit);
    edgeLanes(px1, py1, px2, py2, originX, originY, width, height, 1, setup, lanesFit);
    edgeLanes(px2, py2, x[0], y[0], originX, originY, width, height, 2, setup, lanesFit);

    // Unusable corners, no area or no pixels: dropped, as drawSimpleTriangleEightWide drops them.
    // Lanes outside the bounds above: one at a time.
    const __m256i dropped =
        _mm256_or_si256(_mm256_xor_si256(usable, allOnes),
                        _mm256_and_si256(lanesFit, _mm256_or_si256(_mm256_cmpeq_epi32(area, zero), empty)));
    const __m256i shade = _mm256_andnot_si256(dropped, lanesFit);
    const __m256i outcome = selectInt(dropped, _mm256_set1_epi32(int(LaneOutcome::Dropped)),
                                      selectInt(shade, _mm256_set1_epi32(int(LaneOutcome::Shade)),
                                                _mm256_set1_epi32(int(LaneOutcome::OneAtATime))));
    _mm256_store_si256(reinterpret_cast<__m256i*>(setup.outcome), outcome);
    return shade;
}

// polygonOffsetOf in lanes, from the corners in their queued order (as depthOffsetOf passes them).
__m256 depthOffsets(const SimpleTriangleTarget& target, const CornerLanes corner[3]) {
    const auto difference = [&](int k, int axis) {
        return _mm256_sub_ps(corner[k].value[axis], corner[2].value[axis]);
    };
    const __m256 ex = difference(0, 0), ey = difference(0, 1), ez = difference(0, 2);
    const __m256 fx = difference(1, 0), fy = difference(1, 1), fz = difference(1, 2);
    const __m256 determinant = _mm256_sub_ps(_mm256_mul_ps(ex, fy), _mm256_mul_ps(ey, fx));
    const __m256 magnitudeBits = _mm256_castsi256_ps(_mm256_set1_epi32(0x7FFFFFFF));
    const __m256 slopeX =
        _mm256_and_ps(_mm256_div_ps(_mm256_sub_ps(_mm256_mul_ps(ey, fz), _mm256_mul_ps(ez, fy)), determinant),
                      magnitudeBits);
    const __m256 slopeY =
        _mm256_and_ps(_mm256_div_ps(_mm256_sub_ps(_mm256_mul_ps(ez, fx), _mm256_mul_ps(ex, fz)), determinant),
                      magnitudeBits);
    // std::max(slopeX, slopeY) is slopeY > slopeX ? slopeY : slopeX, as max_ps(slopeY, slopeX) is, NaN
    // included.
    const __m256 flat = _mm256_cmp_ps(determinant, _mm256_setzero_ps(), _CMP_EQ_OQ);
    const __m256 slope = _mm256_andnot_ps(flat, _mm256_max_ps(slopeY, slopeX));
    return _mm256_add_ps(_mm256_set1_ps(polygonOffsetUnits(target.offsetUnits)),
                         _mm256_mul_ps(slope, _mm256_set1_ps(target.offsetFactor)));
}

// simpleTrianglePlanes (simple_span_avx2.cpp) in lanes: a counter-clockwise triangle set up from
// corners (1, 0, 2), a clockwise one from (0, 1, 2), the z offset added where the target offsets fills,
// colour times 1/w where the triangle is drawn perspective-correct.
void setUpPlanes(const SimpleTriangleTarget& target, const CornerLanes corner[3], __m256i counterClockwise,
                 __m256 depthOffset, BatchSetup& setup) {
    CornerLanes a, b;
    for (int j = 0; j < 8; ++j) {
        a.value[j] = selectFloat(counterClockwise, corner[1].value[j], corner[0].value[j]);
        b.value[j] = selectFloat(counterClockwise, corner[0].value[j], corner[1].value[j]);
    }
    CornerLanes c = corner[2];
    const __m256 one = _mm256_set1_ps(1.0f);
    __m256i perspective = _mm256_setzero_si256();
    if (target.perspectiveCorrect && !target.flat) {
        const __m256 allOne = _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(a.value[3], one, _CMP_EQ_OQ),
                                                          _mm256_cmp_ps(b.value[3], one, _CMP_EQ_OQ)),
                                            _mm256_cmp_ps(c.value[3], one, _CMP_EQ_OQ));
        perspective =
            _mm256_castps_si256(_mm256_andnot_ps(allOne, _mm256_castsi256_ps(_mm256_set1_epi32(-1))));
    }
    _mm256_store_si256(reinterpret_cast<__m256i*>(setup.perspective), perspective);
    for (CornerLanes* vertex : {&a, &b, &c}) {
        if (target.offsetFill) vertex->value[2] = _mm256_add_ps(vertex->value[2], depthOffset);
        for (int j = 4; j < 8; ++j)
            vertex->value[j] =
                selectFloat(perspective, _mm256_mul_ps(vertex->value[j], vertex->value[3]), vertex->value[j]);
    }
    const __m256 dx01 = _mm256_sub_ps(a.value[0], b.value[0]), dy01 = _mm256_sub_ps(a.value[1], b.value[1]);
    const __m256 dx20 = _mm256_sub_ps(c.value[0], a.value[0]), dy20 = _mm256_sub_ps(c.value[1], a.value[1]);
    const __m256 invArea =
        _mm256_div_ps(one, _mm256_sub_ps(_mm256_mul_ps(dx01, dy20), _mm256_mul_ps(dx20, dy01)));
    const __m256 half = _mm256_set1_ps(0.5f);
    const __m256 centreX = _mm256_sub_ps(a.value[0], half), centreY = _mm256_sub_ps(a.value[1], half);
    for (int attribute = 0; attribute < 6; ++attribute) {
        const int j = 2 + attribute;
        const __m256 da01 = _mm256_sub_ps(a.value[j], b.value[j]),
                     da20 = _mm256_sub_ps(c.value[j], a.value[j]);
        const __m256 dadx =
            _mm256_mul_ps(_mm256_sub_ps(_mm256_mul_ps(da01, dy20), _mm256_mul_ps(dy01, da20)), invArea);
        const __m256 dady =
            _mm256_mul_ps(_mm256_sub_ps(_mm256_mul_ps(da20, dx01), _mm256_mul_ps(dx20, da01)), invArea);
        const __m256 atOrigin = _mm256_sub_ps(
            a.value[j], _mm256_add_ps(_mm256_mul_ps(dadx, centreX), _mm256_mul_ps(dady, centreY)));
        _mm256_store_ps(setup.planeA0[attribute], atOrigin);
        _mm256_store_ps(setup.planeDadx[attribute], dadx);
        _mm256_store_ps(setup.planeDady[attribute], dady);
    }
}

// Shades lane `i` of the set-up.
void shadeLane(const SimpleTriangleTarget& target, const BatchSetup& setup, int i, const float* provoking,
               const RowSubset& rows) {
    const PixelBounds bounds{setup.x0[i], setup.y0[i], setup.x1[i], setup.y1[i]};
    if (!rows.intersects(bounds.y0, bounds.y1)) return;
    SmallTriangleEdges small;
    for (int e = 0; e < 3; ++e) {
        small.atOrigin[e] = setup.atOrigin[e][i];
        small.stepX[e] = setup.stepX[e][i];
        small.stepY[e] = setup.stepY[e][i];
    }
    Plane planes[6];
    for (int attribute = 0; attribute < 6; ++attribute)
        planes[attribute] = {setup.planeA0[attribute][i], setup.planeDadx[attribute][i],
                             setup.planeDady[attribute][i]};
    const uint32_t flatColor = target.flat ? flatColorOf(provoking) : 0;
    const SimpleSpan span{
        &planes[0],   &planes[1],   planes + 2,      target.flat,      setup.perspective[i] != 0, flatColor,
        target.color, target.depth, target.rowWidth, target.depthFunc, target.depthWrite};
    shadeSmallTriangleWide(span, small, bounds, rows);
}

} // namespace

int drawSimpleTrianglesEightWide(const SimpleTriangleTarget& target, const float* const corners[][3],
                                 const float* const provoking[], int count, const RowSubset& rows) {
    CornerLanes corner[3];
    for (int k = 0; k < 3; ++k) {
        for (int i = 0; i < kLanes; ++i)
            corner[k].value[i] = _mm256_loadu_ps(corners[i < count ? i : 0][k]);
        transpose(corner[k].value);
    }
    BatchSetup setup;
    __m256i counterClockwise;
    const __m256i shade = setUpCoverage(target, corner, setup, counterClockwise);
    if (!_mm256_testz_si256(shade, shade)) {
        const __m256 offsets = target.offsetFill ? depthOffsets(target, corner) : _mm256_setzero_ps();
        setUpPlanes(target, corner, counterClockwise, offsets, setup);
    }
    for (int i = 0; i < count; ++i) {
        switch (LaneOutcome(setup.outcome[i])) {
        case LaneOutcome::Dropped:
            break;
        case LaneOutcome::OneAtATime:
            if (!drawSimpleTriangleEightWide(target, corners[i], provoking[i], rows)) return i;
            break;
        case LaneOutcome::Shade:
            shadeLane(target, setup, i, provoking[i], rows);
            break;
        }
    }
    return count;
}

#else

int drawSimpleTrianglesEightWide(const SimpleTriangleTarget& target, const float* const corners[][3],
                                 const float* const provoking[], int count, const RowSubset& rows) {
    for (int i = 0; i < count; ++i)
        if (!drawSimpleTriangleEightWide(target, corners[i], provoking[i], rows)) return i;
    return count;
}

#endif

} // namespace swgl::raster
