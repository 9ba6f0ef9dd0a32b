#include "platform/glx/fb_config.h"

#include <X11/Xutil.h>

#include <algorithm>
#include <bit>
#include <span>

namespace swgl::platform::glx {

namespace {

constexpr int kDontCare = static_cast<int>(GLX_DONT_CARE);
constexpr int kMaxPbufferSide = 16384; // the largest framebuffer we allocate, as OSMesa's limit
constexpr int kDrawableTypes = GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT;

// How glXChooseFBConfig compares a requested value with a config's (GLX 1.4 table 3.4).
enum class Match { Minimum, Exact, Mask, Ignore };

// Mesa's llvmpipe marks every config with an accumulation buffer GLX_SLOW_CONFIG (glxinfo on Xvfb),
// so that, caveats sorting first (GLX 1.4 table 3.5), a request without one never gets one.
int configCaveat(const Config& config) {
    return config.accumBits > 0 ? GLX_SLOW_CONFIG : GLX_NONE;
}

struct AttributeRule {
    int attribute;
    int (*value)(const Config&);
    Match match;
    int defaultRequest; // what glXChooseFBConfig assumes when the list does not name the attribute
};

const AttributeRule kAttributes[] = {
    {GLX_FBCONFIG_ID, [](const Config& c) { return c.id; }, Match::Exact, kDontCare},
    {GLX_BUFFER_SIZE, [](const Config& c) { return c.redBits + c.greenBits + c.blueBits + c.alphaBits; },
     Match::Minimum, 0},
    {GLX_LEVEL, [](const Config&) { return 0; }, Match::Exact, 0},
    {GLX_DOUBLEBUFFER, [](const Config& c) { return c.doubleBuffer ? 1 : 0; }, Match::Exact, kDontCare},
    {GLX_STEREO, [](const Config&) { return 0; }, Match::Exact, 0},
    {GLX_AUX_BUFFERS, [](const Config&) { return 0; }, Match::Minimum, 0},
    {GLX_RED_SIZE, [](const Config& c) { return c.redBits; }, Match::Minimum, 0},
    {GLX_GREEN_SIZE, [](const Config& c) { return c.greenBits; }, Match::Minimum, 0},
    {GLX_BLUE_SIZE, [](const Config& c) { return c.blueBits; }, Match::Minimum, 0},
    {GLX_ALPHA_SIZE, [](const Config& c) { return c.alphaBits; }, Match::Minimum, 0},
    {GLX_DEPTH_SIZE, [](const Config& c) { return c.depthBits; }, Match::Minimum, 0},
    {GLX_STENCIL_SIZE, [](const Config& c) { return c.stencilBits; }, Match::Minimum, 0},
    {GLX_ACCUM_RED_SIZE, [](const Config& c) { return c.accumBits; }, Match::Minimum, 0},
    {GLX_ACCUM_GREEN_SIZE, [](const Config& c) { return c.accumBits; }, Match::Minimum, 0},
    {GLX_ACCUM_BLUE_SIZE, [](const Config& c) { return c.accumBits; }, Match::Minimum, 0},
    {GLX_ACCUM_ALPHA_SIZE, [](const Config& c) { return c.accumBits; }, Match::Minimum, 0},
    {GLX_RENDER_TYPE, [](const Config&) { return static_cast<int>(GLX_RGBA_BIT); }, Match::Mask,
     GLX_RGBA_BIT},
    {GLX_DRAWABLE_TYPE, [](const Config&) { return kDrawableTypes; }, Match::Mask, GLX_WINDOW_BIT},
    {GLX_X_RENDERABLE, [](const Config&) { return 1; }, Match::Exact, kDontCare},
    {GLX_X_VISUAL_TYPE, [](const Config&) { return GLX_TRUE_COLOR; }, Match::Exact, kDontCare},
    {GLX_CONFIG_CAVEAT, [](const Config& c) { return configCaveat(c); }, Match::Exact, kDontCare},
    {GLX_TRANSPARENT_TYPE, [](const Config&) { return GLX_NONE; }, Match::Exact, GLX_NONE},
    {GLX_TRANSPARENT_INDEX_VALUE, [](const Config&) { return 0; }, Match::Exact, kDontCare},
    {GLX_TRANSPARENT_RED_VALUE, [](const Config&) { return 0; }, Match::Exact, kDontCare},
    {GLX_TRANSPARENT_GREEN_VALUE, [](const Config&) { return 0; }, Match::Exact, kDontCare},
    {GLX_TRANSPARENT_BLUE_VALUE, [](const Config&) { return 0; }, Match::Exact, kDontCare},
    {GLX_TRANSPARENT_ALPHA_VALUE, [](const Config&) { return 0; }, Match::Exact, kDontCare},
    {GLX_MAX_PBUFFER_WIDTH, [](const Config&) { return kMaxPbufferSide; }, Match::Ignore, 0},
    {GLX_MAX_PBUFFER_HEIGHT, [](const Config&) { return kMaxPbufferSide; }, Match::Ignore, 0},
    {GLX_MAX_PBUFFER_PIXELS, [](const Config&) { return kMaxPbufferSide * kMaxPbufferSide; }, Match::Ignore,
     0},
    {GLX_VISUAL_ID, [](const Config& c) { return static_cast<int>(c.visualId); }, Match::Ignore, 0},
    {GLX_SCREEN, [](const Config& c) { return c.screen; }, Match::Ignore, 0},
    {GLX_SAMPLE_BUFFERS, [](const Config&) { return 0; }, Match::Minimum, 0},
    {GLX_SAMPLES, [](const Config&) { return 0; }, Match::Minimum, 0},
    // Not advertised; answered so that lists naming it (GLUT_SRGB, GLFW) match honestly.
    {GLX_FRAMEBUFFER_SRGB_CAPABLE_ARB, [](const Config&) { return 0; }, Match::Exact, kDontCare},
};

const AttributeRule* findRule(int attribute) {
    for (const AttributeRule& rule : kAttributes)
        if (rule.attribute == attribute) return &rule;
    return nullptr;
}

// One requested value per attribute of kAttributes, in table order.
struct Request {
    int values[std::size(kAttributes)];

