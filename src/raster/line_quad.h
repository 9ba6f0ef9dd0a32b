#pragma once
// The parallelogram llvmpipe fills for a non-smooth line of any width (lp_setup_line.c; st/mesa leaves
// wide lines to it, not to draw's wide-line stage), in llvmpipe's own orientation: y down, the
// framebuffer's height flipped.
//
// An x-major line is widened vertically, a y-major one horizontally, by round(width) / 2 pixels each
// side (util_iround, so 1.5 draws 2 pixels and 2.5 draws 3). Its two ends are decided by the
// diamond-exit rule: an end that should (or should not) light its pixel but whose end edge would not
// (would) reach that pixel's centre is moved half a pixel along the line. The four corners are then
// snapped to 1/256 pixel and the parallelogram is filled with the triangle fill rule. Snapping the
// moved corners is why a centre that lies exactly on the ideal line can fall either side of it.
// Checked on 400 random lines of widths 1 to 5 against Mesa 22 llvmpipe.

#include "raster/edge.h"

#include <algorithm>
#include <cstdint>

namespace swgl::raster {

// A window position with y measured downwards from the framebuffer's top (height - y).
struct YDownPoint {
    float x, y;
};

// The corners on the 1/256 grid, pixel centres at multiples of 256, y down. Corners 0 and 3 lie at one
// end, 1 and 2 at the other, so edges 0 (corner 0 to 1) and 2 run along the line and edges 1 and 3
// across its ends. `xMajor` is the axis the line was widened across (vertically when set), by `width`
// pixels: edge 2 is edge 0 reversed and moved that far across, so at any major coordinate between the
// ends exactly `width` pixel centres lie between them (one edge is inclusive, the other not).
struct LineQuad {
    int64_t x[4], y[4];
    bool xMajor;
    int width;
};

// llvmpipe rounds the width to whole pixels (util_iround: 1.5 -> 2, 2.5 -> 3), at least one: lround
// without its libm call (inline, per line), NaN and widths below 1.5 giving 1, the rest rounded half
// away from zero from their exact fractional part.
inline int lineWidthInPixels(float width) {
    if (!(width >= 1.5f)) return 1;
    const float clamped = std::min(width, 1.0e6f);
    const int whole = int(clamped);
    return whole + int(clamped - float(whole) >= 0.5f);
}

// The parallelogram of the line from `a` to `b`, `width` whole pixels wide. The ends must differ, and
// lie within 2^22 of the origin (isUsableCoordinate).
LineQuad makeLineQuad(YDownPoint a, YDownPoint b, int width);

// How many lines' quads are made together (makeLineQuads).
constexpr int kLineLanes = 8;

// kLineLanes lines' quads as lanes, one array per coordinate. In line k's major and minor coordinates
// (x and y for an x-major line), with h = width * 128 (half the width in 1/256 pixels), its corners 0
// to 3 are (firstMajor, firstMinor - h), (lastMajor, lastMinor - h), (lastMajor, lastMinor + h) and
// (firstMajor, firstMinor + h).
struct LineQuadLanes {
    alignas(32) int32_t firstMajor[kLineLanes], lastMajor[kLineLanes],
        firstMinor[kLineLanes], lastMinor[kLineLanes];
    alignas(32) int32_t xMajor[kLineLanes]; // all ones or zero
    int width;
    LineQuad quad(int k) const;
};

// makeLineQuad for kLineLanes lines at once (a[k] to b[k]), in AVX2 lanes where the CPU has them, else
// SSE2's: the same quads. Lanes whose line breaks makeLineQuad's conditions give meaningless quads,
// and nothing else.
void makeLineQuads(const YDownPoint a[kLineLanes], const YDownPoint b[kLineLanes], int width,
                   LineQuadLanes& out);

// Edge i of the quad (from corner i to corner i + 1) as an EdgeFunction over y-down pixel centres:
// covered when >= 0, llvmpipe's fill rule folded in (bottom-edge convention: edges with dcdx < 0, or
// dcdx == 0 and dcdy < 0, are inclusive). Inline: the walk asks for three edges of every line.
inline EdgeFunction quadEdge(const LineQuad& q, int i) {
    const int j = (i + 1) % 4;
    const int64_t dcdx = q.y[i] - q.y[j], dcdy = q.x[i] - q.x[j];
    const bool inclusive = dcdx < 0 || (dcdx == 0 && dcdy < 0);
    EdgeFunction e;
    // value(X, Y) = dcdx * (x_i - X) - dcdy * (y_i - Y), > 0 inside; inclusive edges admit 0.
    e.c = dcdx * q.x[i] - dcdy * q.y[i] - (inclusive ? 0 : 1);
    e.stepX = -dcdx * kSubpixelOne;
    e.stepY = dcdy * kSubpixelOne;
    return e;
}

} // namespace swgl::raster
