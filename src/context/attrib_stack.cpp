#include "context/attrib_stack.h"

#include "context/capabilities.h"
#include "context/context.h"
#include "context/point_parameters.h"
#include "context/texture_binding.h"

#include <GL/glext.h>

#include <iterator>

namespace swgl::context {

namespace {

// GL_ENABLE_BIT: every capability of the "enable" column that swgl stores. Capabilities other groups
// also save (GL_DEPTH_TEST in GL_DEPTH_BUFFER_BIT, ...) come back with the same value either way.
constexpr GLenum kEnableBitCapabilities[] = {
    GL_ALPHA_TEST,
    GL_AUTO_NORMAL,
    GL_BLEND,
    GL_CLIP_PLANE0,
    GL_CLIP_PLANE1,
    GL_CLIP_PLANE2,
    GL_CLIP_PLANE3,
    GL_CLIP_PLANE4,
    GL_CLIP_PLANE5,
    GL_COLOR_MATERIAL,
    GL_COLOR_SUM,
    GL_CULL_FACE,
    GL_DEPTH_TEST,
    GL_DITHER,
    GL_FOG,
    GL_LIGHT0,
    GL_LIGHT1,
    GL_LIGHT2,
    GL_LIGHT3,
    GL_LIGHT4,
    GL_LIGHT5,
    GL_LIGHT6,
    GL_LIGHT7,
    GL_LIGHTING,
    GL_LINE_SMOOTH,
    GL_LINE_STIPPLE,
    GL_COLOR_LOGIC_OP,
    GL_MAP1_COLOR_4,
    GL_MAP1_INDEX,
    GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4,
    GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4,
    GL_MAP2_COLOR_4,
    GL_MAP2_INDEX,
    GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3,
    GL_MAP2_TEXTURE_COORD_4,
    GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4,
    GL_NORMALIZE,
    GL_RESCALE_NORMAL,
    GL_POINT_SMOOTH,
    GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE,
    GL_POLYGON_OFFSET_POINT,
    GL_POLYGON_SMOOTH,
    GL_POLYGON_STIPPLE,
    GL_SCISSOR_TEST,
    GL_STENCIL_TEST,
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_GEN_S,
    GL_TEXTURE_GEN_T,
    GL_TEXTURE_GEN_R,
    GL_TEXTURE_GEN_Q,
};
static_assert(std::size(kEnableBitCapabilities) == kEnableBitCapabilityCount);

void saveEnables(Context& ctx, bool* enables) {
    for (int i = 0; i < kEnableBitCapabilityCount; ++i)
        if (const Capability* capability = findCapability(kEnableBitCapabilities[i]))
            enables[i] = capability->flag(ctx);
}

void restoreEnables(Context& ctx, const bool* enables) {
    for (int i = 0; i < kEnableBitCapabilityCount; ++i)
        if (const Capability* capability = findCapability(kEnableBitCapabilities[i]))
            capability->flag(ctx) = enables[i];
}

// GL_POINT_BIT and GL_LINE_BIT share PointLineState; each restores its own fields.
void restorePoint(PointLineState& to, const PointLineState& from) {
    to.pointSize = from.pointSize;
    to.pointSmooth = from.pointSmooth;
    copyPointParameters(to, from); // the GL 1.4 parameters' table rows
}

void restoreLine(PointLineState& to, const PointLineState& from) {
    to.lineWidth = from.lineWidth;
    to.lineSmooth = from.lineSmooth;
    to.lineStipple = from.lineStipple;
    to.lineStippleFactor = from.lineStippleFactor;
    to.lineStipplePattern = from.lineStipplePattern;
}

constexpr GLenum kTextureTargets[2] = {GL_TEXTURE_1D, GL_TEXTURE_2D}; // ServerAttribs::boundTextures

// The unit's state and bindings, then the parameters saved onto the textures bound again (where the
// name still has an object: a texture deleted since keeps nothing).
void restoreTextures(Context& c, const ServerAttribs& s) {
    c.texture = s.texture;
    for (int k = 0; k < 2; ++k) {
        TextureObject* bound = findBoundTexture(c, kTextureTargets[k]);
        if (bound && s.boundTextures[k]) static_cast<TextureParameters&>(*bound) = *s.boundTextures[k];
    }
}

// What each attribute bit restores.
struct GroupRestore {
    GLbitfield bit;
    void (*restore)(Context&, const ServerAttribs&);
};

const GroupRestore kGroupRestores[] = {
    {GL_CURRENT_BIT,
     [](Context& c, const ServerAttribs& s) {
         c.current = s.current;
         c.rasterPos = s.rasterPos;
     }},
    {GL_PIXEL_MODE_BIT, [](Context& c, const ServerAttribs& s) { c.pixelTransfer = s.pixelTransfer; }},
    {GL_POINT_BIT, [](Context& c, const ServerAttribs& s) { restorePoint(c.pointLine, s.pointLine); }},
    {GL_LINE_BIT, [](Context& c, const ServerAttribs& s) { restoreLine(c.pointLine, s.pointLine); }},
    {GL_POLYGON_BIT, [](Context& c, const ServerAttribs& s) { c.polygon = s.polygon; }},
    {GL_POLYGON_STIPPLE_BIT, [](Context& c, const ServerAttribs& s) { c.polygonStipple = s.polygonStipple; }},
    {GL_LIGHTING_BIT, [](Context& c, const ServerAttribs& s) { c.lighting = s.lighting; }},
    {GL_FOG_BIT, [](Context& c, const ServerAttribs& s) { c.fog = s.fog; }},
    {GL_DEPTH_BUFFER_BIT, [](Context& c, const ServerAttribs& s) { c.depth = s.depth; }},
    {GL_STENCIL_BUFFER_BIT, [](Context& c, const ServerAttribs& s) { c.stencil = s.stencil; }},
    {GL_VIEWPORT_BIT, [](Context& c, const ServerAttribs& s) { c.viewport = s.viewport; }},
    {GL_TRANSFORM_BIT, [](Context& c, const ServerAttribs& s) { c.transform = s.transform; }},
    {GL_COLOR_BUFFER_BIT, [](Context& c, const ServerAttribs& s) { c.colorBuffer = s.colorBuffer; }},
    {GL_HINT_BIT, [](Context& c, const ServerAttribs& s) { c.hints = s.hints; }},
    {GL_LIST_BIT, [](Context& c, const ServerAttribs& s) { c.lists.listBase = s.listBase; }},
    {GL_TEXTURE_BIT, restoreTextures},
    {GL_SCISSOR_BIT, [](Context& c, const ServerAttribs& s) { c.scissor = s.scissor; }},
    {GL_ACCUM_BUFFER_BIT, [](Context& c, const ServerAttribs& s) { c.accum = s.accum; }},
    // The map enables, GL_AUTO_NORMAL and the grids; not the maps (table 6.28).
    {GL_EVAL_BIT, [](Context& c, const ServerAttribs& s) { c.eval = s.eval; }},
    // Last, so that it wins over nothing: every group above saved the same flag values.
    {GL_ENABLE_BIT, [](Context& c, const ServerAttribs& s) { restoreEnables(c, s.enables); }},
};

} // namespace

bool AttribStack::push(Context& ctx, GLbitfield mask) {
    if (depth() >= kAttribStackLimit) return false;
    ServerAttribs& saved = server_.emplace_back();
    saved.mask = mask;
    static_cast<AttribGroups&>(saved) = ctx; // every group; the mask picks what a pop restores
    saved.listBase = ctx.lists.listBase;
    saveEnables(ctx, saved.enables);
    for (int k = 0; k < 2; ++k)
        if (const TextureObject* bound = findBoundTexture(ctx, kTextureTargets[k]))
            saved.boundTextures[k] = static_cast<const TextureParameters&>(*bound);
    return true;
}

bool AttribStack::pop(Context& ctx) {
    if (server_.empty()) return false;
    const ServerAttribs& saved = server_.back();
    for (const GroupRestore& group : kGroupRestores)
        if (saved.mask & group.bit) group.restore(ctx, saved);
    server_.pop_back();
    ctx.dirty = kDirtyAll; // a pop may change any group; validate rebuilds everything once
    return true;
}

bool AttribStack::pushClient(const Context& ctx, GLbitfield mask) {
    if (clientDepth() >= kClientAttribStackLimit) return false;
    ClientAttribs& saved = client_.emplace_back();
    saved.mask = mask;
    saved.pixelStore = ctx.pixelStore;
    saved.arrays = ctx.arrays;
    return true;
}

bool AttribStack::popClient(Context& ctx) {
    if (client_.empty()) return false;
    const ClientAttribs& saved = client_.back();
    if (saved.mask & GL_CLIENT_PIXEL_STORE_BIT) ctx.pixelStore = saved.pixelStore;
    if (saved.mask & GL_CLIENT_VERTEX_ARRAY_BIT) ctx.arrays = saved.arrays;
    client_.pop_back();
    ctx.dirty = kDirtyAll;
    return true;
}

} // namespace swgl::context
