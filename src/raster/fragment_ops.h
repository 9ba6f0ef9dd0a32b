#pragma once
// Per-fragment operations in GL 1.5 chapter 4 order, for fragments the rasterizers produce.
// Pixel ownership and the scissor test (4.1.1, 4.1.2) are applied by the rasterizers by clipping
// their pixel bounds to scissorBounds(); everything after coverage happens in writeFragment().

#include "raster/raster.h"

#include <cstddef>
#include <cstdint>

namespace swgl::raster {

// Half-open pixel rectangle [x0, x1) x [y0, y1), window coordinates, y up.
struct PixelBounds {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x0 >= x1 || y0 >= y1; }
};

// The framebuffer rectangle intersected with the scissor box when the test is on.
PixelBounds scissorBounds(const RasterState& state, const FramebufferView& fb);

// What the rasterizer hands on for one covered pixel. The colour sits in varyings[colorVarying..+3];
// later stages (texturing, fog, per-pixel lighting) will read the other varyings from here.
struct Fragment {
    int x = 0, y = 0;
    uint32_t depth24 = 0;
    const float* varyings = nullptr;
    const TexCoordDerivatives* texDerivatives = nullptr; // FragmentInput's
    // Set by a rasterizer that already ran the depth test (passing) before interpolating, which is
    // allowed when nothing earlier in the order can discard the fragment (earlyDepthTest()).
    bool depthTestPassed = false;
};

// Flat shading (GL 1.5 section 2.14.7) where more than the colours is interpolated: the primary colour
// (RGBA at colorVarying) and the secondary one (RGB at secondaryVarying, when >= 0) of `varyings`
// replaced by the provoking vertex's.
void useProvokingColors(int colorVarying, int secondaryVarying, const float* provoking, float* varyings);

// True when fragments need nothing but the depth test and a plain colour write: no per-fragment
// shading, alpha test, stencil, blending or logic op, every colour channel written (and no polygon
// stipple). Those fragments take shortcuts (simple_span.h for triangles, line.cpp's for lines) that
// store exactly what writeFragment() would, without its per-fragment branches.
bool isSimpleFragmentPath(const RasterState& state, const FramebufferView& fb);
// The same but for the per-fragment shading, which may be on: after it, the depth test and a plain
// colour write are all.
bool isSimpleAfterShading(const RasterState& state, const FramebufferView& fb);

// True when the depth test may run before interpolation and shading: no alpha test and no stencil
// test, the only earlier stages that can discard a fragment or that depend on the depth result.
bool earlyDepthTest(const RasterState& state, const FramebufferView& fb);

// The depth test alone, for earlyDepthTest(): does the fragment at (x, y) with depth24 pass?
bool depthTestPasses(const RasterState& state, const FramebufferView& fb, int x, int y, uint32_t depth24);

bool compareDepth(CompareFunc func, uint32_t fragmentDepth, uint32_t storedDepth);

// Depth test and write (4.1.6), then the colour write with per-channel mask (4.2.2). Stencil
// (4.1.5) belongs just before the depth test, alpha test (4.1.4) before that, and blending (4.1.7)
// between the depth test and the colour write. The fragment must lie inside scissorBounds().
void writeFragment(const RasterState& state, const FramebufferView& fb, const Fragment& fragment);

// writeFragment's steps after the shading, for a fragment whose shaded colour is `rgba`.
void writeShadedFragment(const RasterState& state, const FramebufferView& fb, const Fragment& fragment,
                         const float rgba[4]);

} // namespace swgl::raster
