#include "context/derive_texture.h"

#include "context/context.h"

#include <GL/glext.h>

#include <algorithm>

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

// Only the base level is sampled (texture.cpp says why): a mipmapping min filter keeps its
// within-level choice, LINEAR_MIPMAP_* -> LINEAR, NEAREST_MIPMAP_* -> NEAREST.
raster::TextureFilter toFilter(GLenum filter) {
    const bool linear =
        filter == GL_LINEAR || filter == GL_LINEAR_MIPMAP_NEAREST || filter == GL_LINEAR_MIPMAP_LINEAR;
    return linear ? raster::TextureFilter::Linear : raster::TextureFilter::Nearest;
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

raster::TextureView viewOf(const TextureObject& texture) {
    const TextureImage& base = texture.levels[0];
    raster::TextureView view;
    view.width = base.width;
    view.height = base.height;
    view.texels = base.texels.data();
    view.baseFormat = base.baseFormat;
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
    const TextureObject* texture = ctx.textures.find(ctx.texture.binding2D);
    // A texture that is not complete disables texturing for the unit (section 3.8.10). The view points
    // into the object's texels: every change to them or to the binding sets kDirtyTexture.
    stage.enabled = ctx.texture.texture2D && texture && isComplete(*texture);
    if (stage.enabled) stage.view = viewOf(*texture);
    stage.envMode = toEnvMode(ctx.texture.envMode);
    const Vec4& envColor = ctx.texture.envColor;
    const float color[4] = {envColor.x, envColor.y, envColor.z, envColor.w};
    std::copy_n(color, 4, stage.envColor);
    shading.texCoordVarying = geometry::kTexCoordVarying;
}

} // namespace swgl::context
