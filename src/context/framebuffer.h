#pragma once
// The drawing surface a context renders into: colour (RGBA8), 24-bit depth and 8-bit stencil, rows
// bottom-up. The platform layer (OSMesa, later GLX) owns one per drawable and copies it out.

#include "raster/raster.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace swgl::context {

class Framebuffer {
  public:
    Framebuffer(int width, int height, int depthBits, int stencilBits);

    int width() const { return width_; }
    int height() const { return height_; }
    int depthBits() const { return depthBits_; }
    int stencilBits() const { return stencilBits_; }
    // Alpha bits the surface keeps: 0 for RGB formats, whose alpha reads back as 1.0 (Mesa 22 reports
    // GL_ALPHA_BITS 0 for OSMESA_RGB and glReadPixels gives alpha 255 there, measured).
    int alphaBits() const { return alphaBits_; }
    void setAlphaBits(int bits) { alphaBits_ = bits; }
    // The colour buffers glDrawBuffer and glReadBuffer may name (GL 1.5 sections 4.2.1, 4.3.2): a
    // double-buffered GLX/EGL drawable has a back buffer (GL_DOUBLEBUFFER true); OSMesa's one user
    // buffer answers to GL_FRONT and GL_BACK alike while reporting single buffering, as Mesa 22's
    // does (measured). Rendering always goes to the one colour buffer below.
    bool doubleBuffered() const { return doubleBuffered_; }
    void setDoubleBuffered(bool doubleBuffered) { doubleBuffered_ = doubleBuffered; }
    bool hasBackBuffer() const { return doubleBuffered_ || backIsFront_; }
    void setBackIsFront(bool backIsFront) { backIsFront_ = backIsFront; }
    raster::FramebufferView view();

    const uint8_t* colorRow(int y) const { return color_.data() + static_cast<size_t>(y) * width_ * 4; }
    const uint32_t* depthRow(int y) const { return depth_.data() + static_cast<size_t>(y) * width_; }
    const uint8_t* stencilRow(int y) const { return stencil_.data() + static_cast<size_t>(y) * width_; }

  private:
    int width_, height_, depthBits_, stencilBits_;
    int alphaBits_ = 8;
    bool doubleBuffered_ = false, backIsFront_ = false;
    std::vector<uint8_t> color_;
    std::vector<uint32_t> depth_;
    std::vector<uint8_t> stencil_;
};

} // namespace swgl::context
