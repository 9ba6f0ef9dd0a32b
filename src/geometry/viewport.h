#pragma once
// Perspective division and the viewport transform (GL 1.5 section 2.11.1), rounded the way llvmpipe
// rounds them. See src/geometry/README.md, "Clipping".

#include "geometry/clip.h"
#include "raster/raster.h"

namespace swgl::geometry {

struct Viewport {
    int x = 0, y = 0, width = 0, height = 0;
    double zNear = 0.0, zFar = 1.0; // glDepthRange, already clamped to [0, 1]
    // > 0: the drawing surface's height. Mesa renders OSMesa's default framebuffer top-down (its
    // viewport has scale_y = -height/2 and translate_y = surfaceHeight - (y + height/2)); with this set,
    // y is rounded that way and then mirrored back to GL's bottom-up convention. 0: plain bottom-up.
    int surfaceHeight = 0;
    // llvmpipe's vertex JIT computes ndc * scale + translate with one fused multiply-add when the CPU has
    // FMA; vertices made by the clipper go through gallium's C code, which rounds twice. Leave this at
    // cpuHasFma() to match the Mesa running on the same machine.
    bool fusedMultiplyAdd = true;
};

// Whether this CPU has fused multiply-add, which llvmpipe then uses for the viewport transform.
bool cpuHasFma();

// The float scale and offset llvmpipe's viewport state holds (Mesa's _mesa_get_viewport_xform, then the
// state tracker's top-down flip when surfaceHeight > 0): window = ndc * scale + translate.
struct ViewportTransform {
    float scale[3];
    float translate[3];
};
ViewportTransform viewportTransform(const Viewport& viewport);

// Divides by w (invW = 1 / w, exactly rounded, as gallium computes it), maps to window coordinates and
// copies the first `numVaryings` varyings (the rest are zero). The vertex must be inside the view volume
// with w > 0, as clipping leaves it.
raster::RasterVertex toWindow(const ClipVertex& v, const Viewport& viewport, int numVaryings);
// The same into *out with the viewport's transform given, for many vertices under one viewport: the
// varyings from numVaryings to the next multiple of four are zeroed, those beyond left as they are.
void toWindowInto(const ClipVertex& v, const ViewportTransform& transform, const Viewport& viewport,
                  int numVaryings, raster::RasterVertex* out);

} // namespace swgl::geometry
