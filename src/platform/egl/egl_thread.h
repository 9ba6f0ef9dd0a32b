#pragma once
// What EGL keeps per thread (EGL 1.5 section 3.1 and 3.7): the last error, the bound client API and
// the current context. eglReleaseThread puts it back to how a new thread starts.

#include "platform/egl/egl_headers.h"

namespace swgl::platform::egl {

struct Context;

struct ThreadState {
    EGLint lastError = EGL_SUCCESS;
    // EGL_OPENGL_ES_API would be the initial API, but OpenGL ES is not offered, so it is EGL_NONE
    // (EGL 1.5 section 3.7): eglCreateContext fails until eglBindAPI(EGL_OPENGL_API).
    EGLenum api = EGL_NONE;
    Context* context = nullptr;
};

ThreadState& threadState();

// Records the outcome of an entry point: every EGL call but eglGetError sets the last error.
inline void succeed() {
    threadState().lastError = EGL_SUCCESS;
}
template <typename Result> Result fail(EGLint error, Result result) {
    threadState().lastError = error;
    return result;
}
inline EGLBoolean fail(EGLint error) {
    return fail(error, EGLBoolean{EGL_FALSE});
}

} // namespace swgl::platform::egl
