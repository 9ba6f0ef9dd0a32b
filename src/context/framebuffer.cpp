#include "context/framebuffer.h"

#include <algorithm>

namespace swgl::context {

Framebuffer::Framebuffer(int width, int height, int depthBits, int stencilBits)
    : width_(width), height_(height), depthBits_(depthBits), stencilBits_(stencilBits),
      back_(static_cast<size_t>(width) * height * 4, 0),
      depth_(depthBits > 0 ? static_cast<size_t>(width) * height : 0, 0xFFFFFFu),
      stencil_(stencilBits > 0 ? static_cast<size_t>(width) * height : 0, 0) {}

void Framebuffer::setSeparateFront(bool separate) {
    finishPendingDrawing();
    backMirrorsFront_ = false;
    if (separate)
        front_ = back_; // a new front starts as the back is (both cleared on a fresh surface)
    else
        front_ = {};
}

raster::FramebufferView Framebuffer::view() {
    raster::FramebufferView view;
    view.width = width_;
    view.height = height_;
    view.depth = depth_.empty() ? nullptr : depth_.data();
    view.stencil = stencil_.empty() ? nullptr : stencil_.data();
    return view;
}

const std::vector<uint8_t>& Framebuffer::colorOf(ColorBuffer buffer) const {
    if (buffer == ColorBuffer::Front && hasSeparateFront()) return front_;
    return backMirrorsFront_ ? front_ : back_;
}

void Framebuffer::stopMirroring(bool replacesAll) {
    if (!backMirrorsFront_) return;
    finishPendingDrawing();
    if (!replacesAll) std::copy(front_.begin(), front_.end(), back_.begin());
    backMirrorsFront_ = false;
}

uint8_t* Framebuffer::writableColor(ColorBuffer buffer, bool replacesAll) {
    if (buffer == ColorBuffer::Front && hasSeparateFront()) {
        stopMirroring(false); // the back keeps what the front holds now
        frontChanged_ = true;
        return front_.data();
    }
    stopMirroring(replacesAll);
    if (!hasSeparateFront()) frontChanged_ = true;
    return back_.data();
}

void Framebuffer::swapBuffers() {
    finishPendingDrawing();
    if (!hasSeparateFront() || backMirrorsFront_) return; // the front already holds the back's content
    front_.swap(back_);
    backMirrorsFront_ = true;
    frontChanged_ = true;
}

void Framebuffer::saveDepthStencil(DepthStencilCopy& copy) const {
    finishPendingDrawing();
    copy.depth.assign(depth_.begin(), depth_.end());
    copy.stencil.assign(stencil_.begin(), stencil_.end());
}

// Copied in place: the views drawing uses keep pointing at depth_ and stencil_.
void Framebuffer::restoreDepthStencil(const DepthStencilCopy& copy) {
    finishPendingDrawing();
    std::copy(copy.depth.begin(), copy.depth.end(), depth_.begin());
    std::copy(copy.stencil.begin(), copy.stencil.end(), stencil_.begin());
}

} // namespace swgl::context
