// Finds the core library already loaded as this vendor library's dependency (RTLD_NOLOAD: never a second
// copy, so one process keeps one GL state) and looks functions up in it alone.

#include "platform/glvnd/core_symbols.h"

#include <GL/glx.h>
#include <dlfcn.h>

#include <cstring>

namespace swgl::platform::glvnd {

namespace {

// The handle is opened once and never closed: the core stays loaded as long as the vendor library, which
// needs it, and glvnd never unloads a vendor while the process runs.
void* coreHandle() {
    static void* const handle = dlopen(SWGL_CORE_SONAME, RTLD_LAZY | RTLD_NOLOAD);
    return handle;
}

} // namespace

void* coreSymbol(const char* name) {
    void* handle = coreHandle();
    return handle && name ? dlsym(handle, name) : nullptr;
}

void* coreGlFunction(const char* name) {
    using GetProcAddress = __GLXextFuncPtr (*)(const GLubyte*);
    // Looked up once: libGLdispatch asks for every GL function of its table in turn.
    static const auto getProcAddress = reinterpret_cast<GetProcAddress>(coreSymbol("glXGetProcAddressARB"));
    if (!getProcAddress || !name) return nullptr;
    return reinterpret_cast<void*>(getProcAddress(reinterpret_cast<const GLubyte*>(name)));
}

bool isListed(const char* name, const char* const* names, int count) {
    for (int i = 0; i < count; ++i)
        if (std::strcmp(name, names[i]) == 0) return true;
    return false;
}

} // namespace swgl::platform::glvnd
