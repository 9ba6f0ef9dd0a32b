// GLX 1.0-1.2 entry points (GLX 1.4 sections 3.2-3.5 as far as they are GLX 1.2): visuals, contexts,
// the current binding, strings and synchronisation. The drawables are in glx_drawables_api.cpp, the
// FBConfigs in glx_fbconfig_api.cpp.

#include "context/current.h"
#include "platform/glx/glx_strings.h"
#include "platform/glx/registry.h"
#include "platform/glx/x_protocol.h"

#include <GL/glx.h>

using namespace swgl::platform::glx;

namespace {

using Lock = std::lock_guard<std::recursive_mutex>;

// glXGetConfig's GLX 1.2 attributes that are not FBConfig attributes too.
bool visualOnlyAttribute(const Config&, int attribute, int* value) {
    switch (attribute) {
    case GLX_USE_GL:
        *value = True;
        return true;
    case GLX_RGBA:
        *value = True;
        return true;
    default:
        return false;
    }
}

XVisualInfo* visualInfoOf(Display* display, const Config& config) {
    XVisualInfo pattern{};
    pattern.visualid = config.visualId;
    pattern.screen = config.screen;
    int count = 0;
    return XGetVisualInfo(display, VisualIDMask | VisualScreenMask, &pattern, &count);
}

} // namespace

extern "C" {

XVisualInfo* glXChooseVisual(Display* dpy, int screen, int* attribList) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord& record = Registry::instance().display(dpy);
    if (screen < 0 || screen >= static_cast<int>(record.screens.size())) return nullptr;
    const Config* config = chooseVisualConfig(record.screens[screen], attribList);
    if (!config) return nullptr;
    // Later glXGetConfig / glXCreateContext calls on this visual mean the config chosen here.
    record.chosenVisuals[config->visualId] = config;
    return visualInfoOf(dpy, *config);
}

GLXContext glXCreateContext(Display* dpy, XVisualInfo* vis, GLXContext, Bool) {
    Lock lock(Registry::instance().mutex);
    const Config* config = Registry::instance().configForVisual(dpy, vis);
    if (!config) {
        sendXError(dpy, BadValue, kGlxCreateContext, vis ? vis->visualid : 0);
        return nullptr;
    }
    return createContext(dpy, config);
}

void glXDestroyContext(Display*, GLXContext ctx) {
    Lock lock(Registry::instance().mutex);
    if (ctx && Registry::instance().isContext(ctx)) destroyContext(ctx);
}

Bool glXMakeCurrent(Display* dpy, GLXDrawable drawable, GLXContext ctx) {
    Lock lock(Registry::instance().mutex);
    return makeCurrent(dpy, drawable, drawable, ctx) ? True : False;
}

Bool glXMakeContextCurrent(Display* dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx) {
    Lock lock(Registry::instance().mutex);
    return makeCurrent(dpy, draw, read, ctx) ? True : False;
}

Bool glXQueryExtension(Display* dpy, int* errorBase, int* eventBase) {
    // Always there: we render on the client side and need nothing from the server's GLX. Its error
    // and event bases are passed on where the server has the extension.
    int majorOpcode = 0, firstEvent = 0, firstError = 0;
    if (dpy) XQueryExtension(dpy, "GLX", &majorOpcode, &firstEvent, &firstError);
    if (errorBase) *errorBase = firstError;
    if (eventBase) *eventBase = firstEvent;
    return True;
}

Bool glXQueryVersion(Display*, int* major, int* minor) {
    if (major) *major = kGlxMajorVersion;
    if (minor) *minor = kGlxMinorVersion;
    return True;
}

Bool glXIsDirect(Display*, GLXContext ctx) {
    Lock lock(Registry::instance().mutex);
    return ctx && Registry::instance().isContext(ctx) ? True : False; // all rendering is in this process
}

int glXGetConfig(Display* dpy, XVisualInfo* visual, int attrib, int* value) {
    if (!dpy) return GLX_NO_EXTENSION;
    Lock lock(Registry::instance().mutex);
    const Config* config = Registry::instance().configForVisual(dpy, visual);
    if (!config) {
        if (attrib != GLX_USE_GL) return GLX_BAD_VISUAL;
        *value = False; // GLX 1.4 section 3.3.2: a visual without GL says so and nothing else
        return Success;
    }
    if (visualOnlyAttribute(*config, attrib, value) || configAttribute(*config, attrib, value))
        return Success;
    return GLX_BAD_ATTRIBUTE;
}

GLXContext glXGetCurrentContext() {
    return currentBinding().context;
}
GLXDrawable glXGetCurrentDrawable() {
    return currentBinding().draw;
}
GLXDrawable glXGetCurrentReadDrawable() {
    return currentBinding().read;
}
Display* glXGetCurrentDisplay() {
    return currentBinding().display;
}

void glXWaitGL() {
    // Rendering is finished when a GL call returns; only single-buffered results are still to show.
    Lock lock(Registry::instance().mutex);
    if (GlxContext* context = currentBinding().context) context->flush(context->gl);
}

void glXWaitX() {
    if (Display* display = currentBinding().display) XSync(display, False);
}

const char* glXQueryExtensionsString(Display*, int) {
    return kGlxExtensions;
}

const char* glXGetClientString(Display*, int name) {
    switch (name) {
    case GLX_VENDOR:
        return kGlxVendor;
    case GLX_VERSION:
        return kGlxVersion;
    case GLX_EXTENSIONS:
        return kGlxExtensions;
    default:
        return nullptr;
    }
}

const char* glXQueryServerString(Display* dpy, int, int name) {
    return glXGetClientString(dpy, name);
}

int glXQueryContext(Display*, GLXContext ctx, int attribute, int* value) {
    Lock lock(Registry::instance().mutex);
    if (!ctx || !Registry::instance().isContext(ctx)) return GLX_BAD_CONTEXT;
    switch (attribute) {
    case GLX_FBCONFIG_ID:
        *value = ctx->config->id;
        return Success;
    case GLX_RENDER_TYPE:
        *value = GLX_RGBA_TYPE;
        return Success;
    case GLX_SCREEN:
        *value = ctx->config->screen;
        return Success;
    default:
        return GLX_BAD_ATTRIBUTE;
    }
}

} // extern "C"
