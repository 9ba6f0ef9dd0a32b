#pragma once
// Polygon offset (GL 1.5 section 3.5.5) as Mesa 22's llvmpipe and gallium draw apply it: one offset
// per triangle, o = factor * m + units * r, added to each vertex's window z; the sum is clamped to
// [0, 1] per fragment, when depth is converted (measured: a vertex pushed past 1 keeps its plane, with
// and without the draw module's pipeline in the way). m = max(|dz/dx|, |dz/dy|) of the triangle's z plane; r
// is twice the 24-bit unit, 2 / (2^24 - 1): measured on libOSMesa.so.8 with a 24-bit depth buffer,
// glPolygonOffset(0, 100000) moves a flat triangle by 200000 steps of the buffer.

#include "raster/raster.h"

namespace swgl::raster {

// The offset of the triangle (v0, v1, v2) in window depth units ([0, 1] spans the range).
float polygonOffsetOf(float factor, float units, const RasterVertex& v0, const RasterVertex& v1,
                      const RasterVertex& v2);

// The factor's part alone, factor * m, with m from the plane's gradients times the determinant's
// reciprocal: what Mesa's feedback and selection add (its feedback draw module weighs the units 0 and
// rounds so; measured bit for bit through glFeedbackBuffer).
float feedbackPolygonOffsetOf(float factor, const RasterVertex& v0, const RasterVertex& v1,
                              const RasterVertex& v2);

// The units' part of the offset, units * r as a float; polygonOffsetOf adds factor * m to it.
float polygonOffsetUnits(float units);

// Adds `offset` to the z of `count` vertices, unclamped.
void applyDepthOffset(float offset, RasterVertex* vertices, int count);

} // namespace swgl::raster
