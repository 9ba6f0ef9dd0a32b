// The simple path with AVX2: the eight-lane policy for simple_span_kernel.h's pixel kernels, and the
// queue's set-up of simple targets' triangles (drawSimpleTriangleEightWide), which hands each to the
// widest kernel. This file alone is compiled with -mavx2 (and without FMA contraction), and only called
// when the CPU has AVX2 (simple_span.cpp dispatches). The arithmetic is lane for lane the scalar code's,
// so the pixels are the same bytes as the SSE2 and scalar paths give. Groups of eight start at multiples
// of eight pixels; lanes outside the span are written back with the values they had (the row is this
// thread's), and at the end of a row, where eight words would run past it, masked loads and stores
// touch nothing outside the span.

#include "raster/simple_span.h"

#include "raster/fixed_point.h"
#include "raster/polygon_offset.h"
#include "raster/simple_span_kernel.h"
#include "raster/snap_corners.h"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <type_traits>
#include <utility>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace swgl::raster {

#if defined(__AVX2__)

namespace {

// Eight lanes of AVX2 for simple_span_kernel.h. Masks are lanes of all ones or zeros.
struct Avx2Lanes {
    using Float = __m256;
    using Int = __m256i;
    using Mask = __m256i;
    static constexpr int kWidthBits = 3, kWidth = 1 << kWidthBits;

    static Float set1(float value) { return _mm256_set1_ps(value); }
    static Float zero() { return _mm256_setzero_ps(); }
    static Float add(Float a, Float b) { return _mm256_add_ps(a, b); }
    static Float mul(Float a, Float b) { return _mm256_mul_ps(a, b); }
    static Float div(Float a, Float b) { return _mm256_div_ps(a, b); }
    static Float min(Float a, Float b) { return _mm256_min_ps(a, b); }
    static Float max(Float a, Float b) { return _mm256_max_ps(a, b); }
    static Int roundToInt(Float value) { return _mm256_cvtps_epi32(value); } // to nearest even
    static Float laneOffsets() { return _mm256_set_ps(7, 6, 5, 4, 3, 2, 1, 0); }

    static Int setInt(int value) { return _mm256_set1_epi32(value); }
    static Int addInt(Int a, Int b) { return _mm256_add_epi32(a, b); }
    static Int mulInt(Int a, Int b) { return _mm256_mullo_epi32(a, b); }
    template <int Bits> static Int shiftLeftInt(Int value) { return _mm256_slli_epi32(value, Bits); }
    static Int orInt(Int a, Int b) { return _mm256_or_si256(a, b); }
    static Int andInt(Int a, Int b) { return _mm256_and_si256(a, b); }
    static Int andNotInt(Int a, Int b) { return _mm256_andnot_si256(a, b); } // ~a & b
    static Int laneIndices() { return _mm256_set_epi32(7, 6, 5, 4, 3, 2, 1, 0); }

    static Mask notNegative(Int value) { return _mm256_cmpgt_epi32(value, _mm256_set1_epi32(-1)); }
    // Lanes i with begin <= i < end.
    static Mask inRange(int begin, int end) {
        return _mm256_andnot_si256(_mm256_cmpgt_epi32(_mm256_set1_epi32(begin), laneIndices()),
                                   _mm256_cmpgt_epi32(_mm256_set1_epi32(end), laneIndices()));
    }
    static Mask both(Mask a, Mask b) { return _mm256_and_si256(a, b); }
    static bool none(Mask mask) { return _mm256_testz_si256(mask, mask); }

    // Lanes where the depth test passes; depths are below 2^24, so signed 32-bit compares are exact.
    template <CompareFunc Func> static Mask depthPasses(Int fragment, Int stored) {
        const __m256i all = _mm256_set1_epi32(-1);
        if constexpr (Func == CompareFunc::Never) return _mm256_setzero_si256();
        if constexpr (Func == CompareFunc::Less) return _mm256_cmpgt_epi32(stored, fragment);
        if constexpr (Func == CompareFunc::Equal) return _mm256_cmpeq_epi32(fragment, stored);
        if constexpr (Func == CompareFunc::LessEqual)
            return _mm256_andnot_si256(_mm256_cmpgt_epi32(fragment, stored), all);
        if constexpr (Func == CompareFunc::Greater) return _mm256_cmpgt_epi32(fragment, stored);
        if constexpr (Func == CompareFunc::NotEqual)
            return _mm256_andnot_si256(_mm256_cmpeq_epi32(fragment, stored), all);
        if constexpr (Func == CompareFunc::GreaterEqual)
            return _mm256_andnot_si256(_mm256_cmpgt_epi32(stored, fragment), all);
        return all; // Always
    }

