#pragma once
// glAccum and the accumulation buffer's share of glClear (GL 1.5 sections 4.2.3, 4.2.4), on the
// surface's accumulation buffer (Framebuffer::accum); the arithmetic is raster/accum.h's.

#include "context/context.h"

namespace swgl::context {

// Whether `op` names a glAccum operation (GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD).
bool isAccumOperation(GLenum op);

// Runs `op` over the scissored drawing region. The surface has an accumulation buffer.
void accumulate(Context& ctx, GLenum op, float value);

// Sets the scissored drawing region of the accumulation buffer, if the surface has one, to
// GL_ACCUM_CLEAR_VALUE.
void clearAccumBuffer(Context& ctx);

} // namespace swgl::context
