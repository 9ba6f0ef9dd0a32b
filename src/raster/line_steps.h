#pragma once
// A line's parameter and colour at one major-axis step, shared by both line writers (line.cpp). The
// colour's four channels go through SSE2 lanes (the x86-64 baseline), each rounding exactly as the
// scalar formulas do: the same operations in the same order, and no contraction at the baseline.

#include "raster/fixed_point.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace swgl::raster {

// The line's parameter at the pixel centres of major-axis coordinate `key`.
inline float lineParameterAt(int key, float majorStart, float majorDelta) {
    return std::clamp((float(key) + 0.5f - majorStart) / majorDelta, 0.0f, 1.0f);
}

// Fills out[0..count) with the values from[0..count) to to[0..count) take at parameter t in [0, 1] along the
// line, perspective-correct through the ends' 1/w when asked.
inline void interpolateLine(bool perspective, float invW0, float invW1, const float* from, const float* to,
                            float t, int count, float* out) {
    if (perspective) {
        const float weight0 = invW0 * (1.0f - t), weight1 = invW1 * t;
        const float w = 1.0f / (weight0 + weight1);
        for (int i = 0; i < count; ++i)
            out[i] = (from[i] * weight0 + to[i] * weight1) * w;
    } else {
        for (int i = 0; i < count; ++i)
            out[i] = from[i] + (to[i] - from[i]) * t;
    }
}

// The unorm8 bytes of the colour from color0 to color1 at t, as interpolateLine and floatToUnorm8
// compute them: the four channels in SSE2 lanes where there are any.
inline void lineColorBytes(bool perspective, float invW0, float invW1, const float color0[4],
                           const float color1[4], float t, uint8_t out[4]) {
#if defined(__SSE2__)
    const __m128 from = _mm_loadu_ps(color0), to = _mm_loadu_ps(color1);
    __m128 value;
    if (perspective) {
        const float weight0 = invW0 * (1.0f - t), weight1 = invW1 * t;
        const float w = 1.0f / (weight0 + weight1);
        value = _mm_mul_ps(
            _mm_add_ps(_mm_mul_ps(from, _mm_set1_ps(weight0)), _mm_mul_ps(to, _mm_set1_ps(weight1))),
            _mm_set1_ps(w));
    } else {
        value = _mm_add_ps(from, _mm_mul_ps(_mm_sub_ps(to, from), _mm_set1_ps(t)));
    }
    // floatToUnorm8's clamp (value > 0 ? min(value, 1) : 0, NaN -> 0), product and rounding.
    const __m128 clamped =
        _mm_and_ps(_mm_cmpgt_ps(value, _mm_setzero_ps()), _mm_min_ps(value, _mm_set1_ps(1.0f)));
    const __m128i unorm8 = _mm_cvtps_epi32(_mm_mul_ps(clamped, _mm_set1_ps(255.0f)));
    const __m128i words = _mm_packs_epi32(unorm8, unorm8);
    const __m128i bytes = _mm_packus_epi16(words, words);
    const int packed = _mm_cvtsi128_si32(bytes);
    std::memcpy(out, &packed, 4);
#else
    float rgba[4];
    interpolateLine(perspective, invW0, invW1, color0, color1, t, 4, rgba);
    for (int channel = 0; channel < 4; ++channel)
        out[channel] = floatToUnorm8(rgba[channel]);
#endif
}

} // namespace swgl::raster
