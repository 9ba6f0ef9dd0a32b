// eglGetProcAddress (EGL 1.5 section 3.10; EGL_KHR_get_all_proc_addresses): GL commands we implement
// and our working EGL functions. A GL stub (a later GL version, an extension we lack) and an EGL
// function that only fails (egl_unsupported.cpp) give NULL, so that a program learns the truth.

#include "api/proc_table.h"

#include "platform/egl/egl_headers.h"

#include <cstring>

namespace {

using Address = __eglMustCastToProperFunctionPointerType;

struct EglFunction {
    const char* name;
    Address address;
};

template <typename Function> Address entry(Function* function) {
    return reinterpret_cast<Address>(function);
}

const EglFunction kEglFunctions[] = {
    {"eglBindAPI", entry(eglBindAPI)},
    {"eglChooseConfig", entry(eglChooseConfig)},
    {"eglCreateContext", entry(eglCreateContext)},
    {"eglCreatePbufferSurface", entry(eglCreatePbufferSurface)},
    {"eglCreatePlatformWindowSurface", entry(eglCreatePlatformWindowSurface)},
    {"eglCreatePlatformWindowSurfaceEXT", entry(eglCreatePlatformWindowSurfaceEXT)},
    {"eglCreateWindowSurface", entry(eglCreateWindowSurface)},
    {"eglDestroyContext", entry(eglDestroyContext)},
    {"eglDestroySurface", entry(eglDestroySurface)},
    {"eglGetConfigAttrib", entry(eglGetConfigAttrib)},
    {"eglGetConfigs", entry(eglGetConfigs)},
    {"eglGetCurrentContext", entry(eglGetCurrentContext)},
    {"eglGetCurrentDisplay", entry(eglGetCurrentDisplay)},
    {"eglGetCurrentSurface", entry(eglGetCurrentSurface)},
    {"eglGetDisplay", entry(eglGetDisplay)},
    {"eglGetError", entry(eglGetError)},
    {"eglGetPlatformDisplay", entry(eglGetPlatformDisplay)},
    {"eglGetPlatformDisplayEXT", entry(eglGetPlatformDisplayEXT)},
    {"eglGetProcAddress", entry(eglGetProcAddress)},
    {"eglInitialize", entry(eglInitialize)},
    {"eglMakeCurrent", entry(eglMakeCurrent)},
    {"eglQueryAPI", entry(eglQueryAPI)},
    {"eglQueryContext", entry(eglQueryContext)},
    {"eglQueryString", entry(eglQueryString)},
    {"eglQuerySurface", entry(eglQuerySurface)},
    {"eglReleaseThread", entry(eglReleaseThread)},
    {"eglSurfaceAttrib", entry(eglSurfaceAttrib)},
    {"eglSwapBuffers", entry(eglSwapBuffers)},
    {"eglSwapInterval", entry(eglSwapInterval)},
    {"eglTerminate", entry(eglTerminate)},
    {"eglWaitClient", entry(eglWaitClient)},
    {"eglWaitGL", entry(eglWaitGL)},
    {"eglWaitNative", entry(eglWaitNative)},
};

Address eglFunction(const char* name) {
    for (const EglFunction& function : kEglFunctions)
        if (std::strcmp(function.name, name) == 0) return function.address;
    return nullptr;
}

Address glFunction(const char* name) {
    return reinterpret_cast<Address>(swgl::api::implementedProc(name));
}

} // namespace

extern "C" {

Address eglGetProcAddress(const char* procname) {
    if (!procname) return nullptr;
    return std::strncmp(procname, "egl", 3) == 0 ? eglFunction(procname) : glFunction(procname);
}

} // extern "C"
