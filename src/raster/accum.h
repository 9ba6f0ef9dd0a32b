#pragma once
// The accumulation buffer's arithmetic (GL 1.5 section 4.2.4), on Mesa 22's storage: four signed
// 16-bit normalized channels a pixel (RGBA, rows bottom-up, as the colour buffer), 32767 standing for
// 1.0. Every operation works on a pixel rectangle the caller has cut to the scissor box.

#include "raster/fragment_ops.h"

#include <cstdint>

namespace swgl::raster {

// One accumulation buffer, `width` pixels a row; the colour buffers it reads or writes (RGBA8) have
// the same size.
struct AccumTarget {
    int16_t* accum = nullptr;
    int width = 0;
};

// glClearAccum's value as stored: Mesa converts a clamped channel c as (int(65535 c) - 1) / 2
// (measured: 4096 values, 1.0 -> 32767, -1.0 -> -32768, 0 -> 0).
int16_t accumClearValue(float channel);
void clearAccum(const AccumTarget& target, const PixelBounds& bounds, const int16_t rgba[4]);

// GL_LOAD (`load`) or GL_ACCUM: the colour times value, then as Mesa does it, truncated to 16 bits.
void accumulateColor(const AccumTarget& target, const PixelBounds& bounds, const uint8_t* color, float value,
                     bool load);
// GL_MULT: each channel times value; GL_ADD: value added to each channel.
void multiplyAccum(const AccumTarget& target, const PixelBounds& bounds, float value);
void addToAccum(const AccumTarget& target, const PixelBounds& bounds, float value);
// GL_RETURN: value times the accumulation buffer into the colour buffer, clamped to [0, 1], only
// the channels `colorWrite` lets through.
void returnAccum(const AccumTarget& target, const PixelBounds& bounds, uint8_t* color, float value,
                 const bool colorWrite[4]);

} // namespace swgl::raster
