#include "platform/egl/x_window.h"

#include <atomic>
#include <mutex>

namespace swgl::platform::egl {

namespace {

// Xlib's error handler is per process: the trap is serialised and the program's handler restored
// at once. These two are the only globals of the EGL platform besides its registry.
std::mutex trapMutex;
std::atomic<bool> trappedError{false};

int recordError(Display*, XErrorEvent*) {
    trappedError = true;
    return 0;
}

} // namespace

bool windowAttributes(Display* display, Window window, XWindowAttributes* attributes) {
    if (window == None) return false;
    std::lock_guard lock(trapMutex);
    XSync(display, False); // errors of earlier requests belong to the program's handler
    trappedError = false;
    XErrorHandler previous = XSetErrorHandler(recordError);
    const Status status = XGetWindowAttributes(display, window, attributes);
    XSync(display, False);
    XSetErrorHandler(previous);
    return status != 0 && !trappedError;
}

} // namespace swgl::platform::egl
