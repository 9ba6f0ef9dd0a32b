#pragma once
// EGL frame buffer configurations (EGL 1.5 section 3.4): RGBA8 colour with depth 24 + stencil 8 or no
// ancillary buffers, for window and pbuffer surfaces, OpenGL only. Each config carries the pixel format
// as a GLX config (the GLX drawable records and presenter are reused for EGL surfaces) and a real X
// TrueColor visual for EGL_NATIVE_VISUAL_ID.

// The GL core first: X11's macros (None, Always, ...) would break its enumerations.
#include "context/context.h"

#include "platform/glx/fb_config.h"

#include "platform/egl/egl_headers.h"

#include <memory>
#include <vector>

namespace swgl::platform::egl {

struct Config {
    int id = 0;          // EGL_CONFIG_ID, from 1
    int visualClass = 0; // EGL_NATIVE_VISUAL_TYPE: TrueColor
    glx::Config format;  // colour/depth/stencil sizes and the X visual
};

using ConfigList = std::vector<std::unique_ptr<Config>>;

// Pbuffers up to this size; larger requests fail with EGL_BAD_ALLOC (or are clamped with
// EGL_LARGEST_PBUFFER). 4096 x 4096 x (4 colour + 4 depth + 1 stencil bytes) is 151 MB.
inline constexpr int kMaxPbufferSide = 4096;

// The configs of `screen`: its default visual first (when it is 24-bit TrueColor), then every other
// 24-bit TrueColor visual with 8-bit channels, each with and without depth/stencil.
ConfigList buildConfigs(Display* display, int screen);

// eglGetConfigAttrib's work: false for an attribute configs do not have (EGL_BAD_ATTRIBUTE).
bool configAttribute(const Config& config, EGLint attribute, EGLint* value);

// eglChooseConfig's work (EGL 1.5 tables 3.4 and 3.5): the matches, best first. `valid` is cleared
// for an attribute that is not a config attribute (EGL_BAD_ATTRIBUTE).
std::vector<const Config*> chooseConfigs(const ConfigList& configs, const EGLint* attribList, bool* valid);

} // namespace swgl::platform::egl
