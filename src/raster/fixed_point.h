#pragma once
// Window coordinates to llvmpipe's sub-pixel grid, and the float -> unorm conversions of its render
// targets. Every rule here was measured against Mesa 22 OSMesa (llvmpipe) with exact inputs.

#include <cmath>
#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace swgl::raster {

// Round to nearest, ties to even, in the current rounding mode (the default): what llvmpipe's cvtps
// does. One cvtss2si instruction on x86-64, where std::nearbyint is a library call.
inline int32_t roundToNearestEven(float value) {
#if defined(__SSE2__)
    return _mm_cvtss_si32(_mm_set_ss(value));
#else
    return static_cast<int32_t>(std::nearbyint(value));
#endif
}

// 8 fractional bits: llvmpipe's FIXED_ORDER (lp_rast.h), 1/256 pixel.
constexpr int kSubpixelBits = 8;
constexpr int32_t kSubpixelOne = 1 << kSubpixelBits;

// Largest |window coordinate| accepted. Snapped values then stay below 2^29, edge deltas below 2^30,
// and an edge function (two products of deltas plus per-pixel steps) below 2^62, so 64-bit integer
// edge arithmetic cannot overflow. Primitives with a vertex beyond this (or non-finite) are dropped:
// the geometry stage clips to the view volume, so only w near 0 or a guard band can get here.
constexpr float kMaxWindowCoordinate = float(1 << 21);

inline bool isUsableCoordinate(float value) {
    return std::fabs(value) <= kMaxWindowCoordinate;
}

// llvmpipe's triangle setup (calc_fixed_position, SSE path) computes cvtps((x - 0.5f) * 256.0f): the
// half-pixel offset is subtracted in float, then rounded to nearest even (MXCSR default). Pixel
// centres then sit on multiples of 256.
inline int32_t snapToSubpixel(float windowCoordinate) {
    return roundToNearestEven((windowCoordinate - 0.5f) * float(kSubpixelOne));
}

// Colour to an 8-bit UNORM channel: clamp, multiply by 255 in float, round to nearest even. Matched
// bit-exactly against llvmpipe on 4096 values including every k/255 +- half-step boundary.
inline uint8_t floatToUnorm8(float value) {
    const float clamped = value > 0.0f ? (value < 1.0f ? value : 1.0f) : 0.0f; // NaN -> 0
    return static_cast<uint8_t>(roundToNearestEven(clamped * 255.0f));
}

constexpr uint32_t kDepthMax = 0xFFFFFF;

// Window depth to Z24_UNORM: clamp to [0, 1] (NaN -> 0), multiply by 2^24-1 in float, round to nearest
// even. Matched bit-exactly against llvmpipe's Z24_UNORM_S8_UINT buffer on 4096 depths (a double
// product or truncation each disagree on ~10% of them). The depth test compares these integers.
inline uint32_t depthToUnorm24(float depth) {
    const float clamped = depth > 0.0f ? (depth < 1.0f ? depth : 1.0f) : 0.0f;
    return static_cast<uint32_t>(roundToNearestEven(clamped * float(kDepthMax)));
}

} // namespace swgl::raster
