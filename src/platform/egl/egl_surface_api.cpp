// EGL 1.5 surfaces (sections 3.5 and 3.10): X windows and pbuffers, their attributes, and showing
// them. Pixmap surfaces are not offered (no config has EGL_PIXMAP_BIT; see egl_unsupported.cpp).

#include "platform/egl/egl_attributes.h"
#include "platform/egl/egl_checks.h"
#include "platform/egl/x_window.h"

#include <algorithm>

using namespace swgl::platform::egl;

namespace {

// Attributes both surface kinds accept. Colour spaces other than linear and OpenVG formats other
// than the defaults cannot be honoured: EGL_BAD_MATCH. Returns EGL_SUCCESS or the error.
EGLint commonSurfaceAttribute(EGLint name, EGLAttrib value) {
    switch (name) {
    case EGL_GL_COLORSPACE:
        return value == EGL_GL_COLORSPACE_LINEAR ? EGL_SUCCESS : EGL_BAD_MATCH;
    case EGL_VG_COLORSPACE:
        return value == EGL_VG_COLORSPACE_sRGB ? EGL_SUCCESS : EGL_BAD_MATCH;
    case EGL_VG_ALPHA_FORMAT:
        return value == EGL_VG_ALPHA_FORMAT_NONPRE ? EGL_SUCCESS : EGL_BAD_MATCH;
    default:
        return EGL_BAD_ATTRIBUTE;
    }
}

EGLint readWindowAttributes(const AttributeList& attributes, Surface& surface) {
    for (const auto& [name, value] : attributes) {
        if (name != EGL_RENDER_BUFFER) {
            if (EGLint error = commonSurfaceAttribute(name, value); error != EGL_SUCCESS) return error;
            continue;
        }
        if (value != EGL_BACK_BUFFER && value != EGL_SINGLE_BUFFER) return EGL_BAD_ATTRIBUTE;
        surface.singleBuffered = value == EGL_SINGLE_BUFFER;
    }
    return EGL_SUCCESS;
}

bool windowHasSurface(const DisplayRecord& record, Window window) {
    return std::any_of(record.surfaces.begin(), record.surfaces.end(), [window](const auto& surface) {
        return surface->type == EGL_WINDOW_BIT && !surface->destroyPending &&
               surface->drawable.xDrawable == window;
    });
}

// The window's own visual shows the pixels (as GLX does for a window): the config's visual is only
// the one we suggest. Any 24/32-bit TrueColor window can be shown.
EGLSurface createWindowSurface(EGLDisplay dpy, EGLConfig config, Window window,
                               const AttributeList& attributes) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord* record = checkInitialized(dpy);
    if (!record) return EGL_NO_SURFACE;
    const Config* found = checkConfig(*record, config);
    if (!found) return EGL_NO_SURFACE;
    XWindowAttributes windowInfo;
    if (!windowAttributes(record->x, window, &windowInfo)) return fail(EGL_BAD_NATIVE_WINDOW, EGL_NO_SURFACE);
    if (windowInfo.visual->c_class != TrueColor || windowInfo.depth < 24)
        return fail(EGL_BAD_MATCH, EGL_NO_SURFACE);
    if (windowHasSurface(*record, window)) return fail(EGL_BAD_ALLOC, EGL_NO_SURFACE);
    auto surface = std::make_unique<Surface>(*record, record->x, *found, EGL_WINDOW_BIT, window,
                                             windowInfo.visual, windowInfo.depth);
    if (EGLint error = readWindowAttributes(attributes, *surface); error != EGL_SUCCESS)
        return fail(error, EGL_NO_SURFACE);
    surface->drawable.setSeparateFront(!surface->singleBuffered);
    if (!surface->drawable.followSize()) return fail(EGL_BAD_NATIVE_WINDOW, EGL_NO_SURFACE);
    record->surfaces.push_back(std::move(surface));
    succeed();
    return record->surfaces.back().get();
}

struct PbufferRequest {
    EGLint width = 0, height = 0;
    bool largest = false;
};

EGLint readPbufferAttribute(EGLint name, EGLAttrib value, PbufferRequest& request) {
    switch (name) {
    case EGL_WIDTH:
        request.width = static_cast<EGLint>(value);
        return value < 0 ? EGL_BAD_PARAMETER : EGL_SUCCESS;
    case EGL_HEIGHT:
        request.height = static_cast<EGLint>(value);
        return value < 0 ? EGL_BAD_PARAMETER : EGL_SUCCESS;
    case EGL_LARGEST_PBUFFER:
        request.largest = value != EGL_FALSE;
        return EGL_SUCCESS;
    // No config binds to textures (EGL_BIND_TO_TEXTURE_RGB[A] false): only "no texture" fits.
    case EGL_TEXTURE_FORMAT:
    case EGL_TEXTURE_TARGET:
        return value == EGL_NO_TEXTURE ? EGL_SUCCESS : EGL_BAD_MATCH;
    case EGL_MIPMAP_TEXTURE:
        return EGL_SUCCESS;
    default:
        return commonSurfaceAttribute(name, value);
    }
}

