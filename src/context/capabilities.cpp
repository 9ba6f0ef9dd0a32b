#include "context/capabilities.h"

#include "context/context.h"

#include <GL/glext.h>

#include <array>

namespace swgl::context {

namespace {

template <int Index> bool& clipPlane(Context& ctx) {
    return ctx.transform.clipPlaneEnabled[Index];
}
template <int Index> bool& light(Context& ctx) {
    return ctx.lighting.lightEnabled[Index];
}
template <int Target> bool& map1(Context& ctx) {
    return ctx.eval.map1Enabled[Target];
}
template <int Target> bool& map2(Context& ctx) {
    return ctx.eval.map2Enabled[Target];
}
template <int Index> bool& texGen(Context& ctx) {
    return ctx.texture.texGen[Index].enabled;
}

// Capabilities whose effect is built in a later stage (lighting, fog, texturing, blending, stencil)
// are stored here already so their state round-trips through glIsEnabled and glGet.
const Capability kCapabilities[] = {
    {GL_DEPTH_TEST, [](Context& c) -> bool& { return c.depth.test; }, kDirtyRaster},
    {GL_SCISSOR_TEST, [](Context& c) -> bool& { return c.scissor.test; }, kDirtyRaster},
    {GL_CULL_FACE, [](Context& c) -> bool& { return c.polygon.cullFace; }, kDirtyPolygon},
    {GL_NORMALIZE, [](Context& c) -> bool& { return c.transform.normalize; }, kDirtyLighting},
    {GL_RESCALE_NORMAL, [](Context& c) -> bool& { return c.transform.rescaleNormal; }, kDirtyLighting},
    {GL_DITHER, [](Context& c) -> bool& { return c.colorBuffer.dither; }, 0},
    {GL_BLEND, [](Context& c) -> bool& { return c.colorBuffer.blend; }, kDirtyRaster},
    {GL_ALPHA_TEST, [](Context& c) -> bool& { return c.colorBuffer.alphaTest; }, kDirtyRaster},
    {GL_COLOR_LOGIC_OP, [](Context& c) -> bool& { return c.colorBuffer.colorLogicOp; }, kDirtyRaster},
    {GL_STENCIL_TEST, [](Context& c) -> bool& { return c.stencil.test; }, kDirtyRaster},
    {GL_POLYGON_SMOOTH, [](Context& c) -> bool& { return c.polygon.smooth; }, 0},
    {GL_POLYGON_STIPPLE, [](Context& c) -> bool& { return c.polygon.stipple; }, kDirtyRaster},
    {GL_POLYGON_OFFSET_FILL, [](Context& c) -> bool& { return c.polygon.offsetFill; }, kDirtyRaster},
    {GL_POLYGON_OFFSET_LINE, [](Context& c) -> bool& { return c.polygon.offsetLine; }, kDirtyRaster},
    {GL_POLYGON_OFFSET_POINT, [](Context& c) -> bool& { return c.polygon.offsetPoint; }, kDirtyRaster},
    {GL_POINT_SMOOTH, [](Context& c) -> bool& { return c.pointLine.pointSmooth; }, 0},
    {GL_LINE_SMOOTH, [](Context& c) -> bool& { return c.pointLine.lineSmooth; }, 0},
    {GL_LINE_STIPPLE, [](Context& c) -> bool& { return c.pointLine.lineStipple; }, kDirtyRaster},
    {GL_LIGHTING, [](Context& c) -> bool& { return c.lighting.lighting; }, kDirtyLighting},
    {GL_COLOR_MATERIAL, [](Context& c) -> bool& { return c.lighting.colorMaterial; }, kDirtyLighting},
    {GL_FOG, [](Context& c) -> bool& { return c.fog.enabled; }, kDirtyFog},
    {GL_COLOR_SUM, [](Context& c) -> bool& { return c.fog.colorSum; }, kDirtyFog},
    {GL_TEXTURE_1D, [](Context& c) -> bool& { return c.texture.texture1D; }, kDirtyRaster},
    {GL_TEXTURE_2D, [](Context& c) -> bool& { return c.texture.texture2D; }, kDirtyRaster},
    {GL_TEXTURE_GEN_S, texGen<0>, kDirtyTexture},
    {GL_TEXTURE_GEN_T, texGen<1>, kDirtyTexture},
    {GL_TEXTURE_GEN_R, texGen<2>, kDirtyTexture},
    {GL_TEXTURE_GEN_Q, texGen<3>, kDirtyTexture},
    {GL_CLIP_PLANE0, clipPlane<0>, kDirtyClipPlanes},
    {GL_CLIP_PLANE1, clipPlane<1>, kDirtyClipPlanes},
    {GL_CLIP_PLANE2, clipPlane<2>, kDirtyClipPlanes},
    {GL_CLIP_PLANE3, clipPlane<3>, kDirtyClipPlanes},
    {GL_CLIP_PLANE4, clipPlane<4>, kDirtyClipPlanes},
    {GL_CLIP_PLANE5, clipPlane<5>, kDirtyClipPlanes},
    {GL_LIGHT0, light<0>, kDirtyLighting},
    {GL_LIGHT1, light<1>, kDirtyLighting},
    {GL_LIGHT2, light<2>, kDirtyLighting},
    {GL_LIGHT3, light<3>, kDirtyLighting},
    {GL_LIGHT4, light<4>, kDirtyLighting},
    {GL_LIGHT5, light<5>, kDirtyLighting},
    {GL_LIGHT6, light<6>, kDirtyLighting},
    {GL_LIGHT7, light<7>, kDirtyLighting},
    // Evaluators (evaluators.h): read when glEvalCoord and glEvalMesh run, so no derived state.
    {GL_AUTO_NORMAL, [](Context& c) -> bool& { return c.eval.autoNormal; }, 0},
    {GL_MAP1_COLOR_4, map1<kEvalColor4>, 0},
    {GL_MAP1_INDEX, map1<kEvalIndex>, 0},
    {GL_MAP1_NORMAL, map1<kEvalNormal>, 0},
    {GL_MAP1_TEXTURE_COORD_1, map1<kEvalTexCoord1>, 0},
    {GL_MAP1_TEXTURE_COORD_2, map1<kEvalTexCoord2>, 0},
    {GL_MAP1_TEXTURE_COORD_3, map1<kEvalTexCoord3>, 0},
    {GL_MAP1_TEXTURE_COORD_4, map1<kEvalTexCoord4>, 0},
    {GL_MAP1_VERTEX_3, map1<kEvalVertex3>, 0},
    {GL_MAP1_VERTEX_4, map1<kEvalVertex4>, 0},
    {GL_MAP2_COLOR_4, map2<kEvalColor4>, 0},
    {GL_MAP2_INDEX, map2<kEvalIndex>, 0},
    {GL_MAP2_NORMAL, map2<kEvalNormal>, 0},
    {GL_MAP2_TEXTURE_COORD_1, map2<kEvalTexCoord1>, 0},
    {GL_MAP2_TEXTURE_COORD_2, map2<kEvalTexCoord2>, 0},
    {GL_MAP2_TEXTURE_COORD_3, map2<kEvalTexCoord3>, 0},
    {GL_MAP2_TEXTURE_COORD_4, map2<kEvalTexCoord4>, 0},
    {GL_MAP2_VERTEX_3, map2<kEvalVertex3>, 0},
    {GL_MAP2_VERTEX_4, map2<kEvalVertex4>, 0},
};

} // namespace

const Capability* findCapability(GLenum name) {
    for (const Capability& capability : kCapabilities)
        if (capability.name == name) return &capability;
    return nullptr;
}

bool* findClientArrayFlag(Context& ctx, GLenum array) {
    switch (array) {
    case GL_VERTEX_ARRAY:
        return &ctx.arrays.vertex.enabled;
    case GL_COLOR_ARRAY:
        return &ctx.arrays.color.enabled;
    case GL_NORMAL_ARRAY:
        return &ctx.arrays.normal.enabled;
    case GL_TEXTURE_COORD_ARRAY:
        return &ctx.arrays.texCoord.enabled;
    case GL_EDGE_FLAG_ARRAY:
        return &ctx.arrays.edgeFlag.enabled;
    case GL_INDEX_ARRAY:
        return &ctx.arrays.index.enabled;
    case GL_SECONDARY_COLOR_ARRAY:
        return &ctx.arrays.secondaryColor.enabled;
    case GL_FOG_COORDINATE_ARRAY:
        return &ctx.arrays.fogCoord.enabled;
    default:
        return nullptr;
    }
}

} // namespace swgl::context
