#pragma once
// validate()'s part for rasterization and per-fragment state: points, lines, polygon stipple and offset,
// alpha, stencil, blending and the logic op, from the GL state into raster::RasterState.

#include "raster/raster.h"

namespace swgl::context {

struct Context;

void deriveFragmentState(const Context& ctx, raster::RasterState& raster);

} // namespace swgl::context
