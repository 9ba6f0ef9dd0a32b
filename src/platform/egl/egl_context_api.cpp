// EGL 1.5 contexts (section 3.7) and synchronisation (section 3.8): OpenGL compatibility contexts of
// versions 1.0 to 1.5, binding them to surfaces, and the current-binding queries.

#include "platform/egl/egl_attributes.h"
#include "platform/egl/egl_checks.h"

using namespace swgl::platform::egl;

namespace {

struct ContextRequest {
    EGLint major = 1, minor = 0; // EGL 1.5 section 3.7.1.1: OpenGL defaults to 1.0
};

// The GL the core implements; any compatibility version up to it is this context.
constexpr int kMaxMajor = 1, kMaxMinor = 5;

// EGL_CONTEXT_FLAGS_KHR bits: debug and forward-compatible change nothing before GL 3.0 and are
// accepted; robust access is not offered.
EGLint readFlags(EGLAttrib flags) {
    constexpr EGLAttrib kKnown = EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR |
                                 EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR |
                                 EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR;
    if (flags & ~kKnown) return EGL_BAD_ATTRIBUTE;
    return flags & EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR ? EGL_BAD_MATCH : EGL_SUCCESS;
}

EGLint readContextAttribute(EGLint name, EGLAttrib value, ContextRequest& request) {
    switch (name) {
    case EGL_CONTEXT_MAJOR_VERSION:
        request.major = static_cast<EGLint>(value);
        return EGL_SUCCESS;
    case EGL_CONTEXT_MINOR_VERSION:
        request.minor = static_cast<EGLint>(value);
        return EGL_SUCCESS;
    // Profiles exist from GL 3.2 on; below that the mask is ignored (EGL 1.5 section 3.7.1.1).
    case EGL_CONTEXT_OPENGL_PROFILE_MASK:
        return EGL_SUCCESS;
    case EGL_CONTEXT_FLAGS_KHR:
        return readFlags(value);
    case EGL_CONTEXT_OPENGL_DEBUG:
    case EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE:
        return EGL_SUCCESS;
    case EGL_CONTEXT_OPENGL_ROBUST_ACCESS:
        return value ? EGL_BAD_MATCH : EGL_SUCCESS;
    case EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY:
        return value == EGL_NO_RESET_NOTIFICATION ? EGL_SUCCESS : EGL_BAD_MATCH;
    default:
        return EGL_BAD_ATTRIBUTE;
    }
}

EGLint readContextRequest(const EGLint* attribList, ContextRequest& request) {
    for (const auto& [name, value] : readAttributes(attribList))
        if (EGLint error = readContextAttribute(name, value, request); error != EGL_SUCCESS) return error;
    const bool exists = request.major >= 1 && request.minor >= 0;
    const bool offered =
        request.major < kMaxMajor || (request.major == kMaxMajor && request.minor <= kMaxMinor);
    return exists && offered ? EGL_SUCCESS : EGL_BAD_MATCH;
}

// Draw and read surfaces must hold the buffers the context's config describes (section 3.7.3).
bool compatible(const Context& context, const Surface& surface) {
    return context.config.format.depthBits == surface.config.format.depthBits &&
           context.config.format.stencilBits == surface.config.format.stencilBits;
}

// eglMakeCurrent's checks (EGL 1.5 section 3.7.3), in the order the errors are listed there.
EGLint checkBinding(DisplayRecord& record, EGLSurface draw, EGLSurface read, EGLContext ctx,
                    Context** context, Surface** drawSurface, Surface** readSurface) {
    *context = record.findContext(ctx);
    if (!*context) return EGL_BAD_CONTEXT;
    // No EGL_KHR_surfaceless_context: a context needs surfaces.
    if (draw == EGL_NO_SURFACE || read == EGL_NO_SURFACE) return EGL_BAD_MATCH;
    *drawSurface = record.findSurface(draw);
    *readSurface = record.findSurface(read);
    if (!*drawSurface || !*readSurface) return EGL_BAD_SURFACE;
    if (!compatible(**context, **drawSurface) || !compatible(**context, **readSurface)) return EGL_BAD_MATCH;
    return EGL_SUCCESS;
}

} // namespace

extern "C" {

EGLContext eglCreateContext(EGLDisplay dpy, EGLConfig config, EGLContext shareContext,
                            const EGLint* attribList) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord* record = checkInitialized(dpy);
    if (!record) return EGL_NO_CONTEXT;
    if (threadState().api != EGL_OPENGL_API) return fail(EGL_BAD_MATCH, EGL_NO_CONTEXT);
    const Config* found = checkConfig(*record, config);
    if (!found) return EGL_NO_CONTEXT;
    // Objects are not shared between contexts; a valid share context is accepted, as GLX does.
    if (shareContext != EGL_NO_CONTEXT && !checkContext(*record, shareContext)) return EGL_NO_CONTEXT;
    ContextRequest request;
    if (EGLint error = readContextRequest(attribList, request); error != EGL_SUCCESS)
        return fail(error, EGL_NO_CONTEXT);
    return unlessOutOfMemory(EGL_NO_CONTEXT, [&]() -> EGLContext {
        record->contexts.push_back(std::make_unique<Context>(*record, *found, request.major, request.minor));
        succeed();
        return record->contexts.back().get();
    });
}

