#pragma once
// Exact integer edge functions on the 1/256-pixel grid, with llvmpipe's tie rule.
//
// Tie rule, verified against Mesa 22 OSMesa: a pixel centre exactly on an edge belongs to the
// triangle when the edge is a left edge or a horizontal bottom edge (GL window coordinates, y up);
// on a right or top edge it does not. llvmpipe rasterizes a y-down framebuffer, and st/mesa sets
// bottom_edge_rule for window-system framebuffers; in lp_setup_tri.c that makes c++ (inclusive) for
// edges with dcdx < 0 or (dcdx == 0 and dcdy < 0), which after the y flip is "left or bottom" here.

#include "raster/fixed_point.h"

#include <algorithm>
#include <cstdint>

namespace swgl::raster {

struct SnappedPoint {
    int64_t x = 0, y = 0; // window coordinate - 0.5, in 1/256 pixel: pixel centre (px, py) is (256px, 256py)
};

// Snaps a window position; false when it is non-finite or beyond kMaxWindowCoordinate.
inline bool snapPoint(float x, float y, SnappedPoint* out) {
    if (!isUsableCoordinate(x) || !isUsableCoordinate(y)) return false; // also rejects NaN
    out->x = snapToSubpixel(x);
    out->y = snapToSubpixel(y);
    return true;
}

// value(px, py) = c + stepX * px + stepY * py, >= 0 exactly when pixel centre (px, py) is covered
// (the tie rule is folded into c). Magnitudes: |c| < 2^61, steps < 2^39 (see kMaxWindowCoordinate).
struct EdgeFunction {
    int64_t c = 0, stepX = 0, stepY = 0;
    int64_t atRow(int py) const { return c + stepY * py; }
};

// The edge from a to b of a triangle wound counter-clockwise (y up): the interior is on its left.
inline EdgeFunction makeEdge(SnappedPoint a, SnappedPoint b) {
    const int64_t dx = b.x - a.x;
    const int64_t dy = b.y - a.y;
    // Counter-clockwise: left edges run downwards, bottom edges run to the right.
    const bool inclusive = dy < 0 || (dy == 0 && dx > 0);
    EdgeFunction e;
    e.c = dy * a.x - dx * a.y - (inclusive ? 0 : 1);
    e.stepX = -dy * kSubpixelOne;
    e.stepY = dx * kSubpixelOne;
    return e;
}

inline int64_t floorDiv(int64_t numerator, int64_t positiveDenominator) {
    int64_t q = numerator / positiveDenominator;
    if (numerator % positiveDenominator != 0 && numerator < 0) --q;
    return q;
}

// Narrows [x0, x1) on one row to the pixels whose edge value rowValue + stepX * px is >= 0.
inline void clipSpanToEdge(int64_t rowValue, int64_t stepX, int64_t* x0, int64_t* x1) {
    if (stepX == 0) {
        if (rowValue < 0) *x1 = *x0;
    } else if (stepX > 0) {
        *x0 = std::max(*x0, -floorDiv(rowValue, stepX)); // ceil(-rowValue / stepX)
    } else {
        *x1 = std::min(*x1, floorDiv(rowValue, -stepX) + 1);
    }
}

} // namespace swgl::raster
