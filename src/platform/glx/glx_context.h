#pragma once
// A GLX context: one GL context plus what GLX binds it to. It is the platform hook of its GL context,
// so that glFlush/glFinish show a single-buffered drawable (double-buffered ones wait for a swap).

#include "context/context.h"
#include "platform/glx/fb_config.h"

#include <GL/glx.h>

namespace swgl::platform::glx {
class DrawableRecord;
}

// The handle type glx.h declares opaquely; GLXContext points at one of these.
struct __GLXcontextRec : swgl::context::PlatformHooks {
    __GLXcontextRec(Display* display, const swgl::platform::glx::Config* config);
    void flush(swgl::context::Context& ctx) override;

    Display* const display;
    const swgl::platform::glx::Config* const config;
    swgl::context::Context gl;
    swgl::platform::glx::DrawableRecord* draw = nullptr; // bound while current
    GLXDrawable drawId = None, readId = None;
    bool current = false;        // current to some thread; GLX forbids making it current to another
    bool destroyPending = false; // glXDestroyContext while current: deleted when released
};

namespace swgl::platform::glx {

using GlxContext = __GLXcontextRec;

// What the calling thread has current (GLX 1.4 section 3.3.7): the context and the handles it was
// made current with, as glXGetCurrent* return them.
struct CurrentBinding {
    GlxContext* context = nullptr;
    Display* display = nullptr;
    GLXDrawable draw = None, read = None;
};
CurrentBinding& currentBinding();

// A new context on `config` (the registry owns it). Display lists and textures are not shared: the
// share list argument of the glXCreate*Context calls is accepted and ignored.
GlxContext* createContext(Display* display, const Config* config);

// glXDestroyContext's work: now, or when the thread that has it current lets it go.
void destroyContext(GlxContext* context);

// glXMakeContextCurrent's work; the caller holds the registry mutex. False (with an X error where GLX
// has one) when the context or a drawable cannot be bound.
bool makeCurrent(Display* display, GLXDrawable draw, GLXDrawable read, GlxContext* context);

// glXSwapBuffers's work: shows the drawable, then lets it follow a new window size.
void swapBuffers(Display* display, GLXDrawable drawable);

} // namespace swgl::platform::glx