// Fits the request into kMaxPbufferSide (EGL_LARGEST_PBUFFER) or refuses it with EGL_BAD_ALLOC.
EGLint fitPbuffer(PbufferRequest& request) {
    const bool tooLarge = request.width > kMaxPbufferSide || request.height > kMaxPbufferSide;
    if (tooLarge && !request.largest) return EGL_BAD_ALLOC;
    request.width = std::min(request.width, kMaxPbufferSide);
    request.height = std::min(request.height, kMaxPbufferSide);
    return EGL_SUCCESS;
}

// EGL_WIDTH / EGL_HEIGHT of a window follow the X window at once (EGL 1.5 section 3.5.6); the
// framebuffer itself follows at the next eglMakeCurrent or eglSwapBuffers.
bool surfaceSize(const Surface& surface, EGLint* width, EGLint* height) {
    if (surface.type == EGL_PBUFFER_BIT) {
        *width = surface.drawable.width();
        *height = surface.drawable.height();
        return true;
    }
    Window root;
    int x, y;
    unsigned int w, h, border, depth;
    if (!XGetGeometry(surface.drawable.display, surface.drawable.xDrawable, &root, &x, &y, &w, &h, &border,
                      &depth))
        return false;
    *width = static_cast<EGLint>(w);
    *height = static_cast<EGLint>(h);
    return true;
}

bool surfaceAttribute(const Surface& surface, EGLint attribute, EGLint* value) {
    EGLint width = 0, height = 0;
    switch (attribute) {
    case EGL_WIDTH:
    case EGL_HEIGHT:
        if (!surfaceSize(surface, &width, &height)) return false;
        *value = attribute == EGL_WIDTH ? width : height;
        return true;
    case EGL_CONFIG_ID:
        *value = surface.config.id;
        return true;
    case EGL_RENDER_BUFFER:
        *value = surface.singleBuffered ? EGL_SINGLE_BUFFER : EGL_BACK_BUFFER;
        return true;
    case EGL_SWAP_BEHAVIOR:
        *value = surface.swapBehavior;
        return true;
    case EGL_MULTISAMPLE_RESOLVE:
        *value = EGL_MULTISAMPLE_RESOLVE_DEFAULT;
        return true;
    case EGL_HORIZONTAL_RESOLUTION:
    case EGL_VERTICAL_RESOLUTION:
    case EGL_PIXEL_ASPECT_RATIO:
        *value = EGL_UNKNOWN;
        return true;
    case EGL_LARGEST_PBUFFER:
        if (surface.type == EGL_PBUFFER_BIT) *value = surface.largestPbuffer; // else left unchanged
        return true;
    case EGL_TEXTURE_FORMAT:
    case EGL_TEXTURE_TARGET:
        *value = EGL_NO_TEXTURE;
        return true;
    case EGL_MIPMAP_TEXTURE:
        *value = EGL_FALSE;
        return true;
    case EGL_MIPMAP_LEVEL:
        *value = 0;
        return true;
    case EGL_GL_COLORSPACE:
        *value = EGL_GL_COLORSPACE_LINEAR;
        return true;
    case EGL_VG_ALPHA_FORMAT:
        *value = EGL_VG_ALPHA_FORMAT_NONPRE;
        return true;
    case EGL_VG_COLORSPACE:
        *value = EGL_VG_COLORSPACE_sRGB;
        return true;
    default:
        return false;
    }
}

Surface* currentDrawSurface() {
    Context* context = threadState().context;
    return context ? context->draw : nullptr;
}

} // namespace

extern "C" {

EGLSurface eglCreateWindowSurface(EGLDisplay dpy, EGLConfig config, EGLNativeWindowType win,
                                  const EGLint* attribList) {
    return unlessOutOfMemory(EGL_NO_SURFACE, [&] {
        return createWindowSurface(dpy, config, static_cast<Window>(win), readAttributes(attribList));
    });
}

// EGL_PLATFORM_X11: the native window is a pointer to the Window (EGL_KHR_platform_x11).
EGLSurface eglCreatePlatformWindowSurface(EGLDisplay dpy, EGLConfig config, void* nativeWindow,
                                          const EGLAttrib* attribList) {
    if (!nativeWindow) return fail(EGL_BAD_NATIVE_WINDOW, EGL_NO_SURFACE);
    return unlessOutOfMemory(EGL_NO_SURFACE, [&] {
        return createWindowSurface(dpy, config, *static_cast<Window*>(nativeWindow),
                                   readAttributes(attribList));
    });
}

EGLSurface eglCreatePlatformWindowSurfaceEXT(EGLDisplay dpy, EGLConfig config, void* nativeWindow,
                                             const EGLint* attribList) {
    if (!nativeWindow) return fail(EGL_BAD_NATIVE_WINDOW, EGL_NO_SURFACE);
    return unlessOutOfMemory(EGL_NO_SURFACE, [&] {
        return createWindowSurface(dpy, config, *static_cast<Window*>(nativeWindow),
                                   readAttributes(attribList));
    });
}

EGLSurface eglCreatePbufferSurface(EGLDisplay dpy, EGLConfig config, const EGLint* attribList) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord* record = checkInitialized(dpy);
    if (!record) return EGL_NO_SURFACE;
    const Config* found = checkConfig(*record, config);
    if (!found) return EGL_NO_SURFACE;
    PbufferRequest request;
    for (const auto& [name, value] : readAttributes(attribList))
        if (EGLint error = readPbufferAttribute(name, value, request); error != EGL_SUCCESS)
            return fail(error, EGL_NO_SURFACE);
    if (EGLint error = fitPbuffer(request); error != EGL_SUCCESS) return fail(error, EGL_NO_SURFACE);
    return unlessOutOfMemory(EGL_NO_SURFACE, [&]() -> EGLSurface {
        auto surface = std::make_unique<Surface>(*record, record->x, *found, EGL_PBUFFER_BIT, None,
                                                 found->format.visual, found->format.visualDepth);
        surface->largestPbuffer = request.largest;
        surface->drawable.makePbufferStorage(request.width, request.height);
        record->surfaces.push_back(std::move(surface));
        succeed();
        return record->surfaces.back().get();
    });
}

