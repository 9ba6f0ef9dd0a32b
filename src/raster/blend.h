#pragma once
// Blending (GL 1.5 section 4.1.7, with GL 1.4's constant colour, separate functions and
// equations) and the logic op (4.1.10) on an RGBA8 target, in llvmpipe's unorm8 arithmetic.

#include "raster/raster.h"

#include <cstdint>

namespace swgl::raster {

// a * b / 255 as llvmpipe's 8-bit normalized multiply computes it: (t + (t >> 8) + 128) >> 8 with
// t = a * b. It is not always the correctly rounded quotient: 208 * 236 / 255 = 192.502 gives 192.
// Matched exactly on ~1.3 million channel blends against Mesa 22 llvmpipe (every factor and equation).
constexpr uint8_t multiplyUnorm8(unsigned a, unsigned b) {
    const unsigned product = a * b;
    return uint8_t((product + (product >> 8) + 128) >> 8);
}

// `color` holds the incoming fragment colour and receives the blended result; `dst` is the stored
// pixel. Factors and equation results are computed on unorm8 values; ADD and the SUBTRACTs
// saturate to [0, 255]; MIN and MAX ignore the factors.
void blendPixel(const BlendState& blend, const uint8_t dst[4], uint8_t color[4]);

// `color` receives op(color, dst) channel by channel.
void applyLogicOp(LogicOp op, const uint8_t dst[4], uint8_t color[4]);

} // namespace swgl::raster
