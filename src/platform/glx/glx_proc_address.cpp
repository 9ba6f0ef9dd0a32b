// glXGetProcAddress[ARB] (GLX 1.4 section 3.3.12): GL commands we implement, and our own GLX
// functions. A GL command that is only a stub (a later GL version, an extension we lack) gives NULL,
// so that a program asking for it learns the truth instead of calling a function that does nothing;
// so does a GLX function that only fails (glx_unsupported.cpp).

#define GLX_GLXEXT_PROTOTYPES
#include "api/proc_table.h"

#include <GL/glx.h>

#include <cstring>

namespace {

struct GlxFunction {
    const char* name;
    __GLXextFuncPtr address;
};

template <typename Function> __GLXextFuncPtr entry(Function* function) {
    return reinterpret_cast<__GLXextFuncPtr>(function);
}

const GlxFunction kGlxFunctions[] = {
    {"glXChooseFBConfig", entry(glXChooseFBConfig)},
    {"glXChooseFBConfigSGIX", entry(glXChooseFBConfigSGIX)},
    {"glXChooseVisual", entry(glXChooseVisual)},
    {"glXCreateContext", entry(glXCreateContext)},
    {"glXCreateContextAttribsARB", entry(glXCreateContextAttribsARB)},
    {"glXCreateContextWithConfigSGIX", entry(glXCreateContextWithConfigSGIX)},
    {"glXCreateGLXPixmap", entry(glXCreateGLXPixmap)},
    {"glXCreateGLXPixmapWithConfigSGIX", entry(glXCreateGLXPixmapWithConfigSGIX)},
    {"glXCreateNewContext", entry(glXCreateNewContext)},
    {"glXCreatePbuffer", entry(glXCreatePbuffer)},
    {"glXCreatePixmap", entry(glXCreatePixmap)},
    {"glXCreateWindow", entry(glXCreateWindow)},
    {"glXDestroyContext", entry(glXDestroyContext)},
    {"glXDestroyGLXPixmap", entry(glXDestroyGLXPixmap)},
    {"glXDestroyPbuffer", entry(glXDestroyPbuffer)},
    {"glXDestroyPixmap", entry(glXDestroyPixmap)},
    {"glXDestroyWindow", entry(glXDestroyWindow)},
    {"glXGetClientString", entry(glXGetClientString)},
    {"glXGetConfig", entry(glXGetConfig)},
    {"glXGetCurrentContext", entry(glXGetCurrentContext)},
    {"glXGetCurrentDisplay", entry(glXGetCurrentDisplay)},
    {"glXGetCurrentDisplayEXT", entry(glXGetCurrentDisplayEXT)},
    {"glXGetCurrentDrawable", entry(glXGetCurrentDrawable)},
    {"glXGetCurrentReadDrawable", entry(glXGetCurrentReadDrawable)},
    {"glXGetCurrentReadDrawableSGI", entry(glXGetCurrentReadDrawableSGI)},
    {"glXGetFBConfigAttrib", entry(glXGetFBConfigAttrib)},
    {"glXGetFBConfigAttribSGIX", entry(glXGetFBConfigAttribSGIX)},
    {"glXGetFBConfigFromVisualSGIX", entry(glXGetFBConfigFromVisualSGIX)},
    {"glXGetFBConfigs", entry(glXGetFBConfigs)},
    {"glXGetProcAddress", entry(glXGetProcAddress)},
    {"glXGetProcAddressARB", entry(glXGetProcAddressARB)},
    {"glXGetSelectedEvent", entry(glXGetSelectedEvent)},
    {"glXGetSwapIntervalMESA", entry(glXGetSwapIntervalMESA)},
    {"glXGetVisualFromFBConfig", entry(glXGetVisualFromFBConfig)},
    {"glXGetVisualFromFBConfigSGIX", entry(glXGetVisualFromFBConfigSGIX)},
    {"glXIsDirect", entry(glXIsDirect)},
    {"glXMakeContextCurrent", entry(glXMakeContextCurrent)},
    {"glXMakeCurrent", entry(glXMakeCurrent)},
    {"glXMakeCurrentReadSGI", entry(glXMakeCurrentReadSGI)},
    {"glXQueryContext", entry(glXQueryContext)},
    {"glXQueryContextInfoEXT", entry(glXQueryContextInfoEXT)},
    {"glXQueryDrawable", entry(glXQueryDrawable)},
    {"glXQueryExtension", entry(glXQueryExtension)},
    {"glXQueryExtensionsString", entry(glXQueryExtensionsString)},
    {"glXQueryServerString", entry(glXQueryServerString)},
    {"glXQueryVersion", entry(glXQueryVersion)},
    {"glXSelectEvent", entry(glXSelectEvent)},
    {"glXSwapBuffers", entry(glXSwapBuffers)},
    {"glXSwapIntervalEXT", entry(glXSwapIntervalEXT)},
    {"glXSwapIntervalMESA", entry(glXSwapIntervalMESA)},
    {"glXSwapIntervalSGI", entry(glXSwapIntervalSGI)},
    {"glXUseXFont", entry(glXUseXFont)},
    {"glXWaitGL", entry(glXWaitGL)},
    {"glXWaitX", entry(glXWaitX)},
};

__GLXextFuncPtr glxFunction(const char* name) {
    for (const GlxFunction& function : kGlxFunctions)
        if (std::strcmp(function.name, name) == 0) return function.address;
    return nullptr;
}

__GLXextFuncPtr glFunction(const char* name) {
    return reinterpret_cast<__GLXextFuncPtr>(swgl::api::implementedProc(name));
}

} // namespace

extern "C" {

__GLXextFuncPtr glXGetProcAddressARB(const GLubyte* procName) {
    const char* name = reinterpret_cast<const char*>(procName);
    if (!name) return nullptr;
    return std::strncmp(name, "glX", 3) == 0 ? glxFunction(name) : glFunction(name);
}

__GLXextFuncPtr glXGetProcAddress(const GLubyte* procName) {
    return glXGetProcAddressARB(procName);
}

} // extern "C"