EGLBoolean eglDestroyContext(EGLDisplay dpy, EGLContext ctx) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord* record = checkInitialized(dpy);
    if (!record) return EGL_FALSE;
    Context* context = checkContext(*record, ctx);
    if (!context) return EGL_FALSE;
    if (context->current)
        context->destroyPending = true; // deleted when its thread lets it go (section 3.7.2)
    else
        record->deleteContext(context);
    succeed();
    return EGL_TRUE;
}

EGLBoolean eglMakeCurrent(EGLDisplay dpy, EGLSurface draw, EGLSurface read, EGLContext ctx) {
    Lock lock(Registry::instance().mutex);
    const bool releasing = ctx == EGL_NO_CONTEXT;
    if (releasing && (draw != EGL_NO_SURFACE || read != EGL_NO_SURFACE)) return fail(EGL_BAD_MATCH);
    // Releasing needs no initialised display (EGL 1.5 section 3.7.3); EGL_NO_DISPLAY is taken too,
    // as other implementations do, since programs release that way at exit.
    if (releasing && dpy == EGL_NO_DISPLAY) {
        releaseCurrent();
        succeed();
        return EGL_TRUE;
    }
    DisplayRecord* record = releasing ? checkDisplay(dpy) : checkInitialized(dpy);
    if (!record) return EGL_FALSE;
    Context* context = nullptr;
    Surface *drawSurface = nullptr, *readSurface = nullptr;
    if (!releasing)
        if (EGLint error = checkBinding(*record, draw, read, ctx, &context, &drawSurface, &readSurface);
            error != EGL_SUCCESS)
            return fail(error);
    const EGLint error = unlessOutOfMemory(EGLint{EGL_BAD_ALLOC},
                                           [&] { return makeCurrent(context, drawSurface, readSurface); });
    if (error != EGL_SUCCESS) return fail(error);
    succeed();
    return EGL_TRUE;
}

EGLContext eglGetCurrentContext(void) {
    succeed();
    return threadState().context;
}

EGLSurface eglGetCurrentSurface(EGLint readdraw) {
    if (readdraw != EGL_DRAW && readdraw != EGL_READ) return fail(EGL_BAD_PARAMETER, EGL_NO_SURFACE);
    succeed();
    Context* context = threadState().context;
    if (!context) return EGL_NO_SURFACE;
    return readdraw == EGL_DRAW ? context->draw : context->read;
}

EGLDisplay eglGetCurrentDisplay(void) {
    succeed();
    Context* context = threadState().context;
    return context ? &context->owner : EGL_NO_DISPLAY;
}

EGLBoolean eglQueryContext(EGLDisplay dpy, EGLContext ctx, EGLint attribute, EGLint* value) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord* record = checkInitialized(dpy);
    if (!record) return EGL_FALSE;
    Context* context = checkContext(*record, ctx);
    if (!context) return EGL_FALSE;
    EGLint result = 0;
    switch (attribute) {
    case EGL_CONFIG_ID:
        result = context->config.id;
        break;
    case EGL_CONTEXT_CLIENT_TYPE:
        result = EGL_OPENGL_API;
        break;
    case EGL_CONTEXT_CLIENT_VERSION:
        result = context->majorVersion;
        break;
    case EGL_RENDER_BUFFER:
        result = !context->draw                                                           ? EGL_NONE
                 : context->draw->type == EGL_WINDOW_BIT && context->draw->singleBuffered ? EGL_SINGLE_BUFFER
                                                                                          : EGL_BACK_BUFFER;
        break;
    default:
        return fail(EGL_BAD_ATTRIBUTE);
    }
    if (value) *value = result;
    succeed();
    return EGL_TRUE;
}

EGLBoolean eglWaitClient(void) {
    Lock lock(Registry::instance().mutex);
    // Rendering is done by the time a GL call returns; what is left is showing a single buffer.
    if (Context* context = threadState().context) context->flush(context->gl);
    succeed();
    return EGL_TRUE;
}

EGLBoolean eglWaitGL(void) {
    return eglWaitClient();
}

EGLBoolean eglWaitNative(EGLint engine) {
    Lock lock(Registry::instance().mutex);
    if (engine != EGL_CORE_NATIVE_ENGINE) return fail(EGL_BAD_PARAMETER);
    // X requests made so far reach the server before GL draws over them.
    if (Context* context = threadState().context) XSync(context->owner.x, False);
    succeed();
    return EGL_TRUE;
}

} // extern "C"
