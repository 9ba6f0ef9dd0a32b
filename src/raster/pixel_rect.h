#pragma once
// Fragments of pixel rectangles: glDrawPixels, glCopyPixels (GL 1.5 sections 3.6.5, 4.3.3) and
// glBitmap (3.7). The caller has unpacked the image and applied the pixel transfer; this file places
// the (zoomed) rectangle and hands every fragment to writeFragment(), so the per-fragment operations,
// texturing and fog apply as for primitives. Knows no Context.

#include "raster/raster.h"

#include <cstdint>

namespace swgl::raster {

// The window-space corner of the rectangle (already rounded as GL and Mesa round the raster position)
// and the zoom factors of glPixelZoom; a negative zoom mirrors the image about the corner.
struct PixelPlacement {
    int x = 0, y = 0;
    float zoomX = 1, zoomY = 1;
};

// One rectangle's fragment values. Each per-pixel array is width * height entries, row 0 (the bottom
// row) first; a null array means the constant from `varyings` / `depth24`.
struct PixelRectangle {
    int width = 0, height = 0;
    const float* rgba = nullptr;       // colours, 4 floats each, in [0, 1]
    const uint32_t* depths = nullptr;  // window depths as Z24 values
    const uint8_t* coverage = nullptr; // glBitmap: a fragment only where non-zero
    uint32_t depth24 = 0;              // the depth of every fragment when `depths` is null
    const float* varyings = nullptr;   // the raster position's varyings (colour, texture coordinates, ...)
    int numVaryings = 0;               // at most kMaxVaryings
};

// Which pixels a zoomed row or column covers and which source pixel each shows. Mesa's llvmpipe draws
// the rectangle as a quad from the corner to corner + size * zoom: a pixel is covered when its centre
// lies in the half-open span [low, high) (measured: zooms 1.5, -1.5, 2.5 and -2.5 include the low edge
// and exclude the high one, whatever the sign), and it shows the source pixel its centre falls in.
struct ZoomedSpan {
    int first = 0, end = 0; // covered pixels [first, end)
    int origin = 0;
    int size = 0;
    float zoom = 1;
    int sourceIndex(int pixel) const;
};

ZoomedSpan zoomedSpan(int origin, int size, float zoom);

// Draws the rectangle's fragments through the per-fragment operations of `state`.
void drawPixelRectangle(const RasterState& state, const FramebufferView& fb, const PixelPlacement& placement,
                        const PixelRectangle& rectangle);

// glDrawPixels / glCopyPixels of stencil indices: written straight to the stencil buffer through the
// write mask, inside the scissor box (GL 1.5 section 4.3.1); no other fragment operation applies.
void drawStencilRectangle(const RasterState& state, const FramebufferView& fb,
                          const PixelPlacement& placement, int width, int height, const uint8_t* stencil);

} // namespace swgl::raster
