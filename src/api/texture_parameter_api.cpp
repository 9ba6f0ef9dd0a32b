// glTexParameter, glTexEnv and their queries, and glGetTexLevelParameter (GL 1.5 sections 3.8.4,
// 3.8.13, 6.1.4) for GL_TEXTURE_1D and GL_TEXTURE_2D and the environment (and LOD bias) of unit 0. Scalar and
// vector forms share one path over float values; integer colours are normalized as section 2.14 says (i /
// (2^31 - 1)).

#include "api/enum_parameter.h"
#include "context/submit.h"
#include "context/texture_binding.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <initializer_list>

using namespace swgl;
using namespace swgl::context;

namespace {

using Values = std::array<float, 4>;

float clamp01(float value) {
    return std::isnan(value) ? 0.0f : std::clamp(value, 0.0f, 1.0f);
}
float normalizedInt(GLint value) {
    return static_cast<float>((2.0 * value + 1.0) / 4294967295.0);
}
GLint toNormalizedInt(float value) {
    return static_cast<GLint>(std::lround(static_cast<double>(clamp01(value)) * INT_MAX));
}

bool isMinFilter(GLenum filter) {
    constexpr GLenum kFilters[] = {GL_NEAREST,
                                   GL_LINEAR,
                                   GL_NEAREST_MIPMAP_NEAREST,
                                   GL_LINEAR_MIPMAP_NEAREST,
                                   GL_NEAREST_MIPMAP_LINEAR,
                                   GL_LINEAR_MIPMAP_LINEAR};
    return std::find(std::begin(kFilters), std::end(kFilters), filter) != std::end(kFilters);
}

bool isWrapMode(GLenum wrap) {
    constexpr GLenum kModes[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER,
                                 GL_MIRRORED_REPEAT};
    return std::find(std::begin(kModes), std::end(kModes), wrap) != std::end(kModes);
}

bool isEnvMode(GLenum mode) {
    return mode == GL_MODULATE || mode == GL_REPLACE || mode == GL_DECAL || mode == GL_BLEND ||
           mode == GL_ADD || mode == GL_COMBINE;
}

bool isOneOf(GLenum value, std::initializer_list<GLenum> accepted) {
    return std::find(accepted.begin(), accepted.end(), value) != accepted.end();
}
bool isAlphaCombineFunction(GLenum function) {
    return isOneOf(function, {GL_REPLACE, GL_MODULATE, GL_ADD, GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT});
}
bool isRgbCombineFunction(GLenum function) {
    return isAlphaCombineFunction(function) || function == GL_DOT3_RGB || function == GL_DOT3_RGBA;
}
// GL_TEXTURE0 is the crossbar's name (GL 1.4) for unit 0's texture, the only unit.
bool isCombineSource(GLenum source) {
    return isOneOf(source, {GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS, GL_TEXTURE0});
}
bool isAlphaOperand(GLenum operand) {
    return operand == GL_SRC_ALPHA || operand == GL_ONE_MINUS_SRC_ALPHA;
}
bool isRgbOperand(GLenum operand) {
    return isAlphaOperand(operand) || operand == GL_SRC_COLOR || operand == GL_ONE_MINUS_SRC_COLOR;
}

// GL_COMBINE's enum-valued parameters (table 6.19): one row per pname, read by glTexEnv and glGetTexEnv.
struct CombineEnumParameter {
    GLenum pname;
    GLenum& (*field)(TexEnvCombineState&);
    bool (*accept)(GLenum);
};
// clang-format off
constexpr CombineEnumParameter kCombineEnumParameters[] = {
    {GL_COMBINE_RGB, [](TexEnvCombineState& c) -> GLenum& { return c.rgbFunction; }, isRgbCombineFunction},
    {GL_COMBINE_ALPHA, [](TexEnvCombineState& c) -> GLenum& { return c.alphaFunction; }, isAlphaCombineFunction},
    {GL_SOURCE0_RGB, [](TexEnvCombineState& c) -> GLenum& { return c.rgbSource[0]; }, isCombineSource},
    {GL_SOURCE1_RGB, [](TexEnvCombineState& c) -> GLenum& { return c.rgbSource[1]; }, isCombineSource},
    {GL_SOURCE2_RGB, [](TexEnvCombineState& c) -> GLenum& { return c.rgbSource[2]; }, isCombineSource},
    {GL_SOURCE0_ALPHA, [](TexEnvCombineState& c) -> GLenum& { return c.alphaSource[0]; }, isCombineSource},
    {GL_SOURCE1_ALPHA, [](TexEnvCombineState& c) -> GLenum& { return c.alphaSource[1]; }, isCombineSource},
    {GL_SOURCE2_ALPHA, [](TexEnvCombineState& c) -> GLenum& { return c.alphaSource[2]; }, isCombineSource},
    {GL_OPERAND0_RGB, [](TexEnvCombineState& c) -> GLenum& { return c.rgbOperand[0]; }, isRgbOperand},
    {GL_OPERAND1_RGB, [](TexEnvCombineState& c) -> GLenum& { return c.rgbOperand[1]; }, isRgbOperand},
    {GL_OPERAND2_RGB, [](TexEnvCombineState& c) -> GLenum& { return c.rgbOperand[2]; }, isRgbOperand},
    {GL_OPERAND0_ALPHA, [](TexEnvCombineState& c) -> GLenum& { return c.alphaOperand[0]; }, isAlphaOperand},
    {GL_OPERAND1_ALPHA, [](TexEnvCombineState& c) -> GLenum& { return c.alphaOperand[1]; }, isAlphaOperand},
    {GL_OPERAND2_ALPHA, [](TexEnvCombineState& c) -> GLenum& { return c.alphaOperand[2]; }, isAlphaOperand},
};
// clang-format on

const CombineEnumParameter* findCombineEnumParameter(GLenum pname) {
    for (const CombineEnumParameter& parameter : kCombineEnumParameters)
        if (parameter.pname == pname) return &parameter;
    return nullptr;
}

// GL_RGB_SCALE and GL_ALPHA_SCALE: 1, 2 or 4, anything else GL_INVALID_VALUE (section 3.8.13).
float* combineScale(TexEnvCombineState& combine, GLenum pname) {
    return pname == GL_RGB_SCALE     ? &combine.rgbScale
           : pname == GL_ALPHA_SCALE ? &combine.alphaScale
                                     : nullptr;
}

// Stores an enum-valued parameter if `accept` takes it.
bool setEnum(Context& ctx, GLenum& field, float value, bool (*accept)(GLenum)) {
    const GLenum name = api::enumParameter(value);
    if (!accept(name)) return setError(ctx, GL_INVALID_ENUM), false;
    field = name;
    return true;
}

// GL_TEXTURE_BASE_LEVEL and GL_TEXTURE_MAX_LEVEL: a negative level is GL_INVALID_VALUE (GL 1.5 section
// 3.8.4); a fraction rounds to the nearest level, as Mesa stores it.
bool setLevel(Context& ctx, int& field, float value) {
    if (!(value >= 0.0f)) return setError(ctx, GL_INVALID_VALUE), false;
    field = static_cast<int>(std::lround(std::min(value, 1.0e6f)));
    return true;
}

void texParameter(Context& ctx, GLenum target, GLenum pname, const Values& values, bool isVector) {
    if (rejectInsideBeginEnd(ctx)) return;
    if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return setError(ctx, GL_INVALID_ENUM);
    TextureObject& texture = boundTexture(ctx, target);
    bool stored = true;
    switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
        stored = setEnum(ctx, texture.minFilter, values[0], isMinFilter);
        break;
    case GL_TEXTURE_MAG_FILTER:
        stored = setEnum(ctx, texture.magFilter, values[0],
                         [](GLenum f) { return f == GL_NEAREST || f == GL_LINEAR; });
        break;
    case GL_TEXTURE_WRAP_S:
        stored = setEnum(ctx, texture.wrapS, values[0], isWrapMode);
        break;
    case GL_TEXTURE_WRAP_T:
        stored = setEnum(ctx, texture.wrapT, values[0], isWrapMode);
        break;
    case GL_TEXTURE_WRAP_R:
        stored = setEnum(ctx, texture.wrapR, values[0], isWrapMode);
        break;
    case GL_TEXTURE_PRIORITY:
        texture.priority = clamp01(values[0]);
        break;
    case GL_TEXTURE_BORDER_COLOR:
        if (!isVector) return setError(ctx, GL_INVALID_ENUM);
        for (int c = 0; c < 4; ++c)
            texture.borderColor[c] = clamp01(values[c]);
        break;
    case GL_TEXTURE_BASE_LEVEL:
        stored = setLevel(ctx, texture.baseLevel, values[0]);
        break;
    case GL_TEXTURE_MAX_LEVEL:
        stored = setLevel(ctx, texture.maxLevel, values[0]);
        break;
    case GL_TEXTURE_MIN_LOD:
        texture.minLod = values[0];
        break;
    case GL_TEXTURE_MAX_LOD:
        texture.maxLod = values[0];
        break;
    case GL_TEXTURE_LOD_BIAS:
        texture.lodBias = values[0];
        break;
    default:
        return setError(ctx, GL_INVALID_ENUM);
    }
    if (stored) ctx.dirty |= kDirtyTexture;
}

