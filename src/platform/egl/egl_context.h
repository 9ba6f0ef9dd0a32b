#pragma once
// An EGL context: one GL context plus the surfaces it is bound to. It is the platform hook of its GL
// context, so that glFlush/glFinish show a single-buffered window surface.

#include "context/context.h"
#include "platform/egl/egl_config.h"

namespace swgl::platform::egl {

struct DisplayRecord;
struct Surface;

struct Context : context::PlatformHooks {
    Context(DisplayRecord& owner, const Config& config, int major, int minor);
    void flush(context::Context& gl) override;

    DisplayRecord& owner;
    const Config& config;
    const int majorVersion, minorVersion; // as requested; the GL context is always the same
    context::Context gl;
    Surface* draw = nullptr; // bound while current
    Surface* read = nullptr;
    bool current = false;        // current to some thread; EGL forbids making it current to another
    bool destroyPending = false; // destroyed or terminated while current: deleted when released
};

// eglMakeCurrent's work once the handles are checked: binds `context` (nullptr: releases) with its
// surfaces to the calling thread. Returns the EGL error, EGL_SUCCESS when done.
EGLint makeCurrent(Context* context, Surface* draw, Surface* read);

// Lets the calling thread's context go (flushed, unbound, deleted if it was waiting for that).
void releaseCurrent();

} // namespace swgl::platform::egl
