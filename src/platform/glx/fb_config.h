#pragma once
// GLX framebuffer configurations: what a drawable of ours can hold (RGBA8 colour, optional 24-bit depth
// with 8-bit stencil, single or double buffered) paired with an X visual of the screen that can show it.
// The table is built from XGetVisualInfo; choosing and sorting follow GLX 1.4 section 3.3.3.

#include <GL/glx.h>

#include <memory>
#include <vector>

// The handle type glx.h declares opaquely; GLXFBConfig points at one of these.
struct __GLXFBConfigRec {
    int id = 0; // GLX_FBCONFIG_ID
    int screen = 0;
    VisualID visualId = 0;
    Visual* visual = nullptr; // owned by the Display, valid while it is open
    int visualDepth = 24;
    int redBits = 8, greenBits = 8, blueBits = 8, alphaBits = 8;
    int depthBits = 24, stencilBits = 8;
    int accumBits = 0; // each of GLX_ACCUM_{RED,GREEN,BLUE,ALPHA}_SIZE: 0 or 16
    bool doubleBuffer = true;
};

namespace swgl::platform::glx {

using Config = __GLXFBConfigRec;
using ConfigList = std::vector<std::unique_ptr<Config>>;

// The configs of one screen: for every TrueColor 24/32-bit visual format, single/double buffered x
// alpha 8/0 x depth-stencil 24/8 or none, then each of those again with a 16-bit accumulation buffer
// (GLX_SLOW_CONFIG, as Mesa's llvmpipe offers them). Identical visuals are handed out one per config, so that
// a visual names its config (as a server with GLX does); where there are too few, configs share one.
ConfigList buildScreenConfigs(Display* display, int screen);

// glXGetFBConfigAttrib's work: false for an attribute configs do not have (GLX_BAD_ATTRIBUTE).
bool configAttribute(const Config& config, int attribute, int* value);

// glXChooseFBConfig's work over `configs`: the matches in GLX 1.4 table 3.4 order. `attribList` is
// the GLX 1.3 list of (attribute, value) pairs; `valid` is cleared for an unknown attribute.
std::vector<const Config*> chooseConfigs(const ConfigList& configs, const int* attribList, bool* valid);

// glXChooseVisual's work: the one best config for a GLX 1.2 attribute list (booleans without values),
// or nullptr when none matches or the list asks for colour index.
const Config* chooseVisualConfig(const ConfigList& configs, const int* attribList);

} // namespace swgl::platform::glx