void texEnv(Context& ctx, GLenum target, GLenum pname, const Values& values, bool isVector) {
    if (rejectInsideBeginEnd(ctx)) return;
    if (target == GL_TEXTURE_FILTER_CONTROL) { // GL 1.4 section 3.8.13
        if (pname != GL_TEXTURE_LOD_BIAS) return setError(ctx, GL_INVALID_ENUM);
        ctx.texture.lodBias = values[0];
        ctx.dirty |= kDirtyTexture;
        return;
    }
    if (target != GL_TEXTURE_ENV) return setError(ctx, GL_INVALID_ENUM);
    if (pname == GL_TEXTURE_ENV_MODE) {
        if (!setEnum(ctx, ctx.texture.envMode, values[0], isEnvMode)) return;
    } else if (const CombineEnumParameter* parameter = findCombineEnumParameter(pname)) {
        if (!setEnum(ctx, parameter->field(ctx.texture.combine), values[0], parameter->accept)) return;
    } else if (float* scale = combineScale(ctx.texture.combine, pname)) {
        if (values[0] != 1.0f && values[0] != 2.0f && values[0] != 4.0f)
            return setError(ctx, GL_INVALID_VALUE);
        *scale = values[0];
    } else if (pname == GL_TEXTURE_ENV_COLOR && isVector) {
        ctx.texture.envColor = {clamp01(values[0]), clamp01(values[1]), clamp01(values[2]),
                                clamp01(values[3])};
    } else {
        return setError(ctx, GL_INVALID_ENUM);
    }
    ctx.dirty |= kDirtyTexture;
}

