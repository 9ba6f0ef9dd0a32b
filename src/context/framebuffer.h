#pragma once
// The drawing surface a context renders into: colour (RGBA8), 24-bit depth and 8-bit stencil, rows
// bottom-up. The platform layer (OSMesa, GLX, EGL) owns one per drawable and copies it out.

#include "raster/parallel_raster.h"
#include "raster/raster.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace swgl::context {

// The colour buffers of a surface GL can name (GL 1.5 section 4.2.1); stereo and aux never exist.
enum class ColorBuffer { Front, Back };

class Framebuffer {
  public:
    Framebuffer(int width, int height, int depthBits, int stencilBits);
    ~Framebuffer() { finishPendingDrawing(); }
    Framebuffer(Framebuffer&&) = default;
    Framebuffer& operator=(Framebuffer&&) = delete;

    // Drawing keeps filled triangles queued (raster::TriangleQueue) past the draw call. The queue that
    // holds triangles for this surface is remembered here, and everything below that reads or
    // rearranges the buffers finishes it first, so callers outside the drawing path (pixel reads,
    // swaps, the platform's copies) always see finished pixels. Marking another queue finishes the
    // previous one (two contexts drawing into one surface by turns).
    void setPendingDrawing(raster::TriangleQueue* queue) {
        if (pending_ != queue) finishPendingDrawing();
        pending_ = queue;
    }
    void finishPendingDrawing() const {
        if (!pending_) return;
        raster::TriangleQueue* queue = pending_;
        pending_ = nullptr;
        queue->finish();
    }
    // A context going away or moving to another surface: its queue is finished and must not be called.
    void forgetPendingDrawing(const raster::TriangleQueue* queue) {
        if (pending_ == queue) pending_ = nullptr;
    }

    int width() const { return width_; }
    int height() const { return height_; }
    int depthBits() const { return depthBits_; }
    int stencilBits() const { return stencilBits_; }
    // The accumulation buffer (GL 1.5 section 4.2.4), when the surface was asked for one: Mesa 22 gives
    // 16 bits a channel whatever accumulation size was asked for (OSMesa accumBits 1, 8, 16, 32, 64 all
    // report GL_ACCUM_RED_BITS 16, measured), signed normalized, four channels a pixel, rows bottom-up.
    // Nothing queued draws into it: only glAccum and glClear, which run on the caller's thread.
    static constexpr int kAccumBits = 16;
    int accumBits() const { return accum_.empty() ? 0 : kAccumBits; }
    void addAccumBuffer() { accum_.assign(static_cast<size_t>(width_) * height_ * 4, 0); }
    int16_t* accum() { return accum_.empty() ? nullptr : accum_.data(); }
    // Alpha bits the surface keeps: 0 for RGB formats, whose alpha reads back as 1.0 (Mesa 22 reports
    // GL_ALPHA_BITS 0 for OSMESA_RGB and glReadPixels gives alpha 255 there, measured).
    int alphaBits() const { return alphaBits_; }
    void setAlphaBits(int bits) { alphaBits_ = bits; }
    // The colour buffers glDrawBuffer and glReadBuffer may name (GL 1.5 sections 4.2.1, 4.3.2): a
    // double-buffered GLX/EGL drawable has a back buffer (GL_DOUBLEBUFFER true); OSMesa's one user
    // buffer answers to GL_FRONT and GL_BACK alike while reporting single buffering, as Mesa 22's
    // does (measured).
    bool doubleBuffered() const { return doubleBuffered_; }
    void setDoubleBuffered(bool doubleBuffered) { doubleBuffered_ = doubleBuffered; }
    bool hasBackBuffer() const { return doubleBuffered_ || backIsFront_; }
    void setBackIsFront(bool backIsFront) { backIsFront_ = backIsFront; }

    // Whether the front colour buffer is apart from the back (double-buffered windows, GLX pbuffers);
    // otherwise one colour buffer answers to both names. Depth and stencil are always shared.
    bool hasSeparateFront() const { return !front_.empty(); }
    void setSeparateFront(bool separate);

    // Depth and stencil; `color` is null: the colour target is chosen per draw (writableColor).
    raster::FramebufferView view();

    const uint8_t* colorRow(ColorBuffer buffer, int y) const {
        finishPendingDrawing();
        return colorOf(buffer).data() + static_cast<size_t>(y) * width_ * 4;
    }
    const uint32_t* depthRow(int y) const {
        finishPendingDrawing();
        return depth_.data() + static_cast<size_t>(y) * width_;
    }
    const uint8_t* stencilRow(int y) const {
        finishPendingDrawing();
        return stencil_.data() + static_cast<size_t>(y) * width_;
    }

    // The storage of `buffer`, about to be written. `replacesAll`: the write sets every pixel (a full
    // glClear), so a back still mirroring the front need not be copied first.
    uint8_t* writableColor(ColorBuffer buffer, bool replacesAll = false);

    // glXSwapBuffers / eglSwapBuffers: the front gets the back's content and the back keeps it, as
    // Mesa's back-to-front copy does. Nothing is copied here: the two storages trade places and the
    // back mirrors the front until it is next written (then copied, unless wholly cleared).
    void swapBuffers();

    // Whether the front was drawn since the platform last showed it (glFlush shows front drawing).
    bool frontChangedSinceShown() const { return frontChanged_; }
    void markFrontShown() { frontChanged_ = false; }

    // Depth and stencil as they are, to draw a batch a second time from the same start.
    struct DepthStencilCopy {
        std::vector<uint32_t> depth;
        std::vector<uint8_t> stencil;
    };
    void saveDepthStencil(DepthStencilCopy& copy) const;
    void restoreDepthStencil(const DepthStencilCopy& copy);

  private:
    const std::vector<uint8_t>& colorOf(ColorBuffer buffer) const;
    void stopMirroring(bool replacesAll);

    int width_, height_, depthBits_, stencilBits_;
    int alphaBits_ = 8;
    bool doubleBuffered_ = false, backIsFront_ = false;
    bool backMirrorsFront_ = false; // since a swap: back_ is stale, the back's content is front_'s
    bool frontChanged_ = false;
    mutable raster::TriangleQueue* pending_ = nullptr; // see setPendingDrawing
    std::vector<uint8_t> back_;                        // the back buffer, or the only colour buffer
    std::vector<uint8_t> front_;                       // empty unless the front is separate
    std::vector<uint32_t> depth_;
    std::vector<uint8_t> stencil_;
    std::vector<int16_t> accum_; // empty without an accumulation buffer
};

} // namespace swgl::context
