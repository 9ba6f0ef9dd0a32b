#include "context/draw_buffers.h"

namespace swgl::context {

namespace {

// Whether a draw with `state` may write depth or stencil (GL 1.5 sections 4.1.5, 4.1.6).
bool writesDepthOrStencil(const raster::RasterState& state, const raster::FramebufferView& view) {
    const bool depth = view.depth && state.depthTest && state.depthWrite;
    const raster::StencilState& stencil = state.stencil;
    const bool stencilChanges = stencil.fail != raster::StencilOp::Keep ||
                                stencil.depthFail != raster::StencilOp::Keep ||
                                stencil.depthPass != raster::StencilOp::Keep;
    return depth || (view.stencil && stencil.enabled && stencil.writeMask != 0 && stencilChanges);
}

} // namespace

DrawColorBuffers drawColorBuffers(const Context& ctx) {
    DrawColorBuffers result;
    const bool separateFront = ctx.drawSurface && ctx.drawSurface->hasSeparateFront();
    switch (ctx.colorBuffer.drawBuffer) {
    case GL_NONE:
        break;
    case GL_FRONT:
    case GL_FRONT_LEFT:
        result.buffers[result.count++] = ColorBuffer::Front;
        break;
    case GL_LEFT:
    case GL_FRONT_AND_BACK:
        result.buffers[result.count++] = ColorBuffer::Back;
        if (separateFront) result.buffers[result.count++] = ColorBuffer::Front;
        break;
    default: // GL_BACK, GL_BACK_LEFT
        result.buffers[result.count++] = ColorBuffer::Back;
        break;
    }
    return result;
}

ColorBuffer readColorBuffer(const Context& ctx) {
    const GLenum buffer = ctx.pixelTransfer.readBuffer;
    return buffer == GL_BACK || buffer == GL_BACK_LEFT ? ColorBuffer::Back : ColorBuffer::Front;
}

DrawPasses::DrawPasses(Context& ctx, const raster::RasterState& state)
    : ctx_(ctx), targets_(drawColorBuffers(ctx)), passCount_(targets_.count > 0 ? targets_.count : 1),
      keepsDepthStencil_(passCount_ > 1 && writesDepthOrStencil(state, ctx.pipeline.framebuffer)) {
    if (targets_.count == 0) targets_.buffers[targets_.count++] = ColorBuffer::Back; // colour is masked
}

void DrawPasses::begin(int pass) {
    Framebuffer& surface = *ctx_.drawSurface;
    if (keepsDepthStencil_) {
        if (pass == 0)
            surface.saveDepthStencil(start_);
        else
            surface.restoreDepthStencil(start_);
    }
    ctx_.pipeline.framebuffer.color = surface.writableColor(targets_.buffers[pass]);
}

} // namespace swgl::context
