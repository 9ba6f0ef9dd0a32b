#include "platform/glx/drawable_record.h"

#include <algorithm>

namespace swgl::platform::glx {

DrawableRecord::DrawableRecord(Display* display, GLXDrawable id, Drawable xDrawable, DrawableKind kind,
                               const Config* config, Visual* visual, int depth)
    : display(display), id(id), xDrawable(xDrawable), kind(kind), config(config), visual_(visual),
      depth_(depth), separateFront_(config->doubleBuffer) {}

bool DrawableRecord::followSize() {
    if (kind == DrawableKind::Pbuffer) return true;
    Window root;
    int x, y;
    unsigned int width, height, border, depth;
    if (!XGetGeometry(display, xDrawable, &root, &x, &y, &width, &height, &border, &depth)) return false;
    if (!framebuffer_ || framebuffer_->width() != static_cast<int>(width) ||
        framebuffer_->height() != static_cast<int>(height))
        reallocate(static_cast<int>(width), static_cast<int>(height));
    return true;
}

void DrawableRecord::makePbufferStorage(int width, int height) {
    reallocate(width, height);
}

void DrawableRecord::reallocate(int width, int height) {
    // Made before the old storage is let go: when it is refused memory (std::bad_alloc, caught by the
    // entry point) the contexts keep drawing into the old one.
    auto fresh =
        std::make_unique<context::Framebuffer>(width, height, config->depthBits, config->stencilBits);
    fresh->setAlphaBits(config->alphaBits);
    if (config->accumBits > 0) fresh->addAccumBuffer();
    fresh->setDoubleBuffered(config->doubleBuffer);
    fresh->setSeparateFront(separateFront_);
    for (context::Context* gl : boundContexts_)
        context::bindDrawSurface(*gl, nullptr); // finishes their drawing into the old storage
    framebuffer_ = std::move(fresh);
    for (context::Context* gl : boundContexts_) {
        context::bindDrawSurface(*gl, framebuffer_.get());
        gl->dirty |= context::kDirtyFramebuffer | context::kDirtyRaster | context::kDirtyViewport;
    }
}

void DrawableRecord::present() {
    if (kind == DrawableKind::Pbuffer || !framebuffer_) return;
    if (!presenter_) presenter_ = std::make_unique<Presenter>(display, xDrawable, visual_, depth_);
    presenter_->present(*framebuffer_);
    framebuffer_->markFrontShown();
}

void DrawableRecord::swapAndPresent() {
    if (framebuffer_) framebuffer_->swapBuffers();
    present();
}

void DrawableRecord::presentAfterFlush() {
    if (!framebuffer_) return;
    if (!config->doubleBuffer || (framebuffer_->hasSeparateFront() && framebuffer_->frontChangedSinceShown()))
        present();
}

void DrawableRecord::setSeparateFront(bool separate) {
    separateFront_ = separate;
    if (framebuffer_) framebuffer_->setSeparateFront(separate);
}

void DrawableRecord::attach(context::Context& gl) {
    if (std::find(boundContexts_.begin(), boundContexts_.end(), &gl) == boundContexts_.end())
        boundContexts_.push_back(&gl);
    context::bindDrawSurface(gl, framebuffer_.get());
    gl.dirty |= context::kDirtyFramebuffer | context::kDirtyRaster | context::kDirtyViewport;
}

void DrawableRecord::detach(context::Context& gl) {
    std::erase(boundContexts_, &gl);
    if (gl.drawSurface == framebuffer_.get()) context::bindDrawSurface(gl, nullptr);
}

} // namespace swgl::platform::glx