Values fromFloats(const GLfloat* params, int count) {
    Values values{};
    for (int i = 0; params && i < count; ++i)
        values[i] = params[i];
    return values;
}

// Integer parameters: colours normalized, everything else (enums, priority) taken as the number.
Values fromInts(const GLint* params, bool isColor) {
    Values values{};
    for (int i = 0; params && i < (isColor ? 4 : 1); ++i)
        values[i] = isColor ? normalizedInt(params[i]) : static_cast<float>(params[i]);
    return values;
}

// What a query reads: how many values, whether they are a colour, and the values as floats.
struct QueryResult {
    int count = 0;
    bool isColor = false;
    Values values{};
};

QueryResult queryTexParameter(const TextureObject& texture, GLenum pname) {
    const auto one = [](float value) { return QueryResult{1, false, {value, 0, 0, 0}}; };
    switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
        return one(static_cast<float>(texture.minFilter));
    case GL_TEXTURE_MAG_FILTER:
        return one(static_cast<float>(texture.magFilter));
    case GL_TEXTURE_WRAP_S:
        return one(static_cast<float>(texture.wrapS));
    case GL_TEXTURE_WRAP_T:
        return one(static_cast<float>(texture.wrapT));
    case GL_TEXTURE_WRAP_R:
        return one(static_cast<float>(texture.wrapR));
    case GL_TEXTURE_PRIORITY:
        return one(texture.priority);
    case GL_TEXTURE_RESIDENT:
        return one(1.0f);
    case GL_TEXTURE_BORDER_COLOR: {
        const float* c = texture.borderColor;
        return QueryResult{4, true, {c[0], c[1], c[2], c[3]}};
    }
    case GL_TEXTURE_BASE_LEVEL:
        return one(static_cast<float>(texture.baseLevel));
    case GL_TEXTURE_MAX_LEVEL:
        return one(static_cast<float>(texture.maxLevel));
    case GL_TEXTURE_MIN_LOD:
        return one(texture.minLod);
    case GL_TEXTURE_MAX_LOD:
        return one(texture.maxLod);
    case GL_TEXTURE_LOD_BIAS:
        return one(texture.lodBias);
    default:
        return {};
    }
}

