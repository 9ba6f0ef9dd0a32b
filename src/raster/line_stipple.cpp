// Line stipple as gallium's draw stipple stage applies it ahead of llvmpipe (llvmpipe routes every
// stippled primitive through the draw module). The line is walked in steps of one pixel along its
// longer window axis, ceil(max(|dx|, |dy|)) steps; step i takes stipple counter value counter + i.
// Each run of lit steps [start, i) becomes one sub-line from t = start / length to t = i / length
// (the last run ends at t = 1), its vertices interpolated linearly in window space, attributes and
// 1/w included, and drawn with the ordinary line rules. The counter then advances by the step count,
// so along a strip the pattern continues where the previous segment left it. Measured on
// libOSMesa.so.8: lines, strips and loops of factors 1-3 match this exactly.

#include "raster/line_stipple.h"

#include <algorithm>
#include <cmath>

namespace swgl::raster {

namespace {

RasterVertex pointAlong(const RasterVertex& v0, const RasterVertex& v1, float t, int varyingCount) {
    RasterVertex v;
    v.x = v0.x + (v1.x - v0.x) * t;
    v.y = v0.y + (v1.y - v0.y) * t;
    v.z = v0.z + (v1.z - v0.z) * t;
    v.invW = v0.invW + (v1.invW - v0.invW) * t;
    for (int i = 0; i < varyingCount; ++i)
        v.varyings[i] = v0.varyings[i] + (v1.varyings[i] - v0.varyings[i]) * t;
    return v;
}

void drawRun(const RasterState& state, const FramebufferView& fb, const LineTarget& target,
             const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& provoking, float t0,
             float t1, const RowSubset& rows) {
    const int count = std::clamp(state.numVaryings, 0, kMaxVaryings);
    drawSolidLine(state, fb, target, pointAlong(v0, v1, t0, count), pointAlong(v0, v1, t1, count), provoking,
                  rows);
}

// The line's length along its longer window axis; not below 2^24 when non-finite or far beyond any
// framebuffer (such a line is not drawn).
float stippleLength(const RasterVertex& v0, const RasterVertex& v1) {
    return std::max(std::fabs(v1.x - v0.x), std::fabs(v1.y - v0.y));
}

} // namespace

int lineStippleAdvance(const RasterState& state, const RasterVertex& v0, const RasterVertex& v1) {
    const float length = stippleLength(v0, v1);
    if (!state.lineStipple || !(length < float(1 << 24))) return 0;
    return int(std::ceil(length));
}

void drawLine(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
              const RasterVertex& v1, const RasterVertex& provoking, int* stippleCounter,
              const RowSubset& rows) {
    drawLine(state, fb, lineTargetOf(state, fb), v0, v1, provoking, stippleCounter, rows);
}

void drawLine(const RasterState& state, const FramebufferView& fb, const LineTarget& target,
              const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& provoking,
              int* stippleCounter, const RowSubset& rows) {
    if (!state.lineStipple) return drawSolidLine(state, fb, target, v0, v1, provoking, rows);
    const float length = stippleLength(v0, v1);
    if (!(length < float(1 << 24))) return; // non-finite or far beyond any framebuffer
    const int factor = std::max(1, state.lineStippleFactor);
    const int steps = lineStippleAdvance(state, v0, v1);
    bool lit = false;
    int runStart = 0;
    for (int i = 0; i < steps; ++i) {
        const bool bit = stippleBitSet(*stippleCounter + i, state.lineStipplePattern, factor);
        if (bit == lit) continue;
        if (bit) {
            runStart = i;
        } else if (runStart != i) {
            drawRun(state, fb, target, v0, v1, provoking, float(runStart) / length, float(i) / length, rows);
        }
        lit = bit;
    }
    if (lit && float(runStart) < length)
        drawRun(state, fb, target, v0, v1, provoking, float(runStart) / length, 1.0f, rows);
    *stippleCounter += steps;
}

} // namespace swgl::raster
