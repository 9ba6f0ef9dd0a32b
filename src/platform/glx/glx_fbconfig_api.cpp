// GLX 1.3 framebuffer configurations (GLX 1.4 section 3.3.3) and GLX_SGIX_fbconfig, which names the
// same objects (GLXFBConfigSGIX is GLXFBConfig).

#define GLX_GLXEXT_PROTOTYPES
#include "platform/glx/registry.h"
#include "platform/glx/x_protocol.h"

#include <GL/glx.h>

#include <cstdlib>
#include <cstring>

using namespace swgl::platform::glx;

namespace {

using Lock = std::lock_guard<std::recursive_mutex>;

// An array the program frees with XFree (which is free()).
GLXFBConfig* handOut(const std::vector<const Config*>& configs, int* count) {
    if (count) *count = static_cast<int>(configs.size());
    if (configs.empty()) return nullptr;
    auto* array = static_cast<GLXFBConfig*>(std::malloc(configs.size() * sizeof(GLXFBConfig)));
    for (size_t i = 0; i < configs.size(); ++i)
        array[i] = const_cast<Config*>(configs[i]);
    return array;
}

const ConfigList* screenConfigs(Display* display, int screen) {
    DisplayRecord& record = Registry::instance().display(display);
    if (screen < 0 || screen >= static_cast<int>(record.screens.size())) return nullptr;
    return &record.screens[screen];
}

} // namespace

extern "C" {

GLXFBConfig* glXGetFBConfigs(Display* dpy, int screen, int* nelements) {
    Lock lock(Registry::instance().mutex);
    const ConfigList* configs = screenConfigs(dpy, screen);
    std::vector<const Config*> all;
    if (configs)
        for (const auto& config : *configs)
            all.push_back(config.get());
    return handOut(all, nelements);
}

GLXFBConfig* glXChooseFBConfig(Display* dpy, int screen, const int* attribList, int* nelements) {
    Lock lock(Registry::instance().mutex);
    const ConfigList* configs = screenConfigs(dpy, screen);
    if (nelements) *nelements = 0;
    if (!configs) return nullptr;
    bool valid = true;
    const std::vector<const Config*> chosen = chooseConfigs(*configs, attribList, &valid);
    return valid ? handOut(chosen, nelements) : nullptr;
}

int glXGetFBConfigAttrib(Display* dpy, GLXFBConfig config, int attribute, int* value) {
    Lock lock(Registry::instance().mutex);
    const Config* checked = Registry::instance().findConfig(dpy, config);
    if (!checked) return GLX_BAD_VISUAL; // what GLX 1.4 section 3.3.3 names for a bad config
    return value && configAttribute(*checked, attribute, value) ? Success : GLX_BAD_ATTRIBUTE;
}

XVisualInfo* glXGetVisualFromFBConfig(Display* dpy, GLXFBConfig config) {
    Lock lock(Registry::instance().mutex);
    const Config* checked = Registry::instance().findConfig(dpy, config);
    if (!checked) return nullptr;
    XVisualInfo pattern{};
    pattern.visualid = checked->visualId;
    pattern.screen = checked->screen;
    int count = 0;
    return XGetVisualInfo(dpy, VisualIDMask | VisualScreenMask, &pattern, &count);
}

GLXContext glXCreateNewContext(Display* dpy, GLXFBConfig config, int renderType, GLXContext, Bool) {
    Lock lock(Registry::instance().mutex);
    const Config* checked = Registry::instance().findConfig(dpy, config);
    if (!checked || renderType != GLX_RGBA_TYPE) {
        sendXError(dpy, checked ? BadValue : BadMatch, kGlxCreateNewContext, 0);
        return nullptr;
    }
    return createContext(dpy, checked);
}

int glXGetFBConfigAttribSGIX(Display* dpy, GLXFBConfigSGIX config, int attribute, int* value) {
    return glXGetFBConfigAttrib(dpy, config, attribute, value);
}

GLXFBConfigSGIX* glXChooseFBConfigSGIX(Display* dpy, int screen, int* attribList, int* nelements) {
    return glXChooseFBConfig(dpy, screen, attribList, nelements);
}

XVisualInfo* glXGetVisualFromFBConfigSGIX(Display* dpy, GLXFBConfigSGIX config) {
    return glXGetVisualFromFBConfig(dpy, config);
}

GLXFBConfigSGIX glXGetFBConfigFromVisualSGIX(Display* dpy, XVisualInfo* vis) {
    Lock lock(Registry::instance().mutex);
    return const_cast<Config*>(Registry::instance().configForVisual(dpy, vis));
}

GLXContext glXCreateContextWithConfigSGIX(Display* dpy, GLXFBConfigSGIX config, int renderType,
                                          GLXContext shareList, Bool direct) {
    return glXCreateNewContext(dpy, config, renderType, shareList, direct);
}

GLXPixmap glXCreateGLXPixmapWithConfigSGIX(Display* dpy, GLXFBConfigSGIX config, Pixmap pixmap) {
    return glXCreatePixmap(dpy, config, pixmap, nullptr);
}

} // extern "C"
