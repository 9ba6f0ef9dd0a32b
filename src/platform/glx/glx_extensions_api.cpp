// The GLX extensions we advertise (glx_strings.h): context creation with attributes, the swap
// controls (accepted and recorded only: a software pipeline has no vertical blank to wait for) and
// GLX_SGI_make_current_read; plus the glXGetCurrentDisplayEXT / glXQueryContextInfoEXT conveniences.

#define GLX_GLXEXT_PROTOTYPES
#include "platform/glx/registry.h"
#include "platform/glx/x_protocol.h"

#include <GL/glx.h>

using namespace swgl::platform::glx;

namespace {

using Lock = std::lock_guard<std::recursive_mutex>;

struct ContextRequest {
    int major = 1, minor = 0;
    int flags = 0;
    int profileMask = GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB;
    int renderType = GLX_RGBA_TYPE;
    bool knownAttributes = true;
};

ContextRequest parseContextAttributes(const int* attribList) {
    ContextRequest request;
    for (const int* attrib = attribList; attrib && attrib[0] != None; attrib += 2) {
        switch (attrib[0]) {
        case GLX_CONTEXT_MAJOR_VERSION_ARB:
            request.major = attrib[1];
            break;
        case GLX_CONTEXT_MINOR_VERSION_ARB:
            request.minor = attrib[1];
            break;
        case GLX_CONTEXT_FLAGS_ARB:
            request.flags = attrib[1];
            break;
        case GLX_CONTEXT_PROFILE_MASK_ARB:
            request.profileMask = attrib[1];
            break;
        case GLX_RENDER_TYPE:
            request.renderType = attrib[1];
            break;
        default:
            request.knownAttributes = false;
            break;
        }
    }
    return request;
}

// What we can give: GL 1.0-1.5, compatibility. GLX_ARB_create_context_profile ignores the profile
// mask below 3.2; the debug flag is allowed (no debug output is a valid debug context); forward
// compatibility only means something from 3.0.
bool isSatisfiable(const ContextRequest& request) {
    const bool versionOk = request.major == 1 && request.minor >= 0 && request.minor <= 5;
    const bool flagsOk = (request.flags & ~GLX_CONTEXT_DEBUG_BIT_ARB) == 0;
    const bool desktop = (request.profileMask & GLX_CONTEXT_ES_PROFILE_BIT_EXT) == 0;
    return versionOk && flagsOk && desktop && request.renderType == GLX_RGBA_TYPE;
}

int setCurrentSwapInterval(int interval) {
    Lock lock(Registry::instance().mutex);
    GlxContext* context = currentBinding().context;
    if (!context || !context->draw) return GLX_BAD_CONTEXT;
    context->draw->swapInterval = interval;
    return 0;
}

} // namespace

extern "C" {

GLXContext glXCreateContextAttribsARB(Display* dpy, GLXFBConfig config, GLXContext, Bool,
                                      const int* attribList) {
    Lock lock(Registry::instance().mutex);
    const Config* checked = Registry::instance().findConfig(dpy, config);
    const ContextRequest request = parseContextAttributes(attribList);
    if (!request.knownAttributes) {
        sendXError(dpy, BadValue, kGlxCreateContextAttribsArb, 0);
        return nullptr;
    }
    if (!checked || !isSatisfiable(request)) {
        sendXError(dpy, BadMatch, kGlxCreateContextAttribsArb, 0);
        return nullptr;
    }
    return createContext(dpy, checked);
}

void glXSwapIntervalEXT(Display* dpy, GLXDrawable drawable, int interval) {
    Lock lock(Registry::instance().mutex);
    if (interval < 0) {
        sendXError(dpy, BadValue, 0, drawable);
        return;
    }
    if (DrawableRecord* record = Registry::instance().findDrawable(dpy, drawable))
        record->swapInterval = interval;
}

int glXSwapIntervalMESA(unsigned int interval) {
    return setCurrentSwapInterval(static_cast<int>(interval));
}

int glXGetSwapIntervalMESA() {
    Lock lock(Registry::instance().mutex);
    GlxContext* context = currentBinding().context;
    return context && context->draw ? context->draw->swapInterval : 0;
}

int glXSwapIntervalSGI(int interval) {
    if (interval <= 0) return GLX_BAD_VALUE; // GLX_SGI_swap_control cannot turn the swap interval off
    return setCurrentSwapInterval(interval);
}

Bool glXMakeCurrentReadSGI(Display* dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx) {
    return glXMakeContextCurrent(dpy, draw, read, ctx);
}

GLXDrawable glXGetCurrentReadDrawableSGI() {
    return glXGetCurrentReadDrawable();
}

Display* glXGetCurrentDisplayEXT() {
    return glXGetCurrentDisplay();
}

int glXQueryContextInfoEXT(Display* dpy, GLXContext context, int attribute, int* value) {
    return glXQueryContext(dpy, context, attribute, value);
}

} // extern "C"
