// One-pixel-wide lines (GL 1.5 section 3.4.1, "diamond exit"). Along the major axis a pixel column
// (row) is drawn when its centre lies in the half-open interval from the start point to the end
// point; then the diamond rule fixes the ends: a start point inside its pixel's diamond
// (|dx| + |dy| < 1/2 from the centre) lights that pixel, an end point inside one does not. Across
// the major axis the pixel below the line at that centre is lit, a line exactly on a pixel border
// taking the lower (left) pixel. All of this was checked on 23 lines against Mesa 22 llvmpipe, both
// directions, including lines through centres, on borders and inside one diamond. Varyings are
// interpolated along the major axis, perspective-correct through 1/w when asked; depth linearly.

#include "raster/edge.h"
#include "raster/fixed_point.h"
#include "raster/fragment_ops.h"
#include "raster/raster.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <utility>

namespace swgl::raster {

namespace {

// Fills `out` with the varyings at parameter t in [0, 1] from v0 to v1.
void interpolateLine(const RasterState& state, const RasterVertex& v0, const RasterVertex& v1, float t,
                     int count, float* out) {
    if (state.perspectiveCorrect) {
        const float invW0 = v0.invW * (1.0f - t), invW1 = v1.invW * t;
        const float w = 1.0f / (invW0 + invW1);
        for (int i = 0; i < count; ++i)
            out[i] = (v0.varyings[i] * invW0 + v1.varyings[i] * invW1) * w;
    } else {
        for (int i = 0; i < count; ++i)
            out[i] = v0.varyings[i] + (v1.varyings[i] - v0.varyings[i]) * t;
    }
}

// Decided on the 1/256 grid, not in float: Mesa leaves (4.6f, 1.9f) outside the diamond of pixel
// (4, 1), where float arithmetic puts it inside by one ulp.
bool insideDiamond(float x, float y) {
    const int64_t sx = int64_t(std::nearbyint(x * float(kSubpixelOne)));
    const int64_t sy = int64_t(std::nearbyint(y * float(kSubpixelOne)));
    const int64_t half = kSubpixelOne / 2;
    const int64_t offsetX = sx - (floorDiv(sx, kSubpixelOne) * kSubpixelOne + half);
    const int64_t offsetY = sy - (floorDiv(sy, kSubpixelOne) * kSubpixelOne + half);
    return std::abs(offsetX) + std::abs(offsetY) < half;
}

} // namespace

void drawLine(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
              const RasterVertex& v1, const RasterVertex& provoking) {
    if (!isUsableCoordinate(v0.x) || !isUsableCoordinate(v0.y) || !isUsableCoordinate(v1.x) ||
        !isUsableCoordinate(v1.y)) {
        return;
    }
    if (state.colorVarying < 0 || state.colorVarying > kMaxVaryings - 4) return;
    const int count = std::clamp(std::max(state.numVaryings, state.colorVarying + 4), 0, kMaxVaryings);
    const float dx = v1.x - v0.x, dy = v1.y - v0.y;
    const bool xMajor = std::fabs(dx) >= std::fabs(dy);
    const float majorDelta = xMajor ? dx : dy;
    if (majorDelta == 0.0f) return;
    const float majorStart = xMajor ? v0.x : v0.y;
    const float minorStart = xMajor ? v0.y : v0.x;
    const float minorSlope = (xMajor ? dy : dx) / majorDelta;

    // Pixel indices i along the major axis whose centre i + 0.5 lies in [start, end) (or (end, start]).
    int first, last;
    if (majorDelta > 0) {
        first = int(std::ceil(majorStart - 0.5f));
        last = int(std::ceil(majorStart + majorDelta - 0.5f)) - 1;
    } else {
        first = int(std::floor(majorStart - 0.5f));
        last = int(std::floor(majorStart + majorDelta - 0.5f)) + 1;
    }
    const int step = majorDelta > 0 ? 1 : -1;
    const float majorEnd = xMajor ? v1.x : v1.y;
    if (insideDiamond(v0.x, v0.y)) first = int(std::floor(majorStart));
    if (insideDiamond(v1.x, v1.y)) last = int(std::floor(majorEnd)) - step;
    const PixelBounds bounds = scissorBounds(state, fb);
    // Only the part of the walk inside the bounds matters; this also bounds the loop for long lines.
    const int majorLow = xMajor ? bounds.x0 : bounds.y0, majorHigh = (xMajor ? bounds.x1 : bounds.y1) - 1;
    if (step > 0) {
        first = std::max(first, majorLow);
        last = std::min(last, majorHigh);
    } else {
        first = std::min(first, majorHigh);
        last = std::max(last, majorLow);
    }
    float interpolated[kMaxVaryings];
    Fragment fragment;
    fragment.varyings = state.flatShading ? provoking.varyings : interpolated;
    for (int i = first; step > 0 ? i <= last : i >= last; i += step) {
        const float t = (float(i) + 0.5f - majorStart) / majorDelta;
        const float minor = minorStart + minorSlope * (float(i) + 0.5f - majorStart);
        const int j = int(std::ceil(minor)) - 1;
        fragment.x = xMajor ? i : j;
        fragment.y = xMajor ? j : i;
        if (fragment.x < bounds.x0 || fragment.x >= bounds.x1 || fragment.y < bounds.y0 ||
            fragment.y >= bounds.y1) {
            continue;
        }
        fragment.depth24 = depthToUnorm24(v0.z + (v1.z - v0.z) * t);
        if (!state.flatShading) interpolateLine(state, v0, v1, t, count, interpolated);
        writeFragment(state, fb, fragment);
    }
}

} // namespace swgl::raster
