#pragma once
// A triangle's three corners snapped to the sub-pixel grid at once (edge.h's snapPoint in four SSE2
// lanes), for the per-triangle paths that snap every triangle: the producer's facing test and the
// simple path's setup. Internal linkage: files built for different instruction sets include this, and
// each must keep its own copy.

#include "raster/fixed_point.h"

#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace swgl::raster {
namespace {

// The corners on the grid, in 32 bits (usable coordinates snap below 2^30).
struct SnappedCorners {
    int32_t x[3], y[3];
};

// snapPoint for the corners (x, y at corner[k][0] and [1]); false when any coordinate is not usable.
bool snapCorners(const float* const corner[3], SnappedCorners* out) {
#if defined(__SSE2__)
    const __m128 xy01 = _mm_setr_ps(corner[0][0], corner[0][1], corner[1][0], corner[1][1]);
    const __m128 xy22 = _mm_setr_ps(corner[2][0], corner[2][1], corner[2][0], corner[2][1]);
    const __m128 magnitudeBits = _mm_castsi128_ps(_mm_set1_epi32(0x7FFFFFFF));
    const __m128 limit = _mm_set1_ps(kMaxWindowCoordinate);
    // |v| <= limit, false for NaN, as isUsableCoordinate.
    const __m128 usable = _mm_and_ps(_mm_cmple_ps(_mm_and_ps(xy01, magnitudeBits), limit),
                                     _mm_cmple_ps(_mm_and_ps(xy22, magnitudeBits), limit));
    if (_mm_movemask_ps(usable) != 0xF) return false;
    const __m128 half = _mm_set1_ps(0.5f), scale = _mm_set1_ps(float(kSubpixelOne));
    alignas(16) int32_t snapped01[4], snapped22[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(snapped01),
                    _mm_cvtps_epi32(_mm_mul_ps(_mm_sub_ps(xy01, half), scale)));
    _mm_store_si128(reinterpret_cast<__m128i*>(snapped22),
                    _mm_cvtps_epi32(_mm_mul_ps(_mm_sub_ps(xy22, half), scale)));
    *out = {{snapped01[0], snapped01[2], snapped22[0]}, {snapped01[1], snapped01[3], snapped22[1]}};
#else
    for (int k = 0; k < 3; ++k) {
        if (!isUsableCoordinate(corner[k][0]) || !isUsableCoordinate(corner[k][1])) return false;
        out->x[k] = snapToSubpixel(corner[k][0]);
        out->y[k] = snapToSubpixel(corner[k][1]);
    }
#endif
    return true;
}

// edge.h's snappedArea from 32-bit deltas (below 2^31 for usable coordinates).
int64_t snappedArea(const SnappedCorners& p) {
    return int64_t(p.x[1] - p.x[0]) * (p.y[2] - p.y[0]) - int64_t(p.x[2] - p.x[0]) * (p.y[1] - p.y[0]);
}

} // namespace
} // namespace swgl::raster
