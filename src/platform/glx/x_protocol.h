#pragma once
// The things GLX needs from Xlib's internals: fresh resource ids for GLX drawables, word of
// XCloseDisplay, and reporting
// an X error to the program's error handler as if the server had sent it (how GLX reports misuse).

#include <X11/Xlib.h>

namespace swgl::platform::glx {

XID allocateXid(Display* display);

// Has Xlib call `hook` when the program closes `display` (through a private extension number).
void callOnClose(Display* display, int (*hook)(Display*, XExtCodes*));

// Calls the program's X error handler with a core error (BadMatch, BadValue, BadAlloc, BadAccess ...),
// `glxRequest` as the minor opcode (X_GLXCreateContext etc. of GLX 1.4 appendix) and the server's GLX
// major opcode where it has one. Xlib's default handler prints the error and exits, as with any GLX.
void sendXError(Display* display, unsigned char errorCode, unsigned char glxRequest, XID resource);

// Minor opcodes of the GLX requests whose failures we report.
enum GlxRequest : unsigned char {
    kGlxCreateContext = 3,
    kGlxMakeCurrent = 5,
    kGlxCreateGlxPixmap = 13,
    kGlxCreatePbuffer = 27,
    kGlxMakeContextCurrent = 26,
    kGlxCreateNewContext = 24,
    kGlxCreateWindow = 31,
    kGlxCreateContextAttribsArb = 34,
};

} // namespace swgl::platform::glx
