#pragma once
// Where primitives go in GL_SELECT and GL_FEEDBACK render modes (GL 1.5 sections 5.2-5.3) instead of
// the rasterizer: each point, line and triangle as rasterization would receive it, after clipping,
// facing, culling and polygon mode, in window coordinates (RasterVertex: y up, invW = 1 / clip w, the
// clamped colour at kColorVarying and the texture coordinates at kTexCoordVarying). The context
// implements it (selection hits, feedback tokens); the pipeline only hands the primitives over.

#include "raster/raster.h"

namespace swgl::geometry {

class PrimitiveRecorder {
  public:
    virtual ~PrimitiveRecorder() = default;
    virtual void point(const raster::RasterVertex& vertex) = 0;
    // resetStipple: the first edge of a polygon outline whose stipple gallium restarts there (Mesa
    // returns it as GL_LINE_RESET_TOKEN); lines drawn as lines never set it (measured on Mesa 22).
    virtual void line(const raster::RasterVertex& a, const raster::RasterVertex& b, bool resetStipple) = 0;
    virtual void triangle(const raster::RasterVertex& a, const raster::RasterVertex& b,
                          const raster::RasterVertex& c) = 0;
};

} // namespace swgl::geometry
