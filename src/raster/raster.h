#pragma once
// The rasterizer's whole interface. It knows nothing of GL contexts: it takes window-space vertices,
// a RasterState and a FramebufferView, and writes pixels. See src/raster/README.md.

#include "raster/fragment_shading.h"

#include <algorithm>
#include <array>
#include <cstdint>

namespace swgl::raster {

// Per-vertex attributes interpolated across a primitive (colour, texture coordinates, later eye-space
// normal/position for per-pixel lighting). Their meaning is the caller's; RasterState says where the
// colour is.
constexpr int kMaxVaryings = 32;

// A vertex after clipping, perspective division and the viewport transform.
struct RasterVertex {
    float x, y; // window coordinates, GL convention: y up, pixel centres at integer + 0.5
    float z;    // window depth in [0, 1]
    float invW; // 1 / clip w, for perspective-correct interpolation
    float varyings[kMaxVaryings];
};

enum class CompareFunc : uint8_t { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

struct ScissorRect {
    int x = 0, y = 0, width = 0, height = 0; // window coordinates, y up
};

// Blend factors of GL 1.4 (table 4.1), each evaluated on unorm8 values as llvmpipe does.
enum class BlendFactor : uint8_t {
    Zero,
    One,
    SrcColor,
    OneMinusSrcColor,
    DstColor,
    OneMinusDstColor,
    SrcAlpha,
    OneMinusSrcAlpha,
    DstAlpha,
    OneMinusDstAlpha,
    ConstantColor,
    OneMinusConstantColor,
    ConstantAlpha,
    OneMinusConstantAlpha,
    SrcAlphaSaturate
};
enum class BlendEquation : uint8_t { Add, Subtract, ReverseSubtract, Min, Max };

struct BlendState {
    bool enabled = false;
    BlendFactor srcRGB = BlendFactor::One, dstRGB = BlendFactor::Zero;
    BlendFactor srcAlpha = BlendFactor::One, dstAlpha = BlendFactor::Zero;
    BlendEquation equationRGB = BlendEquation::Add, equationAlpha = BlendEquation::Add;
    uint8_t constantColor[4] = {0, 0, 0, 0}; // glBlendColor, clamped and converted to unorm8
};

// GL_CLEAR .. GL_SET (0x1500 .. 0x150F) in enum order.
enum class LogicOp : uint8_t {
    Clear,
    And,
    AndReverse,
    Copy,
    AndInverted,
    Noop,
    Xor,
    Or,
    Nor,
    Equiv,
    Invert,
    OrReverse,
    CopyInverted,
    OrInverted,
    Nand,
    Set
};

enum class StencilOp : uint8_t { Keep, Zero, Replace, Incr, Decr, Invert, IncrWrap, DecrWrap };

struct StencilState {
    bool enabled = false;
    CompareFunc func = CompareFunc::Always;
    uint8_t ref = 0; // clamped to [0, 255]
    uint8_t valueMask = 0xFF;
    uint8_t writeMask = 0xFF;
    StencilOp fail = StencilOp::Keep, depthFail = StencilOp::Keep, depthPass = StencilOp::Keep;
};

// A 32x32 polygon stipple (GL 1.5 section 3.5.2): row r applies where window y mod 32 = r, and bit i
// of a row where window x mod 32 = i.
using PolygonStipplePattern = std::array<uint32_t, 32>;
constexpr PolygonStipplePattern solidPolygonStipple() {
    PolygonStipplePattern rows{};
    for (uint32_t& row : rows)
        row = ~0u;
    return rows;
}
constexpr PolygonStipplePattern kSolidPolygonStipple = solidPolygonStipple();

struct RasterState {
    bool depthTest = false;
    CompareFunc depthFunc = CompareFunc::Less;
    bool depthWrite = true;
    bool colorWrite[4] = {true, true, true, true};
    bool scissorTest = false;
    ScissorRect scissor;
    // Flat shading: every fragment takes the provoking vertex's varyings (the caller passes it).
    bool flatShading = false;
    // Interpolate varyings with 1/w (GL's perspective-correct rule) or linearly in screen space.
    bool perspectiveCorrect = true;
    int numVaryings = 4; // varyings actually used, starting at index 0
    // Groups of four varyings (bit g: varyings 4g .. 4g+3) below numVaryings that no fragment stage
    // reads, so filled triangles neither set them up nor interpolate them (per-pixel lighting reads
    // the last of them but not the back colours in between). Flat shading still copies them.
    uint32_t unreadVaryingGroups = 0;
    int colorVarying = 0; // index of the RGBA colour (4 consecutive floats, each in [0, 1])
    // Texturing, colour sum, fog and per-pixel lighting (fragment_shading.h).
    FragmentShading shading;
    // Rasterization of points and lines (GL 1.5 sections 3.3, 3.4), already clamped to the
    // implementation's ranges.
    float pointSize = 1.0f;
    float lineWidth = 1.0f;
    bool lineStipple = false;
    int lineStippleFactor = 1;
    uint16_t lineStipplePattern = 0xFFFF;
    // Polygon stipple (3.5.2): filled triangles drop the fragments whose pattern bit is 0; lines, points
    // and GL_LINE / GL_POINT polygons ignore it.
    bool polygonStipple = false;
    PolygonStipplePattern polygonStipplePattern = kSolidPolygonStipple;
    // Polygon offset (3.5.5): added to the depth of filled triangles when offsetFill is set;
    // offsetLine / offsetPoint are applied by the caller to the vertices of GL_LINE / GL_POINT
    // polygons (polygon_offset.h), as gallium's draw module does before unfilling.
    bool offsetFill = false, offsetLine = false, offsetPoint = false;
    float offsetFactor = 0.0f, offsetUnits = 0.0f;
    // Per-fragment operations (chapter 4) after scissor.
    bool alphaTest = false;
    CompareFunc alphaFunc = CompareFunc::Always;
    float alphaRef = 0.0f; // clamped to [0, 1]
    StencilState stencil;
    BlendState blend;
    bool logicOpEnabled = false;
    LogicOp logicOp = LogicOp::Copy;
};

// The drawing surface. Rows are stored bottom-up (row 0 is window y = 0), as GL addresses them.
struct FramebufferView {
    int width = 0, height = 0;
    uint8_t* color = nullptr;   // RGBA8, 4 bytes per pixel, width*height pixels; may be null
    uint32_t* depth = nullptr;  // depth in the low 24 bits (0xFFFFFF = far), one per pixel; may be null
    uint8_t* stencil = nullptr; // one per pixel; may be null
};

// Signed area, in fixed-point window units, of the triangle as the rasterizer will see it after
// snapping: > 0 counter-clockwise (y up), < 0 clockwise, 0 degenerate. The geometry stage decides
// facing (culling, two-sided lighting) with this so it agrees exactly with coverage.
int64_t snappedTriangleArea(const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2);

// The rows one worker of the parallel rasterizer owns (parallel_raster.h): bands of 1 << bandShift
// rows, band b belonging to worker b % workerCount. The default owns every row.
struct RowSubset {
    int worker = 0;
    int workerCount = 1;
    int bandShift = 4;
    // Calls rowFn(y) for each of this worker's rows in [y0, y1) (framebuffer rows, y0 >= 0), in order,
    // a band at a time: one ownership test per band rather than per row.
    template <class RowFn> void forEachOwnedRow(int y0, int y1, RowFn&& rowFn) const {
        if (workerCount == 1) {
            for (int y = y0; y < y1; ++y)
                rowFn(y);
            return;
        }
        for (int y = y0; y < y1;) {
            const int band = y >> bandShift;
            const int bandEnd = std::min(y1, (band + 1) << bandShift);
            if (ownsBand(band))
                for (; y < bandEnd; ++y)
                    rowFn(y);
            y = bandEnd;
        }
    }
    bool owns(int y) const { return workerCount == 1 || ownsBand(y >> bandShift); }
    // Band b is worker b % workerCount's: a mask where the count is a power of two (the usual case: two
    // groups a thread), as the division was the costliest step of a line's row test.
    bool ownsBand(int band) const { return ownerOfBand(band) == worker; }
    int ownerOfBand(int band) const {
        const bool powerOfTwo = (workerCount & (workerCount - 1)) == 0;
        return powerOfTwo && band >= 0 ? band & (workerCount - 1) : band % workerCount;
    }
    // Whether any row of [y0, y1) is this worker's, so a triangle elsewhere costs it no setup.
    bool intersects(int y0, int y1) const {
        if (workerCount == 1) return y0 < y1;
        const int firstBand = y0 >> bandShift, lastBand = (y1 - 1) >> bandShift;
        if (lastBand - firstBand + 1 >= workerCount) return y0 < y1;
        for (int band = firstBand; band <= lastBand; ++band)
            if (ownsBand(band)) return true;
        return false;
    }
};

// The varyings drawTriangle reads: those in use plus the colour; 0 when the colour index is bad (then
// nothing is drawn).
int triangleVaryingCount(const RasterState& state);

class LitLanesBatch;

// Fills the triangle with GL's rules (see triangle.cpp for the sub-pixel grid and tie rule).
// `provoking` supplies the varyings when state.flatShading is set. Where usesLitLanes(state, fb)
// (lit_lanes_batch.h) the fragments go to `litLanes` when given (the caller flushes it), else to a
// batch of the triangle's own; a caller gives `litLanes` only where usesLitLanes holds.
void drawTriangle(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
                  const RasterVertex& v1, const RasterVertex& v2, const RasterVertex& provoking,
                  const RowSubset& rows = {}, LitLanesBatch* litLanes = nullptr);

// A line of state.lineWidth (line.cpp) and a point of state.pointSize (point.cpp), writing only the
// rows of `rows`.
void drawLine(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
              const RasterVertex& v1, const RasterVertex& provoking);
// The same, continuing the line stipple (GL 1.5 section 3.4.2) from *stippleCounter and advancing
// it by lineStippleAdvance, as along a line strip or loop; the caller sets it to 0 where GL resets
// the pattern (line_stipple.cpp). The overload above starts every line at 0.
void drawLine(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
              const RasterVertex& v1, const RasterVertex& provoking, int* stippleCounter,
              const RowSubset& rows = {});
// How far drawLine moves the stipple counter for this line (0 without stipple).
int lineStippleAdvance(const RasterState& state, const RasterVertex& v0, const RasterVertex& v1);
void drawPoint(const RasterState& state, const FramebufferView& fb, const RasterVertex& v,
               const RowSubset& rows = {});

// glClear's work on one buffer, restricted to the scissor rectangle when state.scissorTest is set, and
// to the rows of `rows`. clearColor honours state.colorWrite; clearDepth/clearStencil take the masks GL
// applies.
void clearColor(const RasterState& state, const FramebufferView& fb, const uint8_t rgba[4],
                const RowSubset& rows = {});
void clearDepth(const RasterState& state, const FramebufferView& fb, uint32_t depth24,
                const RowSubset& rows = {});
void clearStencil(const RasterState& state, const FramebufferView& fb, uint8_t value, uint8_t writeMask,
                  const RowSubset& rows = {});

} // namespace swgl::raster
