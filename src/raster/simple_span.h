#pragma once
// The common fragment path (depth test, plain colour write; see isSimpleFragmentPath in fragment_ops.h)
// several pixels at a time: sixteen with AVX-512 (simple_span_avx512.cpp), eight with AVX2
// (simple_span_avx2.cpp; both kernels are simple_span_kernel.h's), four with SSE2. Every lane computes
// exactly what the scalar loop computes, in the same order (plane evaluation, 1/w, clamp, *255, round
// to nearest even), so the pixels are identical whichever path runs. SWGL_SIMD=sse2 or avx2 in the
// environment keeps a CPU on a narrower path (to compare them, in tests and benchmarks).

#include "raster/edge.h"
#include "raster/fragment_ops.h"
#include "raster/plane.h"
#include "raster/raster.h"

#include <cstdint>

namespace swgl::raster {

struct SimpleSpan {
    const Plane* depth;
    const Plane* invW;  // perspective-correct colour: the colour planes hold colour / w
    const Plane* color; // four planes: R, G, B, A
    bool flat;          // every pixel gets flatColor; invW and color are not read
    bool perspective;   // colour = plane / (1/w); else the plane itself (invW not read)
    uint32_t flatColor; // RGBA8 as it lies in memory
    uint8_t* colorRow;  // the row's first pixel (shadeSmallTriangleEightWide: row 0's)
    uint32_t* depthRow; // likewise; null: no depth test
    int rowWidth;       // pixels in a framebuffer row
    CompareFunc depthFunc;
    bool depthWrite;
};

// Shades pixels from x0 on, as many as the CPU's widest path can; returns the first pixel it left for
// the scalar loop (x1 with AVX2 or AVX-512, the end of the last whole group of four with SSE2, else x0).
int shadeSimpleSpanWide(const SimpleSpan& span, int py, int x0, int x1);

// The paths themselves; each returns x0 when the build lacks its instruction set. Call the eight- and
// sixteen-wide ones only where hasEightWidePath() / hasSixteenWidePath() say so.
int shadeSimpleSpanFourWide(const SimpleSpan& span, int py, int x0, int x1);
int shadeSimpleSpanEightWide(const SimpleSpan& span, int py, int x0, int x1);
int shadeSimpleSpanSixteenWide(const SimpleSpan& span, int py, int x0, int x1);

// Whether the eight-wide AVX2 code (here and in the lighting) runs: the CPU has AVX2 and SWGL_SIMD does
// not say sse2. And the sixteen-wide AVX-512 code: the CPU has AVX-512F and SWGL_SIMD says neither sse2
// nor avx2.
bool hasEightWidePath();
bool hasSixteenWidePath();

// The rows of `box` that `rows` owns: the pixels the edges cover, a group of eight or sixteen at a
// time, without spans (no division). `span` refers to row 0 of the buffers. Returns false, doing
// nothing, without AVX2 (the widest path runs: shadeSmallTriangleWide).
bool shadeSmallTriangleWide(const SimpleSpan& span, const SmallTriangleEdges& edges, const PixelBounds& box,
                            const RowSubset& rows);
bool shadeSmallTriangleEightWide(const SimpleSpan& span, const SmallTriangleEdges& edges,
                                 const PixelBounds& box, const RowSubset& rows);
bool shadeSmallTriangleSixteenWide(const SimpleSpan& span, const SmallTriangleEdges& edges,
                                   const PixelBounds& box, const RowSubset& rows);

// What the simple path needs of a queued target (parallel_raster.h), decided once per target rather
// than per triangle: whether its triangles can take drawSimpleTriangleEightWide, and the state that
// reads.
struct SimpleTriangleTarget {
    bool usable = false; // the simple fragment path on the eight-wide code, the colour in varyings 0..3
    PixelBounds clip;    // scissorBounds
    uint8_t* color = nullptr;
    uint32_t* depth = nullptr; // null: no depth test
    int rowWidth = 0;
    CompareFunc depthFunc = CompareFunc::Always;
    bool depthWrite = false;
    bool perspectiveCorrect = false;
    bool flat = false;
    bool offsetFill = false;
    float offsetFactor = 0.0f, offsetUnits = 0.0f;
};

SimpleTriangleTarget simpleTriangleTargetOf(const RasterState& state, const FramebufferView& fb);

// drawTriangle for a usable target, reading the queue's vertex layout (x, y, z, 1/w, then the
// varyings) straight from `corner` (and the flat colour from `provoking`): the same pixels, with the
// three plane equations' setup done eight attributes at a time. Returns false, having drawn nothing,
// for a triangle too large for shadeSmallTriangleWide, which drawTriangle then draws.
bool drawSimpleTriangleEightWide(const SimpleTriangleTarget& target, const float* const corner[3],
                                 const float* provoking, const RowSubset& rows);

// drawSimpleTriangleEightWide for `count` (1 .. kSimpleTriangleBatch) consecutive triangles of one
// target, set up together in lanes (simple_batch_avx2.cpp): the same pixels. Returns how many of them,
// from the first, it drew; the one after those (when fewer than count) is drawTriangle's.
constexpr int kSimpleTriangleBatch = 8;
int drawSimpleTrianglesEightWide(const SimpleTriangleTarget& target, const float* const corners[][3],
                                 const float* const provoking[], int count, const RowSubset& rows);

// For the AVX2 set-up only (built for it): the RGBA8 bytes of a queued provoking vertex's colour, as
// they lie in memory.
uint32_t flatColorOf(const float* provoking);

} // namespace swgl::raster
