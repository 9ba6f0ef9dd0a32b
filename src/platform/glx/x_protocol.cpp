#include "platform/glx/x_protocol.h"

#include <X11/Xlibint.h>

namespace swgl::platform::glx {

XID allocateXid(Display* display) {
    return XAllocID(display);
}

void callOnClose(Display* display, int (*hook)(Display*, XExtCodes*)) {
    if (XExtCodes* codes = XAddExtension(display)) XESetCloseDisplay(display, codes->extension, hook);
}

void sendXError(Display* display, unsigned char errorCode, unsigned char glxRequest, XID resource) {
    int majorOpcode = 0, firstEvent = 0, firstError = 0;
    XQueryExtension(display, "GLX", &majorOpcode, &firstEvent, &firstError);
    LockDisplay(display);
    xError error{};
    error.type = X_Error;
    error.errorCode = errorCode;
    error.sequenceNumber = static_cast<CARD16>(display->request);
    error.resourceID = static_cast<CARD32>(resource);
    error.minorCode = glxRequest;
    error.majorCode = static_cast<CARD8>(majorOpcode);
    _XError(display, &error);
    UnlockDisplay(display);
}

} // namespace swgl::platform::glx
