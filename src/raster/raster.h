#pragma once
// The rasterizer's whole interface. It knows nothing of GL contexts: it takes window-space vertices,
// a RasterState and a FramebufferView, and writes pixels. See src/raster/README.md.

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
    int numVaryings = 4;  // varyings actually used, starting at index 0
    int colorVarying = 0; // index of the RGBA colour (4 consecutive floats, each in [0, 1])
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

// Fills the triangle with GL's rules (see triangle.cpp for the sub-pixel grid and tie rule).
// `provoking` supplies the varyings when state.flatShading is set.
void drawTriangle(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
                  const RasterVertex& v1, const RasterVertex& v2, const RasterVertex& provoking);

// One-pixel-wide line and one-pixel point (full line/point rules come later).
void drawLine(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
              const RasterVertex& v1, const RasterVertex& provoking);
void drawPoint(const RasterState& state, const FramebufferView& fb, const RasterVertex& v);

// glClear's work on one buffer, restricted to the scissor rectangle when state.scissorTest is set.
// clearColor honours state.colorWrite; clearDepth/clearStencil take the masks GL applies.
void clearColor(const RasterState& state, const FramebufferView& fb, const uint8_t rgba[4]);
void clearDepth(const RasterState& state, const FramebufferView& fb, uint32_t depth24);
void clearStencil(const RasterState& state, const FramebufferView& fb, uint8_t value, uint8_t writeMask);

} // namespace swgl::raster
