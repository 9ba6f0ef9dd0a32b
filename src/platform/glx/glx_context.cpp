#include "platform/glx/glx_context.h"

#include "context/current.h"
#include "context/out_of_memory.h"
#include "platform/glx/registry.h"
#include "platform/glx/x_protocol.h"

#include <memory>

__GLXcontextRec::__GLXcontextRec(Display* display, const swgl::platform::glx::Config* config)
    : display(display), config(config) {
    gl.platform = this;
}

void __GLXcontextRec::flush(swgl::context::Context&) {
    // Rendering into a window's front must be visible after glFlush/glFinish; a back waits for a swap.
    if (draw) draw->presentAfterFlush();
}

namespace swgl::platform::glx {

namespace {

// The X window of a GLX 1.0 style glXMakeCurrent(window): a record made on first use, with the
// context's config and the window's own visual.
DrawableRecord* implicitWindow(Display* display, GLXDrawable id, const Config* config) {
    Registry& registry = Registry::instance();
    if (DrawableRecord* known = registry.findDrawable(display, id)) return known;
    XWindowAttributes attributes;
    if (!XGetWindowAttributes(display, id, &attributes)) return nullptr; // X reported BadWindow
    return &registry.addDrawable(std::make_unique<DrawableRecord>(
        display, id, id, DrawableKind::Window, config, attributes.visual, attributes.depth));
}

// Lets the calling thread's context go: shows single-buffered rendering (GLX flushes on release),
// unbinds its drawable and deletes what was waiting for this.
void releaseCurrent() {
    CurrentBinding& binding = currentBinding();
    GlxContext* previous = binding.context;
    binding = {};
    context::setCurrentContext(nullptr);
    if (!previous) return;
    Registry& registry = Registry::instance();
    previous->flush(previous->gl);
    if (DrawableRecord* drawable = previous->draw) {
        drawable->detach(previous->gl);
        previous->draw = nullptr;
        registry.releaseDrawable(*drawable);
    }
    previous->current = false;
    previous->drawId = previous->readId = None;
    if (previous->destroyPending) registry.deleteContext(previous);
}

} // namespace

CurrentBinding& currentBinding() {
    thread_local CurrentBinding binding;
    return binding;
}

GlxContext* createContext(Display* display, const Config* config) {
    GlxContext* created = nullptr; // NULL when refused memory (out_of_memory.h)
    context::completesWithinMemory(
        [&] { created = Registry::instance().addContext(std::make_unique<GlxContext>(display, config)); });
    return created;
}

void destroyContext(GlxContext* context) {
    if (context->current)
        context->destroyPending = true;
    else
        Registry::instance().deleteContext(context);
}

static bool bindContext(Display* display, GLXDrawable draw, GLXDrawable read, GlxContext* context) {
    Registry& registry = Registry::instance();
    if (!context) {
        if (draw != None || read != None) {
            sendXError(display, BadMatch, kGlxMakeContextCurrent, draw);
            return false;
        }
        releaseCurrent();
        return true;
    }
    if (!registry.isContext(context) || context->destroyPending ||
        (context->current && currentBinding().context != context) || draw == None) {
        sendXError(display, context->current ? BadAccess : BadMatch, kGlxMakeContextCurrent, draw);
        return false;
    }
    DrawableRecord* drawable = implicitWindow(display, draw, context->config);
    if (!drawable || !drawable->followSize()) return false;
    if (read != draw && read != None && !implicitWindow(display, read, context->config)) return false;

    releaseCurrent();
    drawable->attach(context->gl);
    context->draw = drawable;
    context->drawId = draw;
    context->readId = read;
    context->current = true;
    context::initializeViewportOnce(context->gl, drawable->width(), drawable->height());
    currentBinding() = {context, display, draw, read};
    context::setCurrentContext(&context->gl);
    return true;
}

// The drawable's records and framebuffer are made before the old binding is released, so when memory
// is refused (false, out_of_memory.h) the thread keeps the context it had.
bool makeCurrent(Display* display, GLXDrawable draw, GLXDrawable read, GlxContext* context) {
    bool made = false;
    context::completesWithinMemory([&] { made = bindContext(display, draw, read, context); });
    return made;
}

void swapBuffers(Display* display, GLXDrawable id) {
    DrawableRecord* drawable = Registry::instance().findDrawable(display, id);
    if (!drawable) return; // never bound: nothing rendered to show
    // A presenter or a resized framebuffer refused memory: this frame is not shown, the old one stays.
    context::completesWithinMemory([&] {
        drawable->swapAndPresent();
        drawable->followSize();
    });
}

} // namespace swgl::platform::glx
