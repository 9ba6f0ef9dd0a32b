// EGL 1.5 entry points of sections 3.1-3.4 and 3.7-3.8 that need no surface or context: displays,
// initialisation, strings, configs, errors, the client API and the thread. Surfaces are in
// egl_surface_api.cpp, contexts in egl_context_api.cpp.

#include "platform/egl/egl_checks.h"
#include "platform/egl/egl_strings.h"

#include <algorithm>

using namespace swgl::platform::egl;

namespace {

// EGL_PLATFORM_X11_SCREEN_KHR is the only attribute of an X11 platform display; -1 means none given.
bool readScreen(const EGLAttrib* attribList, int* screen) {
    *screen = -1;
    for (const EGLAttrib* pair = attribList; pair && pair[0] != EGL_NONE; pair += 2) {
        if (pair[0] != EGL_PLATFORM_X11_SCREEN_KHR || pair[1] < 0) return false;
        *screen = static_cast<int>(pair[1]);
    }
    return true;
}

EGLDisplay platformDisplay(EGLenum platform, void* nativeDisplay, const EGLAttrib* attribList) {
    Lock lock(Registry::instance().mutex);
    if (platform != EGL_PLATFORM_X11_KHR) return fail(EGL_BAD_PARAMETER, EGL_NO_DISPLAY);
    int screen = -1;
    if (!readScreen(attribList, &screen)) return fail(EGL_BAD_ATTRIBUTE, EGL_NO_DISPLAY);
    succeed();
    return &Registry::instance().display(nativeDisplay, screen);
}

const char* displayString(EGLint name) {
    switch (name) {
    case EGL_VENDOR:
        return kVendor;
    case EGL_VERSION:
        return kVersion;
    case EGL_CLIENT_APIS:
        return kClientApis;
    case EGL_EXTENSIONS:
        return kDisplayExtensions;
    default:
        return nullptr;
    }
}

} // namespace

extern "C" {

EGLDisplay eglGetDisplay(EGLNativeDisplayType displayId) {
    // EGL_DEFAULT_DISPLAY is a null pointer: our own connection to $DISPLAY, opened at eglInitialize.
    return platformDisplay(EGL_PLATFORM_X11_KHR, reinterpret_cast<void*>(displayId), nullptr);
}

EGLDisplay eglGetPlatformDisplay(EGLenum platform, void* nativeDisplay, const EGLAttrib* attribList) {
    return platformDisplay(platform, nativeDisplay, attribList);
}

EGLDisplay eglGetPlatformDisplayEXT(EGLenum platform, void* nativeDisplay, const EGLint* attribList) {
    std::vector<EGLAttrib> attributes;
    for (const EGLint* pair = attribList; pair && pair[0] != EGL_NONE; pair += 2)
        attributes.insert(attributes.end(), {pair[0], pair[1]});
    attributes.push_back(EGL_NONE);
    return platformDisplay(platform, nativeDisplay, attributes.data());
}

EGLBoolean eglInitialize(EGLDisplay dpy, EGLint* major, EGLint* minor) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord* record = checkDisplay(dpy);
    if (!record) return EGL_FALSE;
    if (!initializeDisplay(*record)) return fail(EGL_NOT_INITIALIZED);
    if (major) *major = 1;
    if (minor) *minor = 5;
    succeed();
    return EGL_TRUE;
}

EGLBoolean eglTerminate(EGLDisplay dpy) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord* record = checkDisplay(dpy);
    if (!record) return EGL_FALSE;
    terminateDisplay(*record);
    succeed();
    return EGL_TRUE;
}

const char* eglQueryString(EGLDisplay dpy, EGLint name) {
    Lock lock(Registry::instance().mutex);
    if (dpy == EGL_NO_DISPLAY) {
        // EGL 1.5 section 3.3: the client extensions and the library version need no display.
        const char* value = name == EGL_EXTENSIONS ? kClientExtensions
                            : name == EGL_VERSION  ? kVersion
                                                   : nullptr;
        if (!value) return fail(EGL_BAD_DISPLAY, nullptr);
        succeed();
        return value;
    }
    if (!checkInitialized(dpy)) return nullptr;
    const char* value = displayString(name);
    if (!value) return fail(EGL_BAD_PARAMETER, nullptr);
    succeed();
    return value;
}

EGLBoolean eglGetConfigs(EGLDisplay dpy, EGLConfig* configs, EGLint configSize, EGLint* numConfig) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord* record = checkInitialized(dpy);
    if (!record) return EGL_FALSE;
    if (!numConfig) return fail(EGL_BAD_PARAMETER);
    const EGLint total = static_cast<EGLint>(record->configs.size());
    *numConfig = configs ? std::clamp(configSize, 0, total) : total;
    for (EGLint i = 0; configs && i < *numConfig; ++i)
        configs[i] = record->configs[i].get();
    succeed();
    return EGL_TRUE;
}

EGLBoolean eglChooseConfig(EGLDisplay dpy, const EGLint* attribList, EGLConfig* configs, EGLint configSize,
                           EGLint* numConfig) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord* record = checkInitialized(dpy);
    if (!record) return EGL_FALSE;
    if (!numConfig) return fail(EGL_BAD_PARAMETER);
    bool valid = true;
    const std::vector<const Config*> chosen = chooseConfigs(record->configs, attribList, &valid);
    if (!valid) return fail(EGL_BAD_ATTRIBUTE);
    const EGLint total = static_cast<EGLint>(chosen.size());
    *numConfig = configs ? std::clamp(configSize, 0, total) : total;
    for (EGLint i = 0; configs && i < *numConfig; ++i)
        configs[i] = const_cast<Config*>(chosen[i]);
    succeed();
    return EGL_TRUE;
}

EGLBoolean eglGetConfigAttrib(EGLDisplay dpy, EGLConfig config, EGLint attribute, EGLint* value) {
    Lock lock(Registry::instance().mutex);
    DisplayRecord* record = checkInitialized(dpy);
    if (!record) return EGL_FALSE;
    const Config* found = checkConfig(*record, config);
    if (!found) return EGL_FALSE;
    EGLint result = 0;
    if (!configAttribute(*found, attribute, &result)) return fail(EGL_BAD_ATTRIBUTE);
    if (value) *value = result;
    succeed();
    return EGL_TRUE;
}

EGLint eglGetError(void) {
    ThreadState& state = threadState();
    const EGLint error = state.lastError;
    state.lastError = EGL_SUCCESS;
    return error;
}

EGLBoolean eglBindAPI(EGLenum api) {
    // Only desktop OpenGL: OpenGL ES and OpenVG are not offered (EGL 1.5 section 3.7).
    if (api != EGL_OPENGL_API) return fail(EGL_BAD_PARAMETER);
    threadState().api = api;
    succeed();
    return EGL_TRUE;
}

EGLenum eglQueryAPI(void) {
    succeed();
    return threadState().api;
}

EGLBoolean eglReleaseThread(void) {
    Lock lock(Registry::instance().mutex);
    releaseCurrent();
    threadState() = ThreadState{};
    return EGL_TRUE;
}

} // extern "C"
