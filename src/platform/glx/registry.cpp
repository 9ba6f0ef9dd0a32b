#include "platform/glx/registry.h"

#include "platform/glx/x_protocol.h"

#include <algorithm>

namespace swgl::platform::glx {

Registry& Registry::instance() {
    // Never destroyed: programs call GLX from atexit handlers (freeglut's fgDeinitialize makes its
    // context current while exiting), which run after function-local statics are gone.
    static Registry* const registry = new Registry;
    return *registry;
}

DisplayRecord& Registry::display(Display* display) {
    for (auto& record : displays_)
        if (record->display == display) return *record;
    auto record = std::make_unique<DisplayRecord>();
    record->display = display;
    for (int screen = 0; screen < ScreenCount(display); ++screen)
        record->screens.push_back(buildScreenConfigs(display, screen));
    // Told of XCloseDisplay (the display's address may be
    // reused by the next XOpenDisplay, and its records must not outlive it).
    callOnClose(display, closeDisplayHook);
    displays_.push_back(std::move(record));
    return *displays_.back();
}

const Config* Registry::findConfig(Display* display, GLXFBConfig config) {
    if (!config) return nullptr;
    for (const ConfigList& screen : this->display(display).screens)
        for (const auto& candidate : screen)
            if (candidate.get() == config) return candidate.get();
    return nullptr;
}

const Config* Registry::configForVisual(Display* display, const XVisualInfo* visual) {
    if (!visual) return nullptr;
    DisplayRecord& record = this->display(display);
    if (auto chosen = record.chosenVisuals.find(visual->visualid); chosen != record.chosenVisuals.end())
        return chosen->second;
    if (visual->screen < 0 || visual->screen >= static_cast<int>(record.screens.size())) return nullptr;
    const ConfigList& configs = record.screens[visual->screen];
    for (const auto& config : configs)
        if (config->visualId == visual->visualid) return config.get();
    // A visual of a usable format that no config owns (more identical visuals than configs).
    const bool usable = visual->c_class == TrueColor && visual->bits_per_rgb == 8;
    for (const auto& config : configs)
        if (usable && config->visualDepth == visual->depth) return config.get();
    return nullptr;
}

DrawableRecord* Registry::findDrawable(Display* display, GLXDrawable id) {
    DisplayRecord& record = this->display(display);
    auto found = record.drawables.find(id);
    return found == record.drawables.end() ? nullptr : found->second.get();
}

DrawableRecord& Registry::addDrawable(std::unique_ptr<DrawableRecord> drawable) {
    DisplayRecord& record = display(drawable->display);
    auto& slot = record.drawables[drawable->id];
    slot = std::move(drawable);
    return *slot;
}

void Registry::destroyDrawable(DrawableRecord& drawable) {
    drawable.destroyPending = true;
    releaseDrawable(drawable);
}

void Registry::releaseDrawable(DrawableRecord& drawable) {
    if (!drawable.destroyPending || drawable.isBound()) return;
    display(drawable.display).drawables.erase(drawable.id);
}

GlxContext* Registry::addContext(std::unique_ptr<GlxContext> context) {
    GlxContext* handle = context.release();
    contexts_.insert(handle);
    return handle;
}

void Registry::deleteContext(GlxContext* context) {
    contexts_.erase(context);
    delete context;
}

int Registry::closeDisplayHook(Display* display, XExtCodes*) {
    Registry& registry = instance();
    std::lock_guard lock(registry.mutex);
    registry.forgetDisplay(display);
    return 0;
}

void Registry::forgetDisplay(Display* display) {
    // Contexts outlive their display in GLX terms only as handles: unbind them from its drawables.
    for (GLXContext context : contexts_) {
        if (context->draw && context->draw->display == display) {
            context->draw->detach(context->gl);
            context->draw = nullptr;
        }
    }
    std::erase_if(displays_, [&](const auto& record) { return record->display == display; });
}

} // namespace swgl::platform::glx
