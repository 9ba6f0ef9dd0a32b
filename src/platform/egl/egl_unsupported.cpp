// The EGL 1.5 entry points we export without offering what they do, so that programs linked with
// -z now load. Each checks its display like a real implementation and then fails with the error EGL
// gives for what is missing: no config has EGL_PIXMAP_BIT or binds to textures, no client buffer
// type or image target is supported, and no sync object can exist.

#include "platform/egl/egl_checks.h"

using namespace swgl::platform::egl;

namespace {

// The display check, then `error`.
template <typename Result> Result refuse(EGLDisplay dpy, EGLint error, Result result) {
    Lock lock(Registry::instance().mutex);
    if (!checkInitialized(dpy)) return result;
    return fail(error, result);
}

} // namespace

extern "C" {

EGLSurface eglCreatePixmapSurface(EGLDisplay dpy, EGLConfig, EGLNativePixmapType, const EGLint*) {
    return refuse(dpy, EGL_BAD_MATCH, EGL_NO_SURFACE);
}

EGLSurface eglCreatePlatformPixmapSurface(EGLDisplay dpy, EGLConfig, void*, const EGLAttrib*) {
    return refuse(dpy, EGL_BAD_MATCH, EGL_NO_SURFACE);
}

EGLSurface eglCreatePlatformPixmapSurfaceEXT(EGLDisplay dpy, EGLConfig, void*, const EGLint*) {
    return refuse(dpy, EGL_BAD_MATCH, EGL_NO_SURFACE);
}

EGLBoolean eglCopyBuffers(EGLDisplay dpy, EGLSurface, EGLNativePixmapType) {
    return refuse(dpy, EGL_BAD_NATIVE_PIXMAP, EGLBoolean{EGL_FALSE});
}

EGLBoolean eglBindTexImage(EGLDisplay dpy, EGLSurface, EGLint) {
    return refuse(dpy, EGL_BAD_MATCH, EGLBoolean{EGL_FALSE});
}

EGLBoolean eglReleaseTexImage(EGLDisplay dpy, EGLSurface, EGLint) {
    return refuse(dpy, EGL_BAD_MATCH, EGLBoolean{EGL_FALSE});
}

EGLSurface eglCreatePbufferFromClientBuffer(EGLDisplay dpy, EGLenum, EGLClientBuffer, EGLConfig,
                                            const EGLint*) {
    return refuse(dpy, EGL_BAD_PARAMETER, EGL_NO_SURFACE);
}

EGLSync eglCreateSync(EGLDisplay dpy, EGLenum, const EGLAttrib*) {
    return refuse(dpy, EGL_BAD_PARAMETER, EGL_NO_SYNC);
}

EGLBoolean eglDestroySync(EGLDisplay dpy, EGLSync) {
    return refuse(dpy, EGL_BAD_PARAMETER, EGLBoolean{EGL_FALSE});
}

EGLint eglClientWaitSync(EGLDisplay dpy, EGLSync, EGLint, EGLTime) {
    return refuse(dpy, EGL_BAD_PARAMETER, EGLint{EGL_FALSE});
}

EGLBoolean eglGetSyncAttrib(EGLDisplay dpy, EGLSync, EGLint, EGLAttrib*) {
    return refuse(dpy, EGL_BAD_PARAMETER, EGLBoolean{EGL_FALSE});
}

EGLBoolean eglWaitSync(EGLDisplay dpy, EGLSync, EGLint) {
    return refuse(dpy, EGL_BAD_PARAMETER, EGLBoolean{EGL_FALSE});
}

EGLImage eglCreateImage(EGLDisplay dpy, EGLContext, EGLenum, EGLClientBuffer, const EGLAttrib*) {
    return refuse(dpy, EGL_BAD_PARAMETER, EGL_NO_IMAGE);
}

EGLBoolean eglDestroyImage(EGLDisplay dpy, EGLImage) {
    return refuse(dpy, EGL_BAD_PARAMETER, EGLBoolean{EGL_FALSE});
}

} // extern "C"