QueryResult queryTexEnv(const Context& ctx, GLenum pname) {
    if (pname == GL_TEXTURE_ENV_MODE) return {1, false, {static_cast<float>(ctx.texture.envMode), 0, 0, 0}};
    TexEnvCombineState combine = ctx.texture.combine; // the table's fields are reached through a copy
    if (const CombineEnumParameter* parameter = findCombineEnumParameter(pname))
        return {1, false, {static_cast<float>(parameter->field(combine)), 0, 0, 0}};
    if (const float* scale = combineScale(combine, pname)) return {1, false, {*scale, 0, 0, 0}};
    if (pname == GL_TEXTURE_ENV_COLOR) {
        const Vec4& c = ctx.texture.envColor;
        return {4, true, {c.x, c.y, c.z, c.w}};
    }
    return {};
}

// Table 6.17: sizes are the 8 bits every channel is stored with, 0 for channels the format lacks (and
// for depth: there are no depth textures).
float channelSize(const TextureImage& image, GLenum pname) {
    using raster::TextureBaseFormat;
    const TextureBaseFormat base = image.baseFormat;
    const bool rgb = base == TextureBaseFormat::Rgb || base == TextureBaseFormat::Rgba;
    const bool alpha = base == TextureBaseFormat::Alpha || base == TextureBaseFormat::LuminanceAlpha ||
                       base == TextureBaseFormat::Rgba;
    const bool luminance = base == TextureBaseFormat::Luminance || base == TextureBaseFormat::LuminanceAlpha;
    switch (pname) {
    case GL_TEXTURE_RED_SIZE:
    case GL_TEXTURE_GREEN_SIZE:
    case GL_TEXTURE_BLUE_SIZE:
        return rgb ? 8.0f : 0.0f;
    case GL_TEXTURE_ALPHA_SIZE:
        return alpha ? 8.0f : 0.0f;
    case GL_TEXTURE_LUMINANCE_SIZE:
        return luminance ? 8.0f : 0.0f;
    case GL_TEXTURE_INTENSITY_SIZE:
        return base == TextureBaseFormat::Intensity ? 8.0f : 0.0f;
    case GL_TEXTURE_DEPTH_SIZE:   // GL 1.4: no depth texture formats here
    case GL_TEXTURE_STENCIL_SIZE: // beyond GL 1.5, but Mesa answers it whatever the version (piglit asks)
        return 0.0f;
    default:
        return -1.0f;
    }
}

QueryResult queryLevelParameter(const TextureImage& image, GLenum pname) {
    const auto one = [](float value) { return QueryResult{1, false, {value, 0, 0, 0}}; };
    switch (pname) {
    case GL_TEXTURE_WIDTH:
        return one(static_cast<float>(image.width));
    case GL_TEXTURE_HEIGHT:
        return one(static_cast<float>(image.height));
    case GL_TEXTURE_BORDER:
        return one(0.0f);
    case GL_TEXTURE_INTERNAL_FORMAT:
        return one(static_cast<float>(image.internalFormat));
    case GL_TEXTURE_COMPRESSED: // GL 1.3: every image is kept uncompressed, even a generic compressed one
        return one(0.0f);
    default: {
        const float size = channelSize(image, pname);
        return size < 0.0f ? QueryResult{} : one(image.defined() ? size : 0.0f);
    }
    }
}