    // Eight 32-bit words at `address`. With plainAccess (all eight lie in the framebuffer row) one
    // plain load; else only the lanes of `inSpan` are touched (the others read as 0). Masked loads and
    // stores are slow on some CPUs, so they are kept for the last pixels of a row.
    static Int loadWords(const uint32_t* address, Mask inSpan, bool plainAccess) {
        if (plainAccess) return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(address));
        return _mm256_maskload_epi32(reinterpret_cast<const int*>(address), inSpan);
    }
    // Writes `values` where `write` is set and `old` elsewhere. A plain store rewrites the words of the
    // row beside the span with the values they had: the row belongs to this thread
    // (parallel_raster.h), so no one else can change them meanwhile. Without plainAccess nothing
    // outside `inSpan` is stored.
    static void storeWhere(uint32_t* address, Int values, Int old, Mask write, Mask inSpan,
                           bool plainAccess) {
        const __m256i merged = _mm256_blendv_epi8(old, values, write);
        if (plainAccess)
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(address), merged);
        else
            _mm256_maskstore_epi32(reinterpret_cast<int*>(address), inSpan, merged);
    }
    // The colour write: a group that passed everywhere (the usual case when filling) needs no read.
    static void storeColorsWhere(uint32_t* address, Int values, Mask write, Mask inSpan, bool plainAccess) {
        if (plainAccess && _mm256_movemask_epi8(write) == -1) {
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(address), values);
            return;
        }
        storeWhere(address, values, loadWords(address, inSpan, plainAccess), write, inSpan, plainAccess);
    }
};

// The depth, 1/w and colour planes of one triangle, as setupAttributes and simpleSpanOf make them
// (triangle.cpp), computed eight attributes at a time: lane k of a vertex is its queued float k
// (x, y, z, 1/w, R, G, B, A), so lane 2 becomes the depth plane, 3 the 1/w plane, 4..7 the colour
// planes. Each lane does makePlane's arithmetic in makePlane's order, so the planes are the same bits.
struct SimpleTrianglePlanes {
    Plane depth, invW, color[4];
    bool perspective;
};

SimpleTrianglePlanes simpleTrianglePlanes(const SimpleTriangleTarget& target, const float* a, const float* b,
                                          const float* c, float depthOffset) {
    SimpleTrianglePlanes planes;
    planes.perspective =
        target.perspectiveCorrect && !target.flat && !(a[3] == 1.0f && b[3] == 1.0f && c[3] == 1.0f);
    // Polygon offset goes to the z lane only (blending keeps a -0 elsewhere as it is).
    const __m256 offset = _mm256_set1_ps(depthOffset);
    auto cornerOf = [&](const float* vertex) {
        __m256 values = _mm256_loadu_ps(vertex);
        if (target.offsetFill) values = _mm256_blend_ps(values, _mm256_add_ps(values, offset), 0x04);
        // Perspective-correct: the colour planes are those of colour / w.
        if (planes.perspective)
            values = _mm256_blend_ps(values, _mm256_mul_ps(values, _mm256_set1_ps(vertex[3])), 0xF0);
        return values;
    };
    const __m256 cornerA = cornerOf(a), cornerB = cornerOf(b), cornerC = cornerOf(c);
    const float dx01 = a[0] - b[0], dy01 = a[1] - b[1];
    const float dx20 = c[0] - a[0], dy20 = c[1] - a[1];
    const float invArea = 1.0f / (dx01 * dy20 - dx20 * dy01);
    const __m256 da01 = _mm256_sub_ps(cornerA, cornerB);
    const __m256 da20 = _mm256_sub_ps(cornerC, cornerA);
    const __m256 dadx = _mm256_mul_ps(
        _mm256_sub_ps(_mm256_mul_ps(da01, _mm256_set1_ps(dy20)), _mm256_mul_ps(_mm256_set1_ps(dy01), da20)),
        _mm256_set1_ps(invArea));
    const __m256 dady = _mm256_mul_ps(
        _mm256_sub_ps(_mm256_mul_ps(da20, _mm256_set1_ps(dx01)), _mm256_mul_ps(_mm256_set1_ps(dx20), da01)),
        _mm256_set1_ps(invArea));
    const __m256 atOrigin =
        _mm256_sub_ps(cornerA, _mm256_add_ps(_mm256_mul_ps(dadx, _mm256_set1_ps(a[0] - 0.5f)),
                                             _mm256_mul_ps(dady, _mm256_set1_ps(a[1] - 0.5f))));
    alignas(32) float origins[8], stepsX[8], stepsY[8];
    _mm256_store_ps(origins, atOrigin);
    _mm256_store_ps(stepsX, dadx);
    _mm256_store_ps(stepsY, dady);
    planes.depth = Plane{origins[2], stepsX[2], stepsY[2]};
    planes.invW = Plane{origins[3], stepsX[3], stepsY[3]};
    for (int i = 0; i < 4; ++i)
        planes.color[i] = Plane{origins[4 + i], stepsX[4 + i], stepsY[4 + i]};
    return planes;
}

// The window z offset of polygon offset, from the queued vertices (only x, y and z are read).
float depthOffsetOf(const SimpleTriangleTarget& target, const float* const corner[3]) {
    RasterVertex vertices[3];
    for (int k = 0; k < 3; ++k) {
        vertices[k].x = corner[k][0];
        vertices[k].y = corner[k][1];
        vertices[k].z = corner[k][2];
    }
    return polygonOffsetOf(target.offsetFactor, target.offsetUnits, vertices[0], vertices[1], vertices[2]);
}

