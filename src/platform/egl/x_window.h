#pragma once
// Asking X about a window the program handed us without letting a bad handle reach the program's
// X error handler (Xlib's default one exits): EGL reports EGL_BAD_NATIVE_WINDOW instead.

#include <X11/Xlib.h>

namespace swgl::platform::egl {

// XGetWindowAttributes with X errors caught; false when `window` is not a window of `display`.
bool windowAttributes(Display* display, Window window, XWindowAttributes* attributes);

} // namespace swgl::platform::egl
