#pragma once
// Exact integer edge functions on the 1/256-pixel grid, with llvmpipe's tie rule.
//
// Tie rule, verified against Mesa 22 OSMesa: a pixel centre exactly on an edge belongs to the
// triangle when the edge is a left edge or a horizontal bottom edge (GL window coordinates, y up);
// on a right or top edge it does not. llvmpipe rasterizes a y-down framebuffer, and st/mesa sets
// bottom_edge_rule for window-system framebuffers; in lp_setup_tri.c that makes c++ (inclusive) for
// edges with dcdx < 0 or (dcdx == 0 and dcdy < 0), which after the y flip is "left or bottom" here.

#include "raster/fixed_point.h"
#include "raster/fragment_ops.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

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

// Twice the signed area of the snapped triangle: > 0 counter-clockwise (y up).
inline int64_t snappedArea(SnappedPoint p0, SnappedPoint p1, SnappedPoint p2) {
    return (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
}

// Pixels whose centres lie inside the snapped bounding box, clipped to the scissor bounds.
inline PixelBounds coverageBounds(const SnappedPoint p[3], const PixelBounds& clip) {
    const int64_t minX = std::min({p[0].x, p[1].x, p[2].x}), maxX = std::max({p[0].x, p[1].x, p[2].x});
    const int64_t minY = std::min({p[0].y, p[1].y, p[2].y}), maxY = std::max({p[0].y, p[1].y, p[2].y});
    // Pixel centres are the multiples of kSubpixelOne; >> rounds towards minus infinity (C++20).
    const auto ceilToPixel = [](int64_t v) { return -((-v) >> kSubpixelBits); };
    const auto floorToPixel = [](int64_t v) { return v >> kSubpixelBits; };
    PixelBounds b;
    b.x0 = int(std::max<int64_t>(clip.x0, ceilToPixel(minX)));
    b.y0 = int(std::max<int64_t>(clip.y0, ceilToPixel(minY)));
    b.x1 = int(std::min<int64_t>(clip.x1, floorToPixel(maxX) + 1));
    b.y1 = int(std::min<int64_t>(clip.y1, floorToPixel(maxY) + 1));
    return b;
}

// A small triangle's three edge functions relative to the lower-left pixel of its bounding box, when
// every value over the box and eight pixels either side of it fits in 32 bits.
struct SmallTriangleEdges {
    int32_t atOrigin[3], stepX[3], stepY[3];
};

// The edges as 32-bit values relative to the box's lower-left pixel, when every value over the box and
// eight pixels either side fits (small triangles, the common case): then rows need no division
// (shadeSmallTriangleEightWide).
inline bool toSmallTriangleEdges(const EdgeFunction edges[3], const PixelBounds& bounds,
                                 SmallTriangleEdges* out) {
    constexpr int64_t kLimit = INT32_MAX;
    const int64_t width = bounds.x1 - bounds.x0 + 16, height = bounds.y1 - bounds.y0;
    if (width > 1024 || height > 1024) return false; // keeps the products below far from overflow
    for (int e = 0; e < 3; ++e) {
        const int64_t atOrigin = edges[e].c + edges[e].stepX * bounds.x0 + edges[e].stepY * bounds.y0;
        const int64_t reach =
            std::abs(atOrigin) + std::abs(edges[e].stepX) * width + std::abs(edges[e].stepY) * height;
        if (reach > kLimit) return false;
        out->atOrigin[e] = int32_t(atOrigin);
        out->stepX[e] = int32_t(edges[e].stepX);
        out->stepY[e] = int32_t(edges[e].stepY);
    }
    return true;
}

} // namespace swgl::raster
