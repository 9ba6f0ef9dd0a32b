#include "context/derive_texture.h"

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
    default:
        return raster::TexEnvMode::Modulate;
    }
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
    std::copy_n(texture.borderColor, 4, view.borderColor);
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