// Writes a query's values as floats or as integers (colours normalized to the integer range).
void writeResult(const QueryResult& result, GLfloat* floats, GLint* ints) {
    for (int i = 0; i < result.count; ++i) {
        if (floats) floats[i] = result.values[i];
        if (ints)
            ints[i] =
                result.isColor ? toNormalizedInt(result.values[i]) : static_cast<GLint>(result.values[i]);
    }
}

void getTexParameter(GLenum target, GLenum pname, GLfloat* floats, GLint* ints) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return setError(ctx, GL_INVALID_ENUM);
        const QueryResult result = queryTexParameter(boundTexture(ctx, target), pname);
        if (result.count == 0) return setError(ctx, GL_INVALID_ENUM);
        writeResult(result, floats, ints);
    });
}

void getTexEnv(GLenum target, GLenum pname, GLfloat* floats, GLint* ints) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        QueryResult result;
        if (target == GL_TEXTURE_ENV) result = queryTexEnv(ctx, pname);
        if (target == GL_TEXTURE_FILTER_CONTROL && pname == GL_TEXTURE_LOD_BIAS)
            result = {1, false, {ctx.texture.lodBias, 0, 0, 0}};
        if (result.count == 0) return setError(ctx, GL_INVALID_ENUM);
        writeResult(result, floats, ints);
    });
}

void getTexLevelParameter(GLenum target, GLint level, GLenum pname, GLfloat* floats, GLint* ints) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        const TextureObject* texture = nullptr;
        switch (target) {
        case GL_TEXTURE_1D:
        case GL_TEXTURE_2D:
            texture = &boundTexture(ctx, target);
            break;
        case GL_PROXY_TEXTURE_1D:
            texture = &ctx.proxyTexture1D;
            break;
        case GL_PROXY_TEXTURE_2D:
            texture = &ctx.proxyTexture2D;
            break;
        default:
            return setError(ctx, GL_INVALID_ENUM);
        }
        if (level < 0 || level >= kMaxTextureLevels) return setError(ctx, GL_INVALID_VALUE);
        const TextureImage& image = texture->levels[level];
        const QueryResult result = queryLevelParameter(image, pname);
        if (result.count == 0) return setError(ctx, GL_INVALID_ENUM);
        writeResult(result, floats, ints);
    });
}

} // namespace

extern "C" {

void glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
    submit([=](Context& ctx) { texParameter(ctx, target, pname, {param, 0, 0, 0}, false); });
}
void glTexParameteri(GLenum target, GLenum pname, GLint param) {
    submit([=](Context& ctx) {
        texParameter(ctx, target, pname, {static_cast<float>(param), 0, 0, 0}, false);
    });
}
void glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
    const Values values = fromFloats(params, pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1);
    submit([=](Context& ctx) { texParameter(ctx, target, pname, values, true); });
}
void glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
    const Values values = fromInts(params, pname == GL_TEXTURE_BORDER_COLOR);
    submit([=](Context& ctx) { texParameter(ctx, target, pname, values, true); });
}
void glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
    getTexParameter(target, pname, params, nullptr);
}
void glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
    getTexParameter(target, pname, nullptr, params);
}

void glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
    submit([=](Context& ctx) { texEnv(ctx, target, pname, {param, 0, 0, 0}, false); });
}
void glTexEnvi(GLenum target, GLenum pname, GLint param) {
    submit([=](Context& ctx) { texEnv(ctx, target, pname, {static_cast<float>(param), 0, 0, 0}, false); });
}
void glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
    const Values values = fromFloats(params, pname == GL_TEXTURE_ENV_COLOR ? 4 : 1);
    submit([=](Context& ctx) { texEnv(ctx, target, pname, values, true); });
}
void glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
    const Values values = fromInts(params, pname == GL_TEXTURE_ENV_COLOR);
    submit([=](Context& ctx) { texEnv(ctx, target, pname, values, true); });
}
void glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
    getTexEnv(target, pname, params, nullptr);
}
void glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
    getTexEnv(target, pname, nullptr, params);
}

void glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* params) {
    getTexLevelParameter(target, level, pname, params, nullptr);
}
void glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
    getTexLevelParameter(target, level, pname, nullptr, params);
}

} // extern "C"
