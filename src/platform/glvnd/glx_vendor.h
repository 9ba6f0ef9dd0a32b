#pragma once
// What libGLX_swgl.so.0's two files share: the record of what libGLX handed us in __glx_Main, and the
// dispatch functions of the GLX extensions we advertise.

#define GLX_GLXEXT_PROTOTYPES
#include <GL/glx.h>
#include <glvnd/libglxabi.h>

namespace swgl::platform::glvnd {

// libGLX's callbacks and our vendor handle, set once by __glx_Main before libGLX calls anything else of
// ours. Process-wide by nature: glvnd loads a vendor once per process and hands these over once.
struct GlxVendorRecord {
    const __GLXapiExports* exports = nullptr;
    __GLXvendorInfo* vendor = nullptr;
};
GlxVendorRecord& glxVendorRecord();

// The vendor-neutral dispatch function of a GLX extension function we implement, or nullptr.
__GLXextFuncPtr glxExtensionDispatch(const char* name);
// Whether the core's implementation of this GLX extension function is what libGLX's dispatch table holds.
bool isDispatchedGlxExtension(const char* name);
// libGLX's index for that function in its per-vendor dispatch table (ignored for other names).
void setGlxExtensionIndex(const char* name, int index);

} // namespace swgl::platform::glvnd
