// libEGL_swgl.so.0: glvnd's EGL vendor interface (libeglabi.h, ABI 0.x) over the core's EGL. libEGL owns
// the application's egl* symbols, the current context and surfaces, the client API of each thread and the
// display-to-vendor map; it calls the core through the static table it fills from getProcAddress, and GL
// functions through libGLdispatch's table, filled the same way.

#include "platform/egl/egl_headers.h"
#include "platform/glvnd/core_symbols.h"

#include <glvnd/libeglabi.h>

#include <array>
#include <atomic>
#include <cstring>

using namespace swgl::platform::glvnd;

namespace {

// The EGL functions libEGL 1.6 loads into its static table. The first 27 must be non-null, so those
// that only fail in the core (pixmap surfaces, texture binding, client buffers) are handed out too;
// eglBindAPI is optional, and with it libEGL tells us each eglBindAPI, so the core's per-thread API
// follows the program's.
const char* const kStaticEglFunctions[] = {
    "eglInitialize",
    "eglChooseConfig",
    "eglCopyBuffers",
    "eglCreateContext",
    "eglCreatePbufferSurface",
    "eglCreatePixmapSurface",
    "eglCreateWindowSurface",
    "eglDestroyContext",
    "eglDestroySurface",
    "eglGetConfigAttrib",
    "eglGetConfigs",
    "eglMakeCurrent",
    "eglQueryContext",
    "eglQueryString",
    "eglQuerySurface",
    "eglSwapBuffers",
    "eglTerminate",
    "eglWaitGL",
    "eglWaitNative",
    "eglBindTexImage",
    "eglReleaseTexImage",
    "eglSurfaceAttrib",
    "eglSwapInterval",
    "eglCreatePbufferFromClientBuffer",
    "eglReleaseThread",
    "eglWaitClient",
    "eglGetError",
    "eglBindAPI",
    "eglCreateSync",
    "eglDestroySync",
    "eglClientWaitSync",
    "eglGetSyncAttrib",
    "eglCreateImage",
    "eglDestroyImage",
    "eglCreatePlatformWindowSurface",
    "eglCreatePlatformPixmapSurface",
    "eglWaitSync",
};
constexpr int kStaticEglFunctionCount = sizeof(kStaticEglFunctions) / sizeof(kStaticEglFunctions[0]);

// libEGL's callbacks and our vendor handle, set once by __egl_Main; process-wide like glvnd's own
// vendor list. The dispatch indexes libEGL assigns to the display extension functions below are -1 until
// it tells us, written under its lock and read on any thread.
struct EglVendorRecord {
    const __EGLapiExports* exports = nullptr;
    std::array<std::atomic<int>, 2> dispatchIndexes{-1, -1};
};
EglVendorRecord& vendorRecord() {
    static EglVendorRecord record;
    return record;
}

// EGL_EXT_platform_base's two surface functions (its display function is libEGL's own): the dispatch
// functions find the display's vendor, as libEGL's own entry points do.
const char* const kDispatchedNames[] = {"eglCreatePlatformWindowSurfaceEXT",
                                        "eglCreatePlatformPixmapSurfaceEXT"};

template <typename Function> Function* implementationFor(EGLDisplay dpy, int slot) {
    const __EGLapiExports& exports = *vendorRecord().exports;
    exports.threadInit();
    __EGLvendorInfo* vendor = exports.getVendorFromDisplay(dpy);
    const int index = vendorRecord().dispatchIndexes[slot].load(std::memory_order_acquire);
    if (!vendor || index < 0) {
        exports.setEGLError(EGL_BAD_DISPLAY);
        return nullptr;
    }
    exports.setLastVendor(vendor);
    return reinterpret_cast<Function*>(exports.fetchDispatchEntry(vendor, index));
}

EGLSurface createPlatformWindowSurfaceEXT(EGLDisplay dpy, EGLConfig config, void* window,
                                          const EGLint* attribs) {
    auto* create = implementationFor<decltype(eglCreatePlatformWindowSurfaceEXT)>(dpy, 0);
    return create ? create(dpy, config, window, attribs) : EGL_NO_SURFACE;
}

EGLSurface createPlatformPixmapSurfaceEXT(EGLDisplay dpy, EGLConfig config, void* pixmap,
                                          const EGLint* attribs) {
    auto* create = implementationFor<decltype(eglCreatePlatformPixmapSurfaceEXT)>(dpy, 1);
    return create ? create(dpy, config, pixmap, attribs) : EGL_NO_SURFACE;
}

int dispatchedSlot(const char* name) {
    for (int slot = 0; slot < 2; ++slot)
        if (name && std::strcmp(name, kDispatchedNames[slot]) == 0) return slot;
    return -1;
}

void* getDispatchAddress(const char* name) {
    switch (dispatchedSlot(name)) {
    case 0:
        return reinterpret_cast<void*>(createPlatformWindowSurfaceEXT);
    case 1:
        return reinterpret_cast<void*>(createPlatformPixmapSurfaceEXT);
    default:
        return nullptr;
    }
}

void setDispatchIndex(const char* name, int index) {
    if (const int slot = dispatchedSlot(name); slot >= 0)
        vendorRecord().dispatchIndexes[slot].store(index, std::memory_order_release);
}

// eglGetDisplay(EGL_DEFAULT_DISPLAY) reaches us as platform EGL_NONE; every other display names its
// platform, and the core answers EGL_NO_DISPLAY (EGL_BAD_PARAMETER) for any but X11.
EGLDisplay getPlatformDisplay(EGLenum platform, void* nativeDisplay, const EGLAttrib* attribs) {
    if (platform == EGL_NONE) {
        const auto getDisplay = reinterpret_cast<decltype(&eglGetDisplay)>(coreSymbol("eglGetDisplay"));
        return getDisplay ? getDisplay(static_cast<EGLNativeDisplayType>(nativeDisplay)) : EGL_NO_DISPLAY;
    }
    const auto getPlatform =
        reinterpret_cast<decltype(&eglGetPlatformDisplay)>(coreSymbol("eglGetPlatformDisplay"));
    return getPlatform ? getPlatform(platform, nativeDisplay, attribs) : EGL_NO_DISPLAY;
}

// Only desktop OpenGL exists (src/platform/egl/README.md).
EGLBoolean getSupportsAPI(EGLenum api) {
    return api == EGL_OPENGL_API ? EGL_TRUE : EGL_FALSE;
}

void* getProcAddress(const char* name) {
    if (!name) return nullptr;
    if (std::strncmp(name, "egl", 3) != 0) return coreGlFunction(name);
    if (isListed(name, kStaticEglFunctions, kStaticEglFunctionCount) || dispatchedSlot(name) >= 0)
        return coreSymbol(name);
    return nullptr;
}

} // namespace

// Called once by libEGL right after it loads us. Major version 0 is the layout of this header; the
// optional members (vendor strings, entry-point patching, platform detection) stay null.
extern "C" __attribute__((visibility("default"))) EGLBoolean
__egl_Main(uint32_t version, const __EGLapiExports* exports, __EGLvendorInfo*, __EGLapiImports* imports) {
    if (EGL_VENDOR_ABI_GET_MAJOR_VERSION(version) != EGL_VENDOR_ABI_MAJOR_VERSION) return EGL_FALSE;
    if (!exports || !imports || !coreSymbol("eglGetProcAddress")) return EGL_FALSE;
    vendorRecord().exports = exports;
    std::memset(imports, 0, sizeof(*imports));
    imports->getPlatformDisplay = getPlatformDisplay;
    imports->getSupportsAPI = getSupportsAPI;
    imports->getProcAddress = getProcAddress;
    imports->getDispatchAddress = getDispatchAddress;
    imports->setDispatchIndex = setDispatchIndex;
    return EGL_TRUE;
}
