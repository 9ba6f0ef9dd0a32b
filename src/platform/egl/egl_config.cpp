#include "platform/egl/egl_config.h"

#include <X11/Xutil.h>

#include <algorithm>
#include <tuple>

namespace swgl::platform::egl {

namespace {

// How eglChooseConfig compares a requested value with a config's (EGL 1.5 table 3.4).
enum class Match { AtLeast, Exact, Mask, Ignore };

struct AttributeRule {
    EGLint attribute;
    Match match;
    EGLint defaultValue; // what a list that does not name the attribute asks for
    EGLint (*value)(const Config&);
};

constexpr EGLint kSurfaceTypes = EGL_WINDOW_BIT | EGL_PBUFFER_BIT;
// Desktop OpenGL only, yet EGL_RENDERABLE_TYPE also carries EGL_OPENGL_ES_BIT: Debian's xscreensaver
// 6.06 hacks choose configs with EGL_RENDERABLE_TYPE EGL_OPENGL_ES_BIT (measured) and then bind
// EGL_OPENGL_API and draw with glBegin, which only works if such a config exists. No OpenGL ES context
// can be made (eglBindAPI(EGL_OPENGL_ES_API) fails), and EGL_CONFORMANT says OpenGL only.
constexpr EGLint kRenderableTypes = EGL_OPENGL_BIT | EGL_OPENGL_ES_BIT;
constexpr EGLint kConformantTypes = EGL_OPENGL_BIT;

EGLint colorBits(const Config& c) {
    return c.format.redBits + c.format.greenBits + c.format.blueBits + c.format.alphaBits;
}

// Every attribute of EGL 1.5 table 3.1 with its matching rule and default (table 3.4).
const AttributeRule kRules[] = {
    {EGL_BUFFER_SIZE, Match::AtLeast, 0, colorBits},
    {EGL_RED_SIZE, Match::AtLeast, 0, [](const Config& c) { return EGLint{c.format.redBits}; }},
    {EGL_GREEN_SIZE, Match::AtLeast, 0, [](const Config& c) { return EGLint{c.format.greenBits}; }},
    {EGL_BLUE_SIZE, Match::AtLeast, 0, [](const Config& c) { return EGLint{c.format.blueBits}; }},
    {EGL_LUMINANCE_SIZE, Match::AtLeast, 0, [](const Config&) { return EGLint{0}; }},
    {EGL_ALPHA_SIZE, Match::AtLeast, 0, [](const Config& c) { return EGLint{c.format.alphaBits}; }},
    {EGL_ALPHA_MASK_SIZE, Match::AtLeast, 0, [](const Config&) { return EGLint{0}; }},
    {EGL_BIND_TO_TEXTURE_RGB, Match::Exact, EGL_DONT_CARE, [](const Config&) { return EGLint{EGL_FALSE}; }},
    {EGL_BIND_TO_TEXTURE_RGBA, Match::Exact, EGL_DONT_CARE, [](const Config&) { return EGLint{EGL_FALSE}; }},
    {EGL_COLOR_BUFFER_TYPE, Match::Exact, EGL_RGB_BUFFER,
     [](const Config&) { return EGLint{EGL_RGB_BUFFER}; }},
    {EGL_CONFIG_CAVEAT, Match::Exact, EGL_DONT_CARE, [](const Config&) { return EGLint{EGL_NONE}; }},
    {EGL_CONFIG_ID, Match::Exact, EGL_DONT_CARE, [](const Config& c) { return EGLint{c.id}; }},
    {EGL_CONFORMANT, Match::Mask, 0, [](const Config&) { return kConformantTypes; }},
    {EGL_DEPTH_SIZE, Match::AtLeast, 0, [](const Config& c) { return EGLint{c.format.depthBits}; }},
    {EGL_LEVEL, Match::Exact, 0, [](const Config&) { return EGLint{0}; }},
    {EGL_MAX_PBUFFER_WIDTH, Match::Ignore, 0, [](const Config&) { return EGLint{kMaxPbufferSide}; }},
    {EGL_MAX_PBUFFER_HEIGHT, Match::Ignore, 0, [](const Config&) { return EGLint{kMaxPbufferSide}; }},
    {EGL_MAX_PBUFFER_PIXELS, Match::Ignore, 0,
     [](const Config&) { return EGLint{kMaxPbufferSide * kMaxPbufferSide}; }},
    // Swap intervals are recorded only: a software pipeline has no vertical blank to wait for.
    {EGL_MAX_SWAP_INTERVAL, Match::Exact, EGL_DONT_CARE, [](const Config&) { return EGLint{1}; }},
    {EGL_MIN_SWAP_INTERVAL, Match::Exact, EGL_DONT_CARE, [](const Config&) { return EGLint{0}; }},
    // X drawing into the window is overwritten by the next swap: not natively renderable.
    {EGL_NATIVE_RENDERABLE, Match::Exact, EGL_DONT_CARE, [](const Config&) { return EGLint{EGL_FALSE}; }},
    {EGL_NATIVE_VISUAL_ID, Match::Ignore, 0,
     [](const Config& c) { return static_cast<EGLint>(c.format.visualId); }},
    {EGL_NATIVE_VISUAL_TYPE, Match::Exact, EGL_DONT_CARE,
     [](const Config& c) { return EGLint{c.visualClass}; }},
    {EGL_RENDERABLE_TYPE, Match::Mask, EGL_OPENGL_ES_BIT, [](const Config&) { return kRenderableTypes; }},
    {EGL_SAMPLE_BUFFERS, Match::AtLeast, 0, [](const Config&) { return EGLint{0}; }},
    {EGL_SAMPLES, Match::AtLeast, 0, [](const Config&) { return EGLint{0}; }},
    {EGL_STENCIL_SIZE, Match::AtLeast, 0, [](const Config& c) { return EGLint{c.format.stencilBits}; }},
    {EGL_SURFACE_TYPE, Match::Mask, EGL_WINDOW_BIT, [](const Config&) { return kSurfaceTypes; }},
    {EGL_TRANSPARENT_TYPE, Match::Exact, EGL_NONE, [](const Config&) { return EGLint{EGL_NONE}; }},
    {EGL_TRANSPARENT_RED_VALUE, Match::Exact, EGL_DONT_CARE, [](const Config&) { return EGLint{0}; }},
    {EGL_TRANSPARENT_GREEN_VALUE, Match::Exact, EGL_DONT_CARE, [](const Config&) { return EGLint{0}; }},
    {EGL_TRANSPARENT_BLUE_VALUE, Match::Exact, EGL_DONT_CARE, [](const Config&) { return EGLint{0}; }},
    // EGL_MATCH_NATIVE_PIXMAP is only a selection criterion; we have no pixmap surfaces to match.
    {EGL_MATCH_NATIVE_PIXMAP, Match::Ignore, EGL_NONE, nullptr},
};

const AttributeRule* findRule(EGLint attribute) {
    for (const AttributeRule& rule : kRules)
        if (rule.attribute == attribute) return &rule;
    return nullptr;
}

bool usableVisual(const XVisualInfo& info) {
    return info.c_class == TrueColor && info.depth == 24 && info.red_mask == 0xff0000 &&
           info.green_mask == 0x00ff00 && info.blue_mask == 0x0000ff;
}

void addVisualConfigs(ConfigList& configs, const XVisualInfo& info, int screen) {
    for (bool withDepth : {true, false}) {
        auto config = std::make_unique<Config>();
        config->id = static_cast<int>(configs.size()) + 1;
        config->visualClass = info.c_class;
        config->format.id = config->id;
        config->format.screen = screen;
        config->format.visualId = info.visualid;
        config->format.visual = info.visual;
        config->format.visualDepth = info.depth;
        config->format.depthBits = withDepth ? 24 : 0;
        config->format.stencilBits = withDepth ? 8 : 0;
        config->format.doubleBuffer = true;
        configs.push_back(std::move(config));
    }
}

// The requested value of every rule, defaults filled in; false for an unknown attribute.
bool readRequest(const EGLint* attribList, std::vector<EGLint>& requested) {
    for (const AttributeRule& rule : kRules)
        requested.push_back(rule.defaultValue);
    for (const EGLint* pair = attribList; pair && pair[0] != EGL_NONE; pair += 2) {
        const AttributeRule* rule = findRule(pair[0]);
        if (!rule) return false;
        requested[rule - kRules] = pair[1];
    }
    return true;
}

bool matches(const Config& config, const std::vector<EGLint>& requested) {
    const size_t idIndex = findRule(EGL_CONFIG_ID) - kRules;
    // A config id names one config; every other attribute is then ignored (EGL 1.5 section 3.4.1.2).
    if (requested[idIndex] != EGL_DONT_CARE) return requested[idIndex] == config.id;
    for (size_t i = 0; i < std::size(kRules); ++i) {
        const AttributeRule& rule = kRules[i];
        const EGLint wanted = requested[i];
        if (wanted == EGL_DONT_CARE || rule.match == Match::Ignore) continue;
        const EGLint have = rule.value(config);
        if (rule.match == Match::AtLeast && have < wanted) return false;
        if (rule.match == Match::Exact && have != wanted) return false;
        if (rule.match == Match::Mask && (have & wanted) != wanted) return false;
    }
    return true;
}

} // namespace

ConfigList buildConfigs(Display* display, int screen) {
    XVisualInfo pattern{};
    pattern.screen = screen;
    int count = 0;
    XVisualInfo* visuals = XGetVisualInfo(display, VisualScreenMask, &pattern, &count);
    ConfigList configs;
    const VisualID defaultVisual = XVisualIDFromVisual(DefaultVisual(display, screen));
    for (int pass = 0; pass < 2; ++pass) // the default visual's configs get the lowest ids
        for (int i = 0; i < count; ++i)
            if (usableVisual(visuals[i]) && (visuals[i].visualid == defaultVisual) == (pass == 0))
                addVisualConfigs(configs, visuals[i], screen);
    if (visuals) XFree(visuals);
    return configs;
}

bool configAttribute(const Config& config, EGLint attribute, EGLint* value) {
    const AttributeRule* rule = findRule(attribute);
    if (!rule || !rule->value) return false;
    *value = rule->value(config);
    return true;
}

std::vector<const Config*> chooseConfigs(const ConfigList& configs, const EGLint* attribList, bool* valid) {
    std::vector<EGLint> requested;
    *valid = readRequest(attribList, requested);
    std::vector<const Config*> chosen;
    if (!*valid) return chosen;
    for (const auto& config : configs)
        if (matches(*config, requested)) chosen.push_back(config.get());
    // Table 3.5: every config has the same caveat, colour type and colour/buffer/sample sizes, so
    // the order comes from smaller depth, then smaller stencil, then the config id.
    std::sort(chosen.begin(), chosen.end(), [](const Config* a, const Config* b) {
        return std::tie(a->format.depthBits, a->format.stencilBits, a->id) <
               std::tie(b->format.depthBits, b->format.stencilBits, b->id);
    });
    return chosen;
}

} // namespace swgl::platform::egl
