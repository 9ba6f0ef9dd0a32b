#include "context/capabilities.h"

#include "context/context.h"

#include <GL/glext.h>

#include <array>

namespace swgl::context {

namespace {

template <int Index> bool& clipPlane(Context& ctx) { return ctx.transform.clipPlaneEnabled[Index]; }
template <int Index> bool& light(Context& ctx) { return ctx.lighting.lightEnabled[Index]; }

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
    {GL_POLYGON_OFFSET_FILL, [](Context& c) -> bool& { return c.polygon.offsetFill; }, kDirtyRaster},
    {GL_POLYGON_OFFSET_LINE, [](Context& c) -> bool& { return c.polygon.offsetLine; }, kDirtyRaster},
    {GL_POLYGON_OFFSET_POINT, [](Context& c) -> bool& { return c.polygon.offsetPoint; }, kDirtyRaster},
    {GL_POINT_SMOOTH, [](Context& c) -> bool& { return c.pointLine.pointSmooth; }, 0},
    {GL_LINE_SMOOTH, [](Context& c) -> bool& { return c.pointLine.lineSmooth; }, 0},
    {GL_LINE_STIPPLE, [](Context& c) -> bool& { return c.pointLine.lineStipple; }, kDirtyRaster},
    {GL_LIGHTING, [](Context& c) -> bool& { return c.lighting.lighting; }, kDirtyLighting},
    {GL_COLOR_MATERIAL, [](Context& c) -> bool& { return c.lighting.colorMaterial; }, kDirtyLighting},
    {GL_FOG, [](Context& c) -> bool& { return c.fog.enabled; }, kDirtyFog},
    {GL_TEXTURE_1D, [](Context& c) -> bool& { return c.texture.texture1D; }, kDirtyRaster},
    {GL_TEXTURE_2D, [](Context& c) -> bool& { return c.texture.texture2D; }, kDirtyRaster},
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
};

} // namespace

const Capability* findCapability(GLenum name) {
    for (const Capability& capability : kCapabilities)
        if (capability.name == name) return &capability;
    return nullptr;
}

bool* findClientArrayFlag(Context& ctx, GLenum array) {
    switch (array) {
    case GL_VERTEX_ARRAY: return &ctx.arrays.vertex.enabled;
    case GL_COLOR_ARRAY: return &ctx.arrays.color.enabled;
    case GL_NORMAL_ARRAY: return &ctx.arrays.normal.enabled;
    case GL_TEXTURE_COORD_ARRAY: return &ctx.arrays.texCoord.enabled;
    case GL_EDGE_FLAG_ARRAY: return &ctx.arrays.edgeFlag.enabled;
    case GL_INDEX_ARRAY: return &ctx.arrays.index.enabled;
    default: return nullptr;
    }
}

} // namespace swgl::context