EGLBoolean eglDestroySurface(EGLDisplay dpy, EGLSurface surface) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord* record = checkInitialized(dpy);
    if (!record) return EGL_FALSE;
    Surface* found = checkSurface(*record, surface);
    if (!found) return EGL_FALSE;
    // A surface current to some thread stays until that thread lets it go (EGL 1.5 section 3.5.5).
    if (found->boundTo)
        found->destroyPending = true;
    else
        record->deleteSurface(found);
    succeed();
    return EGL_TRUE;
}

EGLBoolean eglQuerySurface(EGLDisplay dpy, EGLSurface surface, EGLint attribute, EGLint* value) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord* record = checkInitialized(dpy);
    if (!record) return EGL_FALSE;
    Surface* found = checkSurface(*record, surface);
    if (!found) return EGL_FALSE;
    EGLint result = 0;
    if (value) result = *value;
    if (!surfaceAttribute(*found, attribute, &result)) return fail(EGL_BAD_ATTRIBUTE);
    if (value) *value = result;
    succeed();
    return EGL_TRUE;
}

EGLBoolean eglSurfaceAttrib(EGLDisplay dpy, EGLSurface surface, EGLint attribute, EGLint value) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord* record = checkInitialized(dpy);
    if (!record) return EGL_FALSE;
    Surface* found = checkSurface(*record, surface);
    if (!found) return EGL_FALSE;
    switch (attribute) {
    case EGL_MIPMAP_LEVEL:
        break; // no texture binding: the level is never used
    case EGL_MULTISAMPLE_RESOLVE:
        if (value != EGL_MULTISAMPLE_RESOLVE_DEFAULT) return fail(EGL_BAD_MATCH);
        break;
    case EGL_SWAP_BEHAVIOR:
        // Preserving needs EGL_SWAP_BEHAVIOR_PRESERVED_BIT, which no config has: a new window size
        // brings a new framebuffer.
        if (value != EGL_BUFFER_DESTROYED)
            return fail(value == EGL_BUFFER_PRESERVED ? EGL_BAD_MATCH : EGL_BAD_PARAMETER);
        found->swapBehavior = value;
        break;
    default:
        return fail(EGL_BAD_ATTRIBUTE);
    }
    succeed();
    return EGL_TRUE;
}

EGLBoolean eglSwapBuffers(EGLDisplay dpy, EGLSurface surface) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord* record = checkInitialized(dpy);
    if (!record) return EGL_FALSE;
    Surface* found = checkSurface(*record, surface);
    if (!found) return EGL_FALSE;
    if (found != currentDrawSurface()) return fail(EGL_BAD_SURFACE); // EGL 1.5 section 3.10.1
    // Pbuffers and single-buffered windows have no back buffer: nothing to do (section 3.10.1.1).
    if (found->type == EGL_WINDOW_BIT && !found->singleBuffered) {
        const EGLBoolean shown = unlessOutOfMemory(EGLBoolean{EGL_FALSE}, [&] {
            found->drawable.swapAndPresent();
            return found->drawable.followSize() ? EGLBoolean{EGL_TRUE} : fail(EGL_BAD_NATIVE_WINDOW);
        });
        if (!shown) return EGL_FALSE;
    }
    succeed();
    return EGL_TRUE;
}

EGLBoolean eglSwapInterval(EGLDisplay dpy, EGLint interval) {
    Lock lock(Registry::instance().mutex);
    if (!checkInitialized(dpy)) return EGL_FALSE;
    if (!threadState().context) return fail(EGL_BAD_CONTEXT);
    Surface* draw = currentDrawSurface();
    if (!draw) return fail(EGL_BAD_SURFACE);
    // Clamped to the config's [EGL_MIN_SWAP_INTERVAL, EGL_MAX_SWAP_INTERVAL]; recorded only.
    draw->drawable.swapInterval = std::clamp(interval, 0, 1);
    succeed();
    return EGL_TRUE;
}

} // extern "C"
