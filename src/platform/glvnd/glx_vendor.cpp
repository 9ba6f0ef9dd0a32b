// libGLX_swgl.so.0: glvnd's GLX vendor interface (libglxabi.h, ABI 1.0) over the core's GLX. libGLX
// owns the application's glX* symbols, the current-context bookkeeping and the handle-to-vendor maps; it
// calls the core's GLX 1.4 functions through the static table it fills from getProcAddress, and GL
// functions through libGLdispatch's table, filled the same way.

#include "platform/glvnd/glx_vendor.h"
#include "platform/glvnd/core_symbols.h"

#include <X11/Xlib.h>

#include <cstring>

using namespace swgl::platform::glvnd;

namespace {

// The GLX functions libGLX 1.6 loads into its static dispatch table (all must be non-null but the last,
// which is optional). Each is the core's exported function, including those that only fail, such as
// glXCopyContext: libGLX refuses a vendor that lacks one.
const char* const kStaticGlxFunctions[] = {
    "glXChooseVisual",
    "glXCopyContext",
    "glXCreateContext",
    "glXCreateGLXPixmap",
    "glXDestroyContext",
    "glXDestroyGLXPixmap",
    "glXGetConfig",
    "glXIsDirect",
    "glXMakeCurrent",
    "glXSwapBuffers",
    "glXUseXFont",
    "glXWaitGL",
    "glXWaitX",
    "glXQueryServerString",
    "glXGetClientString",
    "glXQueryExtensionsString",
    "glXChooseFBConfig",
    "glXCreateNewContext",
    "glXCreatePbuffer",
    "glXCreatePixmap",
    "glXCreateWindow",
    "glXDestroyPbuffer",
    "glXDestroyPixmap",
    "glXDestroyWindow",
    "glXGetFBConfigAttrib",
    "glXGetFBConfigs",
    "glXGetSelectedEvent",
    "glXGetVisualFromFBConfig",
    "glXMakeContextCurrent",
    "glXQueryContext",
    "glXQueryDrawable",
    "glXSelectEvent",
    "glXCreateContextAttribsARB",
};
constexpr int kStaticGlxFunctionCount = sizeof(kStaticGlxFunctions) / sizeof(kStaticGlxFunctions[0]);

// A screen is ours where the core finds a configuration on it (a 24- or 32-bit TrueColor visual).
Bool isScreenSupported(Display* dpy, int screen) {
    using GetConfigs = GLXFBConfig* (*)(Display*, int, int*);
    const auto getConfigs = reinterpret_cast<GetConfigs>(coreSymbol("glXGetFBConfigs"));
    if (!dpy || !getConfigs) return False;
    int count = 0;
    GLXFBConfig* configs = getConfigs(dpy, screen, &count);
    if (configs) XFree(configs);
    return count > 0 ? True : False;
}

// GLX names: the static table's functions and the dispatched extensions' implementations; any other glX
// name is none of ours (libGLX would take it for a GL function). Everything else: implemented GL commands.
void* getProcAddress(const GLubyte* procName) {
    const char* name = reinterpret_cast<const char*>(procName);
    if (!name) return nullptr;
    if (std::strncmp(name, "glX", 3) != 0) return coreGlFunction(name);
    if (isListed(name, kStaticGlxFunctions, kStaticGlxFunctionCount) || isDispatchedGlxExtension(name))
        return coreSymbol(name);
    return nullptr;
}

void* getDispatchAddress(const GLubyte* procName) {
    return reinterpret_cast<void*>(glxExtensionDispatch(reinterpret_cast<const char*>(procName)));
}

void setDispatchIndex(const GLubyte* procName, int index) {
    setGlxExtensionIndex(reinterpret_cast<const char*>(procName), index);
}

} // namespace

namespace swgl::platform::glvnd {

GlxVendorRecord& glxVendorRecord() {
    static GlxVendorRecord record;
    return record;
}

} // namespace swgl::platform::glvnd

// Called once by libGLX right after it loads us. Only major version 1 has this table layout; the
// optional members (error notification, entry-point patching) stay null: libGLX then reports errors itself
// and keeps its own entry points, which call through the dispatch table.
extern "C" __attribute__((visibility("default"))) Bool __glx_Main(uint32_t version,
                                                                  const __GLXapiExports* exports,
                                                                  __GLXvendorInfo* vendor,
                                                                  __GLXapiImports* imports) {
    if (GLX_VENDOR_ABI_GET_MAJOR_VERSION(version) != GLX_VENDOR_ABI_MAJOR_VERSION) return False;
    if (!exports || !imports || !coreSymbol("glXGetProcAddressARB")) return False;
    glxVendorRecord() = {exports, vendor};
    std::memset(imports, 0, sizeof(*imports));
    imports->isScreenSupported = isScreenSupported;
    imports->getProcAddress = getProcAddress;
    imports->getDispatchAddress = getDispatchAddress;
    imports->setDispatchIndex = setDispatchIndex;
    return True;
}
