#include "context/derive_texture.h"

#include "context/base_format_texel.h"
#include "context/context.h"
#include "context/texture_binding.h"

#include <GL/glext.h>

#include <algorithm>
#include <cmath>

namespace swgl::context {

namespace {

raster::TextureWrap toWrap(GLenum wrap) {
    switch (wrap) {
    case GL_CLAMP:
        return raster::TextureWrap::Clamp;
    case GL_CLAMP_TO_EDGE:
        return raster::TextureWrap::ClampToEdge;
    case GL_CLAMP_TO_BORDER:
        return raster::TextureWrap::ClampToBorder;
    case GL_MIRRORED_REPEAT:
        return raster::TextureWrap::MirroredRepeat;
    default:
        return raster::TextureWrap::Repeat;
    }
}

// The filter within a level: LINEAR_MIPMAP_* and LINEAR -> LINEAR, the others NEAREST.
raster::TextureFilter toFilter(GLenum filter) {
    const bool linear =
        filter == GL_LINEAR || filter == GL_LINEAR_MIPMAP_NEAREST || filter == GL_LINEAR_MIPMAP_LINEAR;
    return linear ? raster::TextureFilter::Linear : raster::TextureFilter::Nearest;
}

// Which levels a min filter reads (GL 1.5 table 3.19).
raster::MipmapFilter toMipmapFilter(GLenum minFilter) {
    switch (minFilter) {
    case GL_NEAREST_MIPMAP_NEAREST:
    case GL_LINEAR_MIPMAP_NEAREST:
        return raster::MipmapFilter::Nearest;
    case GL_NEAREST_MIPMAP_LINEAR:
    case GL_LINEAR_MIPMAP_LINEAR:
        return raster::MipmapFilter::Linear;
    default:
        return raster::MipmapFilter::None;
    }
}

raster::TexEnvMode toEnvMode(GLenum mode) {
    switch (mode) {
    case GL_REPLACE:
        return raster::TexEnvMode::Replace;
    case GL_DECAL:
        return raster::TexEnvMode::Decal;
    case GL_BLEND:
        return raster::TexEnvMode::Blend;
    case GL_ADD:
        return raster::TexEnvMode::Add;
    case GL_COMBINE:
        return raster::TexEnvMode::Combine;
    default:
        return raster::TexEnvMode::Modulate;
    }
}

// The raster's names for GL_COMBINE's enums, as the tables of section 3.8.13 list them.
template <typename Raster> struct EnumName {
    GLenum name;
    Raster value;
};
template <typename Raster, std::size_t N> Raster fromTable(const EnumName<Raster> (&table)[N], GLenum name) {
    for (const auto& entry : table)
        if (entry.name == name) return entry.value;
    return table[0].value; // glTexEnv accepts nothing else
}
using raster::CombineFunction, raster::CombineOperand, raster::CombineSource;
constexpr EnumName<CombineFunction> kCombineFunctions[] = {{GL_MODULATE, CombineFunction::Modulate},
                                                           {GL_REPLACE, CombineFunction::Replace},
                                                           {GL_ADD, CombineFunction::Add},
                                                           {GL_ADD_SIGNED, CombineFunction::AddSigned},
                                                           {GL_INTERPOLATE, CombineFunction::Interpolate},
                                                           {GL_SUBTRACT, CombineFunction::Subtract},
                                                           {GL_DOT3_RGB, CombineFunction::Dot3Rgb},
                                                           {GL_DOT3_RGBA, CombineFunction::Dot3Rgba}};
// GL_TEXTURE0 (the crossbar's name for unit 0, the only unit) is unit 0's own texture.
constexpr EnumName<CombineSource> kCombineSources[] = {{GL_TEXTURE, CombineSource::Texture},
                                                       {GL_TEXTURE0, CombineSource::Texture},
                                                       {GL_CONSTANT, CombineSource::Constant},
                                                       {GL_PRIMARY_COLOR, CombineSource::PrimaryColor},
                                                       {GL_PREVIOUS, CombineSource::Previous}};
constexpr EnumName<CombineOperand> kCombineOperands[] = {
    {GL_SRC_COLOR, CombineOperand::SrcColor},
    {GL_ONE_MINUS_SRC_COLOR, CombineOperand::OneMinusSrcColor},
    {GL_SRC_ALPHA, CombineOperand::SrcAlpha},
    {GL_ONE_MINUS_SRC_ALPHA, CombineOperand::OneMinusSrcAlpha}};

raster::TexEnvCombine toCombine(const TexEnvCombineState& state) {
    raster::TexEnvCombine combine;
    combine.rgbFunction = fromTable(kCombineFunctions, state.rgbFunction);
    combine.alphaFunction = fromTable(kCombineFunctions, state.alphaFunction);
    for (int i = 0; i < 3; ++i) {
        combine.rgbSource[i] = fromTable(kCombineSources, state.rgbSource[i]);
        combine.alphaSource[i] = fromTable(kCombineSources, state.alphaSource[i]);
        combine.rgbOperand[i] = fromTable(kCombineOperands, state.rgbOperand[i]);
        combine.alphaOperand[i] = fromTable(kCombineOperands, state.alphaOperand[i]);
    }
    combine.rgbScale = state.rgbScale;
    combine.alphaScale = state.alphaScale;
    return combine;
}

geometry::TexGenMode toTexGenMode(GLenum mode) {
    switch (mode) {
    case GL_OBJECT_LINEAR:
        return geometry::TexGenMode::ObjectLinear;
    case GL_SPHERE_MAP:
        return geometry::TexGenMode::SphereMap;
    case GL_REFLECTION_MAP:
        return geometry::TexGenMode::ReflectionMap;
    case GL_NORMAL_MAP:
        return geometry::TexGenMode::NormalMap;
    default:
        return geometry::TexGenMode::EyeLinear;
    }
}

// The view of a complete texture (isComplete): its base level, and with a mipmapping min filter every
// level down to lastLevelRead; lambda's bias is the texture's and the unit's (GL 1.4 section 3.8.8).

raster::TextureView viewOf(const TextureObject& texture, float unitLodBias) {
    raster::TextureView view;
    view.mipmap = toMipmapFilter(texture.minFilter);
    const int base = texture.baseLevel, last = lastLevelRead(texture);
    view.levelCount = last - base + 1;
    for (int level = base; level <= last; ++level) {
        const TextureImage& image = texture.levels[level];
        view.levels[level - base] = {image.width, image.height, image.texels.data()};
    }
    view.baseFormat = texture.levels[base].baseFormat;
    const float bias = texture.lodBias + unitLodBias;
    view.lodBias =
        std::isnan(bias) ? 0.0f : std::clamp(bias, -raster::kMaxTextureLodBias, raster::kMaxTextureLodBias);
    view.minLod = texture.minLod;
    view.maxLod = texture.maxLod;
    view.wrapS = toWrap(texture.wrapS);
    view.wrapT = toWrap(texture.wrapT);
    view.minFilter = toFilter(texture.minFilter);
    view.magFilter = toFilter(texture.magFilter);
    // The border colour is converted like a texel (section 3.8.8): an RGB texture's border is opaque, a
    // luminance one's grey from its red (Mesa: piglit texwrap bordercolor on GL_RGB5 reads alpha 255).
    keepBaseFormatChannels(view.baseFormat, texture.borderColor, 1.0f, view.borderColor);
    return view;
}

} // namespace

void deriveTextureStage(const Context& ctx, raster::FragmentShading& shading) {
    raster::TextureStage& stage = shading.texture;
    // GL_TEXTURE_2D takes precedence over GL_TEXTURE_1D (section 3.8.15), and as in Mesa an enabled
    // target whose texture is not complete (section 3.8.10) gives way to the next: the unit textures
    // with the first enabled target's complete texture, if any. The view points into the object's
    // texels: every change to them or to the binding sets kDirtyTexture.
    const auto completeIfEnabled = [&](bool enabled, GLenum target) -> const TextureObject* {
        const TextureObject* texture = enabled ? findBoundTexture(ctx, target) : nullptr;
        return texture && isComplete(*texture) ? texture : nullptr;
    };
    const TextureObject* texture2D = completeIfEnabled(ctx.texture.texture2D, GL_TEXTURE_2D);
    const TextureObject* texture =
        texture2D ? texture2D : completeIfEnabled(ctx.texture.texture1D, GL_TEXTURE_1D);
    stage.enabled = texture != nullptr;
    if (stage.enabled) {
        stage.view = viewOf(*texture, ctx.texture.lodBias);
        stage.view.oneDimensional = texture != texture2D;
    }
    stage.envMode = toEnvMode(ctx.texture.envMode);
    const Vec4& envColor = ctx.texture.envColor;
    const float color[4] = {envColor.x, envColor.y, envColor.z, envColor.w};
    std::copy_n(color, 4, stage.envColor);
    stage.combine = toCombine(ctx.texture.combine);
    shading.texCoordVarying = geometry::kTexCoordVarying;
}

void deriveTexGen(const Context& ctx, geometry::TexGenStage& stage) {
    stage.coordMask = 0;
    for (int coord = 0; coord < 4; ++coord) {
        const TexGenCoordState& state = ctx.texture.texGen[coord];
        if (state.enabled) stage.coordMask |= uint8_t(1u << coord);
        stage.mode[coord] = toTexGenMode(state.mode);
        stage.objectPlane[coord] = state.objectPlane;
        stage.eyePlane[coord] = state.eyePlane;
    }
    geometry::summarizeTexGen(stage);
    if (!stage.needsEyeNormal) return;
    Mat4 inverseModelview = Mat4::identity();
    ctx.modelview.top().inverse(&inverseModelview);
    stage.normalMatrix = inverseModelview.transposed();
    stage.normalize = ctx.transform.normalize;
    stage.rescaleNormal = ctx.transform.rescaleNormal;
    // GL 1.5 equation 2.1 over the inverse modelview's third row, as for lighting.
    const float rowLengthSquared = inverseModelview.at(2, 0) * inverseModelview.at(2, 0) +
                                   inverseModelview.at(2, 1) * inverseModelview.at(2, 1) +
                                   inverseModelview.at(2, 2) * inverseModelview.at(2, 2);
    stage.rescaleFactor = rowLengthSquared > 0.0f ? 1.0f / std::sqrt(rowLengthSquared) : 1.0f;
}

} // namespace swgl::context
