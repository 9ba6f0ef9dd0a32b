// Vendor-neutral dispatch functions for the GLX extensions the core advertises. libGLX knows nothing of
// extension functions: glXGetProcAddress("glXSwapIntervalEXT") returns what getDispatchAddress gives,
// the same for every vendor, and that function must find the vendor that owns its display, config,
// drawable or current context, fetch that vendor's implementation by the index libGLX assigned
// (setDispatchIndex) and record any new handle with libGLX, as libGLX does for the GLX 1.4 functions.
// A handle libGLX does not know goes to our own core, which reports the GLX error for it.

#include "platform/glvnd/glx_vendor.h"

#include <X11/Xlib.h>
#include <dlfcn.h>

#include <array>
#include <atomic>
#include <cstring>
#include <iterator>

namespace swgl::platform::glvnd {
namespace {

// The functions whose implementation libGLX keeps in each vendor's table, in kDispatchFunctions' order.
enum Slot {
    kChooseFBConfigSGIX,
    kGetFBConfigAttribSGIX,
    kGetVisualFromFBConfigSGIX,
    kGetFBConfigFromVisualSGIX,
    kCreateContextWithConfigSGIX,
    kCreateGLXPixmapWithConfigSGIX,
    kSwapIntervalEXT,
    kSwapIntervalMESA,
    kGetSwapIntervalMESA,
    kSwapIntervalSGI,
    kSlotCount
};

// libGLX's index of each slot's function, -1 until it tells us. Written under libGLX's lock, read by
// dispatch functions on any thread, hence atomic; process-wide like the vendor record it belongs to.
struct DispatchIndex {
    std::atomic<int> value{-1};
};
std::array<DispatchIndex, kSlotCount>& dispatchIndexes() {
    static std::array<DispatchIndex, kSlotCount> indexes;
    return indexes;
}

// The implementation `vendor` (ours where libGLX found none) keeps in slot `slot`, or nullptr.
template <typename Function> Function* implementation(__GLXvendorInfo* vendor, Slot slot) {
    const GlxVendorRecord& record = glxVendorRecord();
    const int index = dispatchIndexes()[slot].value.load(std::memory_order_acquire);
    if (!record.exports || index < 0) return nullptr;
    __GLXvendorInfo* owner = vendor ? vendor : record.vendor;
    return reinterpret_cast<Function*>(record.exports->fetchDispatchEntry(owner, index));
}

const __GLXapiExports& exports() {
    return *glxVendorRecord().exports;
}

__GLXvendorInfo* vendorOfConfig(Display* dpy, GLXFBConfigSGIX config) {
    return exports().vendorFromFBConfig(dpy, config);
}

GLXFBConfigSGIX* chooseFBConfigSGIX(Display* dpy, int screen, int* attribList, int* count) {
    __GLXvendorInfo* vendor = exports().getDynDispatch(dpy, screen);
    auto* choose = implementation<decltype(glXChooseFBConfigSGIX)>(vendor, kChooseFBConfigSGIX);
    if (count) *count = 0;
    GLXFBConfigSGIX* configs = choose ? choose(dpy, screen, attribList, count) : nullptr;
    for (int i = 0; configs && count && i < *count; ++i) {
        if (exports().addVendorFBConfigMapping(dpy, configs[i], vendor ? vendor : glxVendorRecord().vendor)) {
            XFree(configs); // libGLX could not record them: the program could not use them
            *count = 0;
            return nullptr;
        }
    }
    return configs;
}

int getFBConfigAttribSGIX(Display* dpy, GLXFBConfigSGIX config, int attribute, int* value) {
    auto* get = implementation<decltype(glXGetFBConfigAttribSGIX)>(vendorOfConfig(dpy, config),
                                                                   kGetFBConfigAttribSGIX);
    return get ? get(dpy, config, attribute, value) : GLX_BAD_VISUAL;
}

XVisualInfo* getVisualFromFBConfigSGIX(Display* dpy, GLXFBConfigSGIX config) {
    auto* get = implementation<decltype(glXGetVisualFromFBConfigSGIX)>(vendorOfConfig(dpy, config),
                                                                       kGetVisualFromFBConfigSGIX);
    return get ? get(dpy, config) : nullptr;
}

GLXFBConfigSGIX getFBConfigFromVisualSGIX(Display* dpy, XVisualInfo* visual) {
    __GLXvendorInfo* vendor = visual ? exports().getDynDispatch(dpy, visual->screen) : nullptr;
    auto* get = implementation<decltype(glXGetFBConfigFromVisualSGIX)>(vendor, kGetFBConfigFromVisualSGIX);
    GLXFBConfigSGIX config = get ? get(dpy, visual) : nullptr;
    if (config && vendor && exports().addVendorFBConfigMapping(dpy, config, vendor)) return nullptr;
    return config;
}

GLXContext createContextWithConfigSGIX(Display* dpy, GLXFBConfigSGIX config, int renderType,
                                       GLXContext shareList, Bool direct) {
    __GLXvendorInfo* vendor = vendorOfConfig(dpy, config);
    auto* create =
        implementation<decltype(glXCreateContextWithConfigSGIX)>(vendor, kCreateContextWithConfigSGIX);
    GLXContext context = create ? create(dpy, config, renderType, shareList, direct) : nullptr;
    // libGLX fails to record a handle only when out of memory; the context then stays unknown to it.
    if (context && vendor) exports().addVendorContextMapping(dpy, context, vendor);
    return context;
}

GLXPixmap createGLXPixmapWithConfigSGIX(Display* dpy, GLXFBConfigSGIX config, Pixmap pixmap) {
    __GLXvendorInfo* vendor = vendorOfConfig(dpy, config);
    auto* create =
        implementation<decltype(glXCreateGLXPixmapWithConfigSGIX)>(vendor, kCreateGLXPixmapWithConfigSGIX);
    const GLXPixmap glxPixmap = create ? create(dpy, config, pixmap) : 0;
    if (glxPixmap && vendor) exports().addVendorDrawableMapping(dpy, glxPixmap, vendor);
    return glxPixmap;
}

void swapIntervalEXT(Display* dpy, GLXDrawable drawable, int interval) {
    auto* swap = implementation<decltype(glXSwapIntervalEXT)>(exports().vendorFromDrawable(dpy, drawable),
                                                              kSwapIntervalEXT);
    if (swap) swap(dpy, drawable, interval);
}

// The swap controls without a display act on the current context: its vendor, or ours (which reports
// GLX_BAD_CONTEXT) when none is current.
int swapIntervalMESA(unsigned int interval) {
    auto* swap =
        implementation<decltype(glXSwapIntervalMESA)>(exports().getCurrentDynDispatch(), kSwapIntervalMESA);
    return swap ? swap(interval) : GLX_BAD_CONTEXT;
}

int getSwapIntervalMESA() {
    auto* get = implementation<decltype(glXGetSwapIntervalMESA)>(exports().getCurrentDynDispatch(),
                                                                 kGetSwapIntervalMESA);
    return get ? get() : 0;
}

int swapIntervalSGI(int interval) {
    auto* swap =
        implementation<decltype(glXSwapIntervalSGI)>(exports().getCurrentDynDispatch(), kSwapIntervalSGI);
    return swap ? swap(interval) : GLX_BAD_CONTEXT;
}

// GLX_SGI_make_current_read is GLX 1.3's glXMakeContextCurrent under another name. Only libGLX may change
// the current context (it tracks it for every vendor), so these go to libGLX's public functions, found
// in the global scope where the program's libGL.so.1 / libGLX.so.0 put them.
Bool makeCurrentReadSGI(Display* dpy, GLXDrawable draw, GLXDrawable read, GLXContext context) {
    static const auto makeContextCurrent =
        reinterpret_cast<decltype(&glXMakeContextCurrent)>(dlsym(RTLD_DEFAULT, "glXMakeContextCurrent"));
    return makeContextCurrent ? makeContextCurrent(dpy, draw, read, context) : False;
}

GLXDrawable getCurrentReadDrawableSGI() {
    static const auto getCurrentReadDrawable = reinterpret_cast<decltype(&glXGetCurrentReadDrawable)>(
        dlsym(RTLD_DEFAULT, "glXGetCurrentReadDrawable"));
    return getCurrentReadDrawable ? getCurrentReadDrawable() : 0;
}

template <typename Function> __GLXextFuncPtr entry(Function* function) {
    return reinterpret_cast<__GLXextFuncPtr>(function);
}

struct DispatchFunction {
    const char* name;
    __GLXextFuncPtr function;
};

// The slots' dispatch functions first, then those that go through libGLX's public functions.
const DispatchFunction kDispatchFunctions[] = {
    {"glXChooseFBConfigSGIX", entry(chooseFBConfigSGIX)},
    {"glXGetFBConfigAttribSGIX", entry(getFBConfigAttribSGIX)},
    {"glXGetVisualFromFBConfigSGIX", entry(getVisualFromFBConfigSGIX)},
    {"glXGetFBConfigFromVisualSGIX", entry(getFBConfigFromVisualSGIX)},
    {"glXCreateContextWithConfigSGIX", entry(createContextWithConfigSGIX)},
    {"glXCreateGLXPixmapWithConfigSGIX", entry(createGLXPixmapWithConfigSGIX)},
    {"glXSwapIntervalEXT", entry(swapIntervalEXT)},
    {"glXSwapIntervalMESA", entry(swapIntervalMESA)},
    {"glXGetSwapIntervalMESA", entry(getSwapIntervalMESA)},
    {"glXSwapIntervalSGI", entry(swapIntervalSGI)},
    {"glXMakeCurrentReadSGI", entry(makeCurrentReadSGI)},
    {"glXGetCurrentReadDrawableSGI", entry(getCurrentReadDrawableSGI)},
};
static_assert(std::size(kDispatchFunctions) == kSlotCount + 2,
              "one dispatch function per slot, then the two SGI");

int slotOf(const char* name) {
    for (int slot = 0; slot < kSlotCount; ++slot)
        if (name && std::strcmp(name, kDispatchFunctions[slot].name) == 0) return slot;
    return -1;
}

} // namespace

__GLXextFuncPtr glxExtensionDispatch(const char* name) {
    for (const DispatchFunction& function : kDispatchFunctions)
        if (name && std::strcmp(name, function.name) == 0) return function.function;
    return nullptr;
}

bool isDispatchedGlxExtension(const char* name) {
    return slotOf(name) >= 0;
}

void setGlxExtensionIndex(const char* name, int index) {
    if (const int slot = slotOf(name); slot >= 0)
        dispatchIndexes()[slot].value.store(index, std::memory_order_release);
}

} // namespace swgl::platform::glvnd
