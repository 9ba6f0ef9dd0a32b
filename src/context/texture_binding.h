#pragma once
// The texture bound to GL_TEXTURE_1D or GL_TEXTURE_2D (GL 1.5 section 3.8.12): named objects live in
// Context::textures; name 0 is each target's own default texture.

#include "context/context.h"

namespace swgl::context {

inline GLuint boundTextureName(const Context& ctx, GLenum target) {
    return target == GL_TEXTURE_1D ? ctx.texture.binding1D : ctx.texture.binding2D;
}

// The bound object of `target` (GL_TEXTURE_1D or GL_TEXTURE_2D), created on first use as glBindTexture
// creates it.
inline TextureObject& boundTexture(Context& ctx, GLenum target) {
    const GLuint name = boundTextureName(ctx, target);
    if (target == GL_TEXTURE_1D && name == 0) return ctx.defaultTexture1D;
    return ctx.textures.bind(name);
}

// The bound object of `target`, or nullptr when its name has none (no object is created); for a
// const or a changeable Context alike.
template <class ContextType> auto* findBoundTexture(ContextType& ctx, GLenum target) {
    const GLuint name = boundTextureName(ctx, target);
    return target == GL_TEXTURE_1D && name == 0 ? &ctx.defaultTexture1D : ctx.textures.find(name);
}

} // namespace swgl::context
