#include "context/framebuffer.h"

namespace swgl::context {

Framebuffer::Framebuffer(int width, int height, int depthBits, int stencilBits)
    : width_(width), height_(height), depthBits_(depthBits), stencilBits_(stencilBits),
      color_(static_cast<size_t>(width) * height * 4, 0),
      depth_(depthBits > 0 ? static_cast<size_t>(width) * height : 0, 0xFFFFFFu),
      stencil_(stencilBits > 0 ? static_cast<size_t>(width) * height : 0, 0) {}

raster::FramebufferView Framebuffer::view() {
    raster::FramebufferView view;
    view.width = width_;
    view.height = height_;
    view.color = color_.data();
    view.depth = depth_.empty() ? nullptr : depth_.data();
    view.stencil = stencil_.empty() ? nullptr : stencil_.data();
    return view;
}

} // namespace swgl::context
