// The accumulation buffer's operations (GL 1.5 section 4.2.4) as Mesa 22 computes them. The spec
// leaves precision and overflow open; Mesa, and so this file, keeps no headroom and does not clamp:
// every product is formed in float and truncated toward zero to an int, and its low 16 bits are
// stored, so a sum past 1.0 wraps (GL_LOAD 2.0 of 255 gives -2). Checked against Mesa 22's OSMesa on
// every 8-bit value with LOAD/ACCUM at ten values from -1 to 3.7, MULT 0.77 and 1.9, ADD -0.21 and
// 0.8: no channel differs.

#include "raster/accum.h"

#include "raster/fixed_point.h"

#include <algorithm>
#include <cmath>

namespace swgl::raster {

namespace {

// A float to an int as x86's truncating conversion does (Mesa's C casts compile to it): toward
// zero, and 0x80000000 where the float is NaN or outside int's range; then the low 16 bits.
int16_t truncateToInt16(float value) {
    constexpr float kIntRange = 2147483648.0f;
    if (!(value >= -kIntRange && value < kIntRange)) return 0; // the low 16 bits of 0x80000000
    return static_cast<int16_t>(static_cast<uint16_t>(static_cast<int32_t>(value)));
}

int16_t wrappingAdd(int16_t a, int16_t b) {
    return static_cast<int16_t>(static_cast<uint16_t>(static_cast<uint16_t>(a) + static_cast<uint16_t>(b)));
}

// Runs `apply(accumChannel, index, channel)` over the rectangle's channels, four a pixel; `index` is
// the channel's place in the accumulation and colour buffers alike.
template <class Apply>
void forEachChannel(const AccumTarget& target, const PixelBounds& bounds, Apply&& apply) {
    for (int y = bounds.y0; y < bounds.y1; ++y) {
        const size_t first = (static_cast<size_t>(y) * target.width + bounds.x0) * 4;
        const size_t count = static_cast<size_t>(bounds.x1 - bounds.x0) * 4;
        for (size_t i = first; i < first + count; ++i)
            apply(target.accum[i], i, static_cast<int>(i & 3));
    }
}

} // namespace

int16_t accumClearValue(float channel) {
    const float clamped = std::isnan(channel) ? 0.0f : std::clamp(channel, -1.0f, 1.0f);
    return static_cast<int16_t>((static_cast<int32_t>(65535.0f * clamped) - 1) / 2);
}

void clearAccum(const AccumTarget& target, const PixelBounds& bounds, const int16_t rgba[4]) {
    forEachChannel(target, bounds, [&](int16_t& accum, size_t, int channel) { accum = rgba[channel]; });
}

// Mesa reads the colour as c / 255.0f and scales it by value * 32767.0f (that product formed first).
void accumulateColor(const AccumTarget& target, const PixelBounds& bounds, const uint8_t* color, float value,
                     bool load) {
    const float scale = value * 32767.0f;
    forEachChannel(target, bounds, [&](int16_t& accum, size_t index, int) {
        const int16_t product = truncateToInt16((color[index] / 255.0f) * scale);
        accum = load ? product : wrappingAdd(accum, product);
    });
}

void multiplyAccum(const AccumTarget& target, const PixelBounds& bounds, float value) {
    forEachChannel(target, bounds,
                   [&](int16_t& accum, size_t, int) { accum = truncateToInt16(accum * value); });
}

// The addend is converted once, value * 32767.0f truncated, then added with 16-bit wrap-around.
void addToAccum(const AccumTarget& target, const PixelBounds& bounds, float value) {
    const int16_t addend = truncateToInt16(value * 32767.0f);
    forEachChannel(target, bounds, [&](int16_t& accum, size_t, int) { accum = wrappingAdd(accum, addend); });
}

// Mesa scales by value / 32767.0f and packs like any float colour: clamp, times 255, round to even.
void returnAccum(const AccumTarget& target, const PixelBounds& bounds, uint8_t* color, float value,
                 const bool colorWrite[4]) {
    const float scale = value / 32767.0f;
    forEachChannel(target, bounds, [&](int16_t& accum, size_t index, int channel) {
        if (colorWrite[channel]) color[index] = floatToUnorm8(accum * scale);
    });
}

} // namespace swgl::raster
