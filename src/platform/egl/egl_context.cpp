#include "platform/egl/egl_context.h"

#include "context/current.h"
#include "platform/egl/egl_display.h"
#include "platform/egl/egl_thread.h"

namespace swgl::platform::egl {

namespace {

// A surface is bound to at most one context at a time (EGL_BAD_ACCESS otherwise).
bool boundElsewhere(const Surface* surface, const Context* context) {
    return surface->boundTo && surface->boundTo != context;
}

void unbindSurface(Surface* surface, Context& context) {
    if (!surface) return;
    surface->drawable.detach(context.gl);
    surface->boundTo = nullptr;
    if (surface->destroyPending) surface->owner.deleteSurface(surface);
}

} // namespace

ThreadState& threadState() {
    thread_local ThreadState state;
    return state;
}

Context::Context(DisplayRecord& owner, const Config& config, int major, int minor)
    : owner(owner), config(config), majorVersion(major), minorVersion(minor) {
    gl.platform = this;
}

void Context::flush(context::Context&) {
    if (!draw) return;
    if (draw->singleBuffered)
        draw->drawable.present();
    else
        draw->drawable.presentAfterFlush(); // shows drawing into a back-buffered window's front
}

void releaseCurrent() {
    ThreadState& state = threadState();
    Context* previous = state.context;
    state.context = nullptr;
    context::setCurrentContext(nullptr);
    if (!previous) return;
    previous->flush(previous->gl); // EGL 1.5 section 3.7.3: the old context is flushed
    Surface* draw = previous->draw;
    Surface* read = previous->read;
    previous->draw = previous->read = nullptr;
    previous->current = false;
    unbindSurface(draw, *previous);
    if (read != draw) unbindSurface(read, *previous);
    if (previous->destroyPending) previous->owner.deleteContext(previous);
}

EGLint makeCurrent(Context* context, Surface* draw, Surface* read) {
    ThreadState& state = threadState();
    if (!context) {
        releaseCurrent();
        return EGL_SUCCESS;
    }
    if (context->current && state.context != context) return EGL_BAD_ACCESS;
    if (boundElsewhere(draw, context) || boundElsewhere(read, context)) return EGL_BAD_ACCESS;
    if (!draw->drawable.followSize()) return EGL_BAD_NATIVE_WINDOW;
    if (read != draw && !read->drawable.followSize()) return EGL_BAD_NATIVE_WINDOW;

    if (state.context == context && context->draw == draw && context->read == read) return EGL_SUCCESS;
    releaseCurrent();
    // Reads come from the draw surface: the GL core has one framebuffer per context. The read
    // surface is still marked bound so that it cannot go to another thread meanwhile.
    draw->drawable.attach(context->gl);
    draw->boundTo = read->boundTo = context;
    context->draw = draw;
    context->read = read;
    context->current = true;
    context::initializeViewportOnce(context->gl, draw->drawable.width(), draw->drawable.height());
    state.context = context;
    context::setCurrentContext(&context->gl);
    return EGL_SUCCESS;
}

} // namespace swgl::platform::egl