    int& operator[](int attribute) { return values[findRule(attribute) - kAttributes]; }
    int operator[](int attribute) const { return values[findRule(attribute) - kAttributes]; }
};

Request defaultRequest() {
    Request request{};
    for (size_t i = 0; i < std::size(kAttributes); ++i)
        request.values[i] = kAttributes[i].defaultRequest;
    return request;
}

bool matches(const Config& config, const Request& request) {
    if (request[GLX_FBCONFIG_ID] != kDontCare) return config.id == request[GLX_FBCONFIG_ID];
    for (size_t i = 0; i < std::size(kAttributes); ++i) {
        const int wanted = request.values[i];
        const int have = kAttributes[i].value(config);
        if (wanted == kDontCare) continue;
        switch (kAttributes[i].match) {
        case Match::Minimum:
            if (have < wanted) return false;
            break;
        case Match::Exact:
            if (have != wanted) return false;
            break;
        case Match::Mask:
            if ((have & wanted) != wanted) return false;
            break;
        case Match::Ignore:
            break;
        }
    }
    return true;
}

// The colour bits GLX 1.4 table 3.5 sorts by: the components the request asks for (value > 0).
int requestedColorBits(const Config& config, const Request& request) {
    int bits = 0;
    auto add = [&](int attribute, int configBits) {
        const int wanted = request[attribute];
        if (wanted != kDontCare && wanted > 0) bits += configBits;
    };
    add(GLX_RED_SIZE, config.redBits);
    add(GLX_GREEN_SIZE, config.greenBits);
    add(GLX_BLUE_SIZE, config.blueBits);
    add(GLX_ALPHA_SIZE, config.alphaBits);
    return bits;
}

// GLX 1.4 table 3.5: no caveat before GLX_SLOW_CONFIG, more requested colour bits, smaller buffer,
// single before double buffered, more depth bits, fewer stencil bits, more accumulation bits; the
// config id last so that the order is total.
bool sortsBefore(const Config& a, const Config& b, const Request& request, bool preferNoDepth) {
    if (configCaveat(a) != configCaveat(b)) return configCaveat(a) == GLX_NONE;
    const int colorA = requestedColorBits(a, request), colorB = requestedColorBits(b, request);
    if (colorA != colorB) return colorA > colorB;
    const int bufferA = a.redBits + a.greenBits + a.blueBits + a.alphaBits;
    const int bufferB = b.redBits + b.greenBits + b.blueBits + b.alphaBits;
    if (bufferA != bufferB) return bufferA < bufferB;
    if (a.doubleBuffer != b.doubleBuffer) return !a.doubleBuffer;
    if (a.depthBits != b.depthBits)
        return preferNoDepth ? a.depthBits < b.depthBits : a.depthBits > b.depthBits;
    if (a.stencilBits != b.stencilBits) return a.stencilBits < b.stencilBits;
    if (a.accumBits != b.accumBits) return a.accumBits > b.accumBits;
    return a.id < b.id;
}

std::vector<const Config*> sortedMatches(const ConfigList& configs, const Request& request,
                                         bool preferNoDepth) {
    std::vector<const Config*> result;
    for (const auto& config : configs)
        if (matches(*config, request)) result.push_back(config.get());
    std::sort(result.begin(), result.end(),
              [&](const Config* a, const Config* b) { return sortsBefore(*a, *b, request, preferNoDepth); });
    return result;
}

bool isUsableVisual(const XVisualInfo& info) {
    // 8 bits per channel TrueColor: the pixel layout our presenter writes (see presenter.cpp).
    return info.c_class == TrueColor && (info.depth == 24 || info.depth == 32) &&
           std::popcount(info.red_mask) == 8 && std::popcount(info.green_mask) == 8 &&
           std::popcount(info.blue_mask) == 8;
}

struct Variant {
    bool doubleBuffer;
    int alphaBits, depthBits, stencilBits;
};

// The default config of a visual comes first: it is the one a visual no config owns reports.
constexpr Variant kVariants[] = {
    {true, 8, 24, 8}, {false, 8, 24, 8}, {true, 0, 24, 8}, {false, 0, 24, 8},
    {true, 8, 0, 0},  {false, 8, 0, 0},  {true, 0, 0, 0},  {false, 0, 0, 0},
};

// Mesa 22 keeps every accumulation buffer at 16 bits a channel (llvmpipe's configs on Xvfb report
// 16/16/16/16 and nothing else).
constexpr int kAccumBits = 16;

// The variants with `accumBits` for the screen's visuals of `depth`; `firstVisual` is how many of
// those visuals earlier calls gave out, so the accumulation configs get visuals of their own.
void addConfigsOfDepth(ConfigList& configs, std::span<const XVisualInfo> visuals, int screen, int depth,
                       int accumBits, size_t firstVisual) {
    std::vector<const XVisualInfo*> candidates;
    for (const XVisualInfo& info : visuals)
        if (isUsableVisual(info) && info.depth == depth) candidates.push_back(&info);
    if (candidates.empty()) return;
    for (size_t i = 0; i < std::size(kVariants); ++i) {
        const XVisualInfo& info = *candidates[(firstVisual + i) % candidates.size()];
        auto config = std::make_unique<Config>();
        config->id = screen * 0x100 + static_cast<int>(configs.size()) + 1;
        config->screen = screen;
        config->visualId = info.visualid;
        config->visual = info.visual;
        config->visualDepth = info.depth;
        config->doubleBuffer = kVariants[i].doubleBuffer;
        config->alphaBits = kVariants[i].alphaBits;
        config->depthBits = kVariants[i].depthBits;
        config->stencilBits = kVariants[i].stencilBits;
        config->accumBits = accumBits;
        configs.push_back(std::move(config));
    }
}

} // namespace

ConfigList buildScreenConfigs(Display* display, int screen) {
    XVisualInfo pattern{};
    pattern.screen = screen;
    int count = 0;
    XVisualInfo* visuals = XGetVisualInfo(display, VisualScreenMask, &pattern, &count);
    ConfigList configs;
    if (!visuals) return configs;
    // The screen's default visual first, so that the first config of depth 24 is the default visual.
    std::vector<XVisualInfo> ordered(visuals, visuals + count);
    const VisualID defaultVisual = XVisualIDFromVisual(DefaultVisual(display, screen));
    std::stable_partition(ordered.begin(), ordered.end(),
                          [&](const XVisualInfo& info) { return info.visualid == defaultVisual; });
    // The configs without an accumulation buffer keep the ids and visuals they had before there were
    // any with one.
    addConfigsOfDepth(configs, ordered, screen, 24, 0, 0);
    addConfigsOfDepth(configs, ordered, screen, 32, 0, 0);
    addConfigsOfDepth(configs, ordered, screen, 24, kAccumBits, std::size(kVariants));
    addConfigsOfDepth(configs, ordered, screen, 32, kAccumBits, std::size(kVariants));
    XFree(visuals);
    return configs;
}

bool configAttribute(const Config& config, int attribute, int* value) {
    const AttributeRule* rule = findRule(attribute);
    if (!rule) return false;
    *value = rule->value(config);
    return true;
}

std::vector<const Config*> chooseConfigs(const ConfigList& configs, const int* attribList, bool* valid) {
    *valid = true;
    Request request = defaultRequest();
    for (const int* attrib = attribList; attrib && attrib[0] != None; attrib += 2) {
        if (!findRule(attrib[0])) {
            *valid = false;
            return {};
        }
        request[attrib[0]] = attrib[1];
    }
    return sortedMatches(configs, request, false);
}

const Config* chooseVisualConfig(const ConfigList& configs, const int* attribList) {
    // GLX 1.2 section 3.2.2: booleans stand alone; GLX_DOUBLEBUFFER absent means single buffered;
    // without GLX_RGBA the list asks for colour index, which we do not have.
    Request request = defaultRequest();
    request[GLX_DOUBLEBUFFER] = 0;
    bool rgba = false;
    for (const int* attrib = attribList; attrib && attrib[0] != None; ++attrib) {
        switch (attrib[0]) {
        case GLX_USE_GL:
            break;
        case GLX_RGBA:
            rgba = true;
            break;
        case GLX_DOUBLEBUFFER:
            request[GLX_DOUBLEBUFFER] = 1;
            break;
        case GLX_STEREO:
            request[GLX_STEREO] = 1;
            break;
        default:
            if (!findRule(attrib[0])) return nullptr; // an unknown attribute
            request[attrib[0]] = attrib[1];
            ++attrib;
            break;
        }
    }
    if (!rgba) return nullptr;
    // "If zero is specified [for GLX_DEPTH_SIZE], visuals with no depth buffer are preferred."
    const std::vector<const Config*> found = sortedMatches(configs, request, request[GLX_DEPTH_SIZE] == 0);
    return found.empty() ? nullptr : found.front();
}

} // namespace swgl::platform::glx
