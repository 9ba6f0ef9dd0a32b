#pragma once
// The per-process EGL bookkeeping. An EGLDisplay is a DisplayRecord: one per (native display, screen),
// never freed, so that a handle stays valid after eglTerminate as EGL 1.5 section 3.2 requires. It
// owns the configs, surfaces and contexts made on it; every entry point holds the one mutex.

#include "platform/egl/egl_config.h"
#include "platform/egl/egl_context.h"
#include "platform/egl/egl_surface.h"

#include <memory>
#include <mutex>
#include <vector>

namespace swgl::platform::egl {

struct DisplayRecord {
    void* nativeDisplay = nullptr; // as the program gave it; nullptr for EGL_DEFAULT_DISPLAY
    int screen = -1;               // EGL_PLATFORM_X11_SCREEN_KHR, or -1 for the display's default
    Display* x = nullptr;          // the X connection: the program's, or ours for EGL_DEFAULT_DISPLAY
    bool initialized = false;
    ConfigList configs;
    ConfigList retiredConfigs; // configs of an earlier initialisation, still named by pending objects
    std::vector<std::unique_ptr<Surface>> surfaces;
    std::vector<std::unique_ptr<Context>> contexts;

    const Config* findConfig(EGLConfig handle) const;
    Surface* findSurface(EGLSurface handle) const;
    Context* findContext(EGLContext handle) const;
    void deleteSurface(Surface* surface);
    void deleteContext(Context* context);
};

class Registry {
  public:
    static Registry& instance();

    // Recursive: an X error handler of the program may call back into EGL while we wait on X.
    std::recursive_mutex mutex;

    // The record for this native display and screen, created on first use.
    DisplayRecord& display(void* nativeDisplay, int screen);
    // The program's handle checked; nullptr if it is not a display of ours.
    DisplayRecord* findDisplay(EGLDisplay handle) const;

  private:
    std::vector<std::unique_ptr<DisplayRecord>> displays_;
};

// eglInitialize's work: the X connection opened if it is ours, the configs built. False when the
// display cannot be opened (EGL_NOT_INITIALIZED).
bool initializeDisplay(DisplayRecord& record);

// eglTerminate's work: configs, surfaces and contexts let go; those current to a thread go when released.
void terminateDisplay(DisplayRecord& record);

} // namespace swgl::platform::egl
