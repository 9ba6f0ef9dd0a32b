#pragma once
// The stencil test and its update operations (GL 1.5 section 4.1.5, with EXT_stencil_wrap's
// INCR_WRAP/DECR_WRAP of GL 1.4) on an 8-bit stencil buffer.

#include "raster/raster.h"

#include <cstdint>

namespace swgl::raster {

// "(ref & mask) FUNC (stored & mask)": the reference is on the left, as in the spec.
bool stencilTestPasses(const StencilState& stencil, uint8_t stored);

// The new stored value after `op`; only the bits of stencil.writeMask change.
uint8_t applyStencilOp(const StencilState& stencil, StencilOp op, uint8_t stored);

} // namespace swgl::raster
