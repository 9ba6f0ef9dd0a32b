#include "context/context.h"

namespace swgl::context {

Context::Context() {
    batch.clear();
}

MatrixStack& Context::currentMatrixStack() {
    switch (transform.matrixMode) {
    case GL_PROJECTION: return projection;
    case GL_TEXTURE: return textureMatrix;
    default: return modelview;
    }
}

void setError(Context& ctx, GLenum error) {
    if (ctx.pendingError == GL_NO_ERROR) ctx.pendingError = error;
}

} // namespace swgl::context
