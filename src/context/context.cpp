#include "context/context.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace swgl::context {

Context::Context() {
    batch.clear();
    const char* accuracy = std::getenv("SWGL_ACCURACY");
    if (accuracy && std::strcmp(accuracy, "fast") == 0) this->accuracy = Accuracy::Fast;
    if (accuracy && std::strcmp(accuracy, "reference") == 0) this->accuracy = Accuracy::Reference;
    // Tests draw long primitives in small blocks, so that every split a primitive type has is reached.
    if (const char* block = std::getenv("SWGL_STREAM_BLOCK"))
        streamBlockVertices = std::max(geometry::kMinStreamBlockVertices, std::atoi(block));
}

Context::~Context() {
    bindDrawSurface(*this, nullptr);
}

void bindDrawSurface(Context& ctx, Framebuffer* surface) {
    finishQueuedDrawing(ctx);
    if (ctx.drawSurface) ctx.drawSurface->forgetPendingDrawing(&ctx.scratch.triangles);
    ctx.drawSurface = surface;
}

void finishQueuedDrawing(Context& ctx) {
    ctx.scratch.triangles.finish();
    if (ctx.drawSurface) ctx.drawSurface->finishPendingDrawing(); // another context's, drawing here too
}

// Light 0 is white by default; the others are black (GL 1.5 table 6.12).
LightingState::LightingState() {
    lights[0].diffuse = {1, 1, 1, 1};
    lights[0].specular = {1, 1, 1, 1};
}

MatrixStack& Context::currentMatrixStack() {
    switch (transform.matrixMode) {
    case GL_PROJECTION:
        return projection;
    case GL_TEXTURE:
        return textureMatrix;
    default:
        return modelview;
    }
}

void trackColorMaterial(Context& ctx) {
    LightingState& state = ctx.lighting;
    if (!state.colorMaterial) return;
    const lighting::ColorMaterial& tracking = state.colorMaterialTracking;
    if (tracking.front) lighting::applyColorMaterial(tracking.property, ctx.current.color, state.material[0]);
    if (tracking.back) lighting::applyColorMaterial(tracking.property, ctx.current.color, state.material[1]);
}

void initializeViewportOnce(Context& ctx, int surfaceWidth, int surfaceHeight) {
    if (ctx.viewportInitialized) return;
    ctx.viewport.width = surfaceWidth;
    ctx.viewport.height = surfaceHeight;
    ctx.scissor.width = surfaceWidth;
    ctx.scissor.height = surfaceHeight;
    ctx.viewportInitialized = true;
    // GL 1.5 sections 4.2.1, 4.3.2: GL_BACK when the surface is double-buffered, else GL_FRONT.
    const bool doubleBuffered = ctx.drawSurface && ctx.drawSurface->doubleBuffered();
    ctx.colorBuffer.drawBuffer = ctx.pixelTransfer.readBuffer = doubleBuffered ? GL_BACK : GL_FRONT;
    ctx.dirty |= kDirtyViewport | kDirtyRaster;
}

void setError(Context& ctx, GLenum error) {
    if (ctx.pendingError == GL_NO_ERROR) ctx.pendingError = error;
}

} // namespace swgl::context
