// glDrawBuffer and glReadBuffer (GL 1.5 sections 4.2.1, 4.3.2): which colour buffers drawing goes to
// and reads come from. Both are compiled into display lists. A name GL knows but the surface lacks
// (right, aux, or back on a single-buffered GLX drawable) is GL_INVALID_OPERATION; an unknown name
// GL_INVALID_ENUM. Which colour buffers drawing and reading then use is context/draw_buffers.h's;
// GL_NONE as a draw buffer masks colour.

#include "context/submit.h"

#include <GL/gl.h>

using namespace swgl;
using namespace swgl::context;

namespace {

enum class BufferName { Unknown, Missing, Front, Back, FrontAndBack, None };

// Stereo (right) and auxiliary buffers are never there; GL_LEFT and GL_FRONT_AND_BACK include the back
// buffer only when there is one, so they are fine on single-buffered surfaces.
BufferName classify(GLenum buffer) {
    switch (buffer) {
    case GL_NONE:
        return BufferName::None;
    case GL_FRONT:
    case GL_FRONT_LEFT:
        return BufferName::Front;
    case GL_BACK:
    case GL_BACK_LEFT:
        return BufferName::Back;
    case GL_LEFT:
    case GL_FRONT_AND_BACK:
        return BufferName::FrontAndBack;
    case GL_RIGHT:
    case GL_FRONT_RIGHT:
    case GL_BACK_RIGHT:
    case GL_AUX0:
    case GL_AUX1:
    case GL_AUX2:
    case GL_AUX3:
        return BufferName::Missing;
    default:
        return BufferName::Unknown;
    }
}

// GL_NO_ERROR when the current surface has `buffer`. Mesa 22 also takes GL_NONE and
// GL_FRONT_AND_BACK for glReadBuffer (measured, with and without a GL 1.5 override), so both
// commands accept the same names.
GLenum bufferError(const Context& ctx, GLenum buffer) {
    switch (classify(buffer)) {
    case BufferName::Unknown:
        return GL_INVALID_ENUM;
    case BufferName::Missing:
        return GL_INVALID_OPERATION;
    case BufferName::Back:
        return ctx.drawSurface && !ctx.drawSurface->hasBackBuffer() ? GL_INVALID_OPERATION : GL_NO_ERROR;
    default:
        return GL_NO_ERROR;
    }
}

void setDrawBuffer(Context& ctx, GLenum buffer) {
    if (rejectInsideBeginEnd(ctx)) return;
    if (const GLenum error = bufferError(ctx, buffer); error != GL_NO_ERROR) return setError(ctx, error);
    ctx.colorBuffer.drawBuffer = buffer;
    ctx.dirty |= kDirtyRaster | kDirtyFramebuffer;
}

void setReadBuffer(Context& ctx, GLenum buffer) {
    if (rejectInsideBeginEnd(ctx)) return;
    if (const GLenum error = bufferError(ctx, buffer); error != GL_NO_ERROR) return setError(ctx, error);
    ctx.pixelTransfer.readBuffer = buffer;
}

} // namespace

extern "C" {

void glDrawBuffer(GLenum buffer) {
    submit([=](Context& ctx) { setDrawBuffer(ctx, buffer); });
}

void glReadBuffer(GLenum buffer) {
    submit([=](Context& ctx) { setReadBuffer(ctx, buffer); });
}

} // extern "C"