// One edge from a to b of a counter-clockwise triangle as toSmallTriangleEdges gives it (makeEdge's
// function moved to the box's lower-left pixel, whose centre is (originX, originY) on the grid): the same
// integers, from 32-bit deltas. False when its values over the box do not fit in 32 bits.
bool smallEdge(int32_t ax, int32_t ay, int32_t bx, int32_t by, int32_t originX, int32_t originY,
               int64_t width, int64_t height, int e, SmallTriangleEdges* out) {
    const int32_t dx = bx - ax, dy = by - ay;
    const bool inclusive = dy < 0 || (dy == 0 && dx > 0);
    const int64_t atOrigin =
        int64_t(dy) * (ax - originX) - int64_t(dx) * (ay - originY) - (inclusive ? 0 : 1);
    const int64_t stepX = -int64_t(dy) * kSubpixelOne, stepY = int64_t(dx) * kSubpixelOne;
    if (std::abs(atOrigin) + std::abs(stepX) * width + std::abs(stepY) * height > INT32_MAX) return false;
    out->atOrigin[e] = int32_t(atOrigin);
    out->stepX[e] = int32_t(stepX);
    out->stepY[e] = int32_t(stepY);
    return true;
}

} // namespace

uint32_t flatColorOf(const float* provoking) {
    uint8_t channels[4];
    for (int c = 0; c < 4; ++c)
        channels[c] = floatToUnorm8(provoking[4 + c]);
    uint32_t packed;
    std::memcpy(&packed, channels, 4);
    return packed;
}

// drawTriangle's steps for a simple target, in its order (triangle.cpp), with the same rejections and
// the same integers as edge.h's 64-bit setup; the pixels go to the widest kernel.
bool drawSimpleTriangleEightWide(const SimpleTriangleTarget& target, const float* const corner[3],
                                 const float* provoking, const RowSubset& rows) {
    SnappedCorners p;
    if (!snapCorners(corner, &p)) return true; // dropped, as drawTriangle does
    const int64_t area = snappedArea(p);
    if (area == 0) return true;
    const SnappedPoint points[3] = {{p.x[0], p.y[0]}, {p.x[1], p.y[1]}, {p.x[2], p.y[2]}};
    const PixelBounds bounds = coverageBounds(points, target.clip);
    if (bounds.empty() || !rows.intersects(bounds.y0, bounds.y1)) return true;
    const bool counterClockwise = area > 0;
    if (!counterClockwise) {
        std::swap(p.x[1], p.x[2]);
        std::swap(p.y[1], p.y[2]);
    }
    const int64_t width = bounds.x1 - bounds.x0 + 16, height = bounds.y1 - bounds.y0;
    if (width > 1024 || height > 1024) return false;
    const int32_t originX = bounds.x0 * kSubpixelOne, originY = bounds.y0 * kSubpixelOne;
    SmallTriangleEdges small;
    for (int e = 0; e < 3; ++e) {
        const int next = e == 2 ? 0 : e + 1;
        if (!smallEdge(p.x[e], p.y[e], p.x[next], p.y[next], originX, originY, width, height, e, &small))
            return false;
    }

    const float depthOffset = target.offsetFill ? depthOffsetOf(target, corner) : 0.0f;
    // drawTriangle sets a counter-clockwise triangle up from (v1, v0, v2), as llvmpipe does.
    const SimpleTrianglePlanes planes =
        counterClockwise ? simpleTrianglePlanes(target, corner[1], corner[0], corner[2], depthOffset)
                         : simpleTrianglePlanes(target, corner[0], corner[1], corner[2], depthOffset);
    const uint32_t flatColor = target.flat ? flatColorOf(provoking) : 0;
    const SimpleSpan span{&planes.depth,      &planes.invW,     planes.color,     target.flat,
                          planes.perspective, flatColor,        target.color,     target.depth,
                          target.rowWidth,    target.depthFunc, target.depthWrite};
    return shadeSmallTriangleWide(span, small, bounds, rows);
}

int shadeSimpleSpanEightWide(const SimpleSpan& span, int py, int x0, int x1) {
    withDepthFunc(span.depthFunc,
                  [&](auto func) { shadeSpan<Avx2Lanes, decltype(func)::value>(span, py, x0, x1); });
    return x1;
}

bool shadeSmallTriangleEightWide(const SimpleSpan& span, const SmallTriangleEdges& edges,
                                 const PixelBounds& box, const RowSubset& rows) {
    withDepthFunc(span.depthFunc, [&](auto func) {
        shadeSmallTriangle<Avx2Lanes, decltype(func)::value>(span, edges, box, rows);
    });
    return true;
}

#else

int shadeSimpleSpanEightWide(const SimpleSpan&, int, int x0, int) {
    return x0;
}

bool shadeSmallTriangleEightWide(const SimpleSpan&, const SmallTriangleEdges&, const PixelBounds&,
                                 const RowSubset&) {
    return false;
}

bool drawSimpleTriangleEightWide(const SimpleTriangleTarget&, const float* const[3], const float*,
                                 const RowSubset&) {
    return false;
}

#endif

} // namespace swgl::raster
