#pragma once
// The texture stage the rasterizer runs: texture unit 0's bound 2D texture, when GL_TEXTURE_2D is
// enabled and the texture is complete (GL 1.5 section 3.8.10), with the environment of section 3.8.13.

#include "geometry/texgen.h"
#include "raster/fragment_shading.h"

namespace swgl::context {

struct Context;

// Fills shading.texture and shading.texCoordVarying; leaves the other shading fields to their owners.
void deriveTextureStage(const Context& ctx, raster::FragmentShading& shading);

// Texture coordinate generation for the vertex stage (GL 1.5 section 2.11.4), from the glTexGen state,
// the modelview (for the eye normal) and GL_NORMALIZE / GL_RESCALE_NORMAL.
void deriveTexGen(const Context& ctx, geometry::TexGenStage& stage);

} // namespace swgl::context
