#pragma once
// What GLX knows of one drawable: the X window or pixmap behind it (none for a pbuffer), the config it
// was made with, the Framebuffer contexts render into, and how it is shown. The framebuffer follows
// the X drawable's size, checked at glXMakeCurrent and glXSwapBuffers (GLX has no resize callback;
// XGetGeometry is the reliable way to learn it without owning the program's event queue).

#include "context/context.h"
#include "platform/glx/fb_config.h"
#include "platform/glx/presenter.h"

#include <memory>
#include <vector>

namespace swgl::platform::glx {

enum class DrawableKind {
    Window,    // an X window handed straight to glXMakeCurrent (GLX 1.0 style)
    GlxWindow, // glXCreateWindow
    Pixmap,    // glXCreatePixmap / glXCreateGLXPixmap
    Pbuffer,   // glXCreatePbuffer: a framebuffer with nothing to show it in
};

class DrawableRecord {
  public:
    // `visual` and `depth` describe the X drawable's pixels (for windows: its own visual).
    DrawableRecord(Display* display, GLXDrawable id, Drawable xDrawable, DrawableKind kind,
                   const Config* config, Visual* visual, int depth);

    // Brings the framebuffer to the X drawable's size; a new size gets a new, cleared framebuffer and
    // every bound context is pointed at it (GL keeps their viewports). False if X refuses the drawable.
    bool followSize();
    void makePbufferStorage(int width, int height);

    // Shows the framebuffer's front colour buffer in the X drawable (nothing for a pbuffer).
    void present();
    // glXSwapBuffers / eglSwapBuffers: the back's content goes to the front, which is then shown.
    void swapAndPresent();
    // glFlush / glFinish: single-buffered drawables show what was drawn; double-buffered ones show
    // their front when it was drawn into (glDrawBuffer(GL_FRONT)) since last shown.
    void presentAfterFlush();
    // Whether the framebuffer keeps its front colour buffer apart from the back; by default when the
    // config is double-buffered. EGL turns it off for pbuffers and single-buffered windows.
    void setSeparateFront(bool separate);

    void attach(context::Context& gl);
    void detach(context::Context& gl);
    bool isBound() const { return !boundContexts_.empty(); }

    int width() const { return framebuffer_ ? framebuffer_->width() : 0; }
    int height() const { return framebuffer_ ? framebuffer_->height() : 0; }
    context::Framebuffer* framebuffer() const { return framebuffer_.get(); }

    Display* const display;
    const GLXDrawable id;     // the handle the program passes to GLX
    const Drawable xDrawable; // the X resource behind it; None for a pbuffer
    const DrawableKind kind;
    const Config* const config;
    int swapInterval = 1;        // GLX_EXT_swap_control; recorded only, a software pipeline has no vblank
    bool destroyPending = false; // destroyed while bound: goes once the last context lets go
    unsigned long eventMask = 0; // glXSelectEvent; we never send GLX events

  private:
    void reallocate(int width, int height);

    Visual* visual_;
    int depth_;
    bool separateFront_;
    std::unique_ptr<context::Framebuffer> framebuffer_;
    std::unique_ptr<Presenter> presenter_;
    std::vector<context::Context*> boundContexts_;
};

} // namespace swgl::platform::glx
