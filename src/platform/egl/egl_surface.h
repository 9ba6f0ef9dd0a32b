#pragma once
// An EGL surface: a GLX drawable record (framebuffer, size following, presenter) plus what EGL adds.
// Window surfaces are back-buffered (EGL_BACK_BUFFER: shown at eglSwapBuffers) unless created with
// EGL_RENDER_BUFFER EGL_SINGLE_BUFFER (shown at every flush); pbuffers are never shown. Back-buffered
// windows keep a front colour buffer apart (glDrawBuffer(GL_FRONT)); pbuffers and single-buffered
// windows have one colour buffer, which GL_FRONT and GL_BACK both name.

#include "platform/egl/egl_config.h"
#include "platform/glx/drawable_record.h"

namespace swgl::platform::egl {

struct DisplayRecord;
struct Context;

struct Surface {
    Surface(DisplayRecord& owner, Display* x, const Config& config, EGLint type, Window window,
            Visual* visual, int depth)
        : owner(owner), config(config), type(type),
          drawable(x, window, window,
                   type == EGL_PBUFFER_BIT ? glx::DrawableKind::Pbuffer : glx::DrawableKind::GlxWindow,
                   &config.format, visual, depth) {
        if (type == EGL_PBUFFER_BIT) drawable.setSeparateFront(false);
    }

    DisplayRecord& owner;
    const Config& config;
    const EGLint type; // EGL_WINDOW_BIT or EGL_PBUFFER_BIT
    glx::DrawableRecord drawable;
    bool singleBuffered = false; // EGL_RENDER_BUFFER EGL_SINGLE_BUFFER (windows only)
    bool largestPbuffer = false; // EGL_LARGEST_PBUFFER as asked
    EGLint swapBehavior = EGL_BUFFER_DESTROYED;
    Context* boundTo = nullptr;  // the context it is current with, as draw or read surface
    bool destroyPending = false; // destroyed or terminated while current: goes once released
};

} // namespace swgl::platform::egl
