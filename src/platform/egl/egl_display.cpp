#include "platform/egl/egl_display.h"

#include <algorithm>

namespace swgl::platform::egl {

namespace {

template <typename Object, typename Handle>
Object* findIn(const std::vector<std::unique_ptr<Object>>& objects, Handle handle) {
    for (const auto& object : objects)
        if (object.get() == handle) return object.get();
    return nullptr;
}

template <typename Object> void eraseFrom(std::vector<std::unique_ptr<Object>>& objects, Object* doomed) {
    std::erase_if(objects,
                  [doomed](const std::unique_ptr<Object>& object) { return object.get() == doomed; });
}

} // namespace

const Config* DisplayRecord::findConfig(EGLConfig handle) const {
    return findIn(configs, handle);
}

Surface* DisplayRecord::findSurface(EGLSurface handle) const {
    Surface* surface = findIn(surfaces, handle);
    return surface && !surface->destroyPending ? surface : nullptr;
}

Context* DisplayRecord::findContext(EGLContext handle) const {
    Context* context = findIn(contexts, handle);
    return context && !context->destroyPending ? context : nullptr;
}

void DisplayRecord::deleteSurface(Surface* surface) {
    eraseFrom(surfaces, surface);
}

void DisplayRecord::deleteContext(Context* context) {
    eraseFrom(contexts, context);
}

Registry& Registry::instance() {
    // Never destroyed: programs call EGL from atexit handlers and other static destructors.
    static Registry* registry = new Registry;
    return *registry;
}

DisplayRecord& Registry::display(void* nativeDisplay, int screen) {
    for (const auto& record : displays_)
        if (record->nativeDisplay == nativeDisplay && record->screen == screen) return *record;
    auto record = std::make_unique<DisplayRecord>();
    record->nativeDisplay = nativeDisplay;
    record->screen = screen;
    displays_.push_back(std::move(record));
    return *displays_.back();
}

DisplayRecord* Registry::findDisplay(EGLDisplay handle) const {
    return findIn(displays_, handle);
}

bool initializeDisplay(DisplayRecord& record) {
    if (record.initialized) return true;
    // Our own connection for EGL_DEFAULT_DISPLAY is kept open for good: configs point at its visuals.
    if (!record.x)
        record.x = record.nativeDisplay ? static_cast<Display*>(record.nativeDisplay) : XOpenDisplay(nullptr);
    if (!record.x) return false;
    const int screen = record.screen >= 0 ? record.screen : DefaultScreen(record.x);
    if (screen >= ScreenCount(record.x)) return false;
    for (auto& config : record.configs)
        record.retiredConfigs.push_back(std::move(config));
    // Built anew: the program may have closed and reopened its X display since the last eglTerminate.
    record.configs = buildConfigs(record.x, screen);
    record.initialized = true;
    return true;
}

void terminateDisplay(DisplayRecord& record) {
    if (!record.initialized) return;
    record.initialized = false;
    std::erase_if(record.surfaces, [](const std::unique_ptr<Surface>& surface) {
        surface->destroyPending = true;
        return surface->boundTo == nullptr;
    });
    std::erase_if(record.contexts, [](const std::unique_ptr<Context>& context) {
        context->destroyPending = true;
        return !context->current;
    });
}

} // namespace swgl::platform::egl
