#include "context/context.h"
#include "context/derive_fragment.h"

#include <algorithm>

// validate(): the one place that turns GL state into the derived PipelineState. Each product below is
// listed once, with exactly the dirty bits it depends on.

namespace swgl::context {

namespace {

raster::CompareFunc toCompareFunc(GLenum func) {
    // GL_NEVER .. GL_ALWAYS are 0x0200 .. 0x0207 in the same order as CompareFunc.
    return static_cast<raster::CompareFunc>(func - GL_NEVER);
}

geometry::PolygonMode toPolygonMode(GLenum mode) {
    switch (mode) {
    case GL_POINT: return geometry::PolygonMode::Point;
    case GL_LINE: return geometry::PolygonMode::Line;
    default: return geometry::PolygonMode::Fill;
    }
}

geometry::CullMode toCullMode(const PolygonState& polygon) {
    if (!polygon.cullFace) return geometry::CullMode::None;
    switch (polygon.cullFaceMode) {
    case GL_FRONT: return geometry::CullMode::Front;
    case GL_FRONT_AND_BACK: return geometry::CullMode::FrontAndBack;
    default: return geometry::CullMode::Back;
    }
}

void deriveRasterState(const Context& ctx, raster::RasterState& raster) {
    const bool haveDepth = ctx.drawSurface && ctx.drawSurface->depthBits() > 0;
    raster.depthTest = ctx.depth.test && haveDepth; // no depth buffer: the test always passes (GL 4.1.5)
    raster.depthFunc = toCompareFunc(ctx.depth.func);
    raster.depthWrite = ctx.depth.writeMask;
    std::copy_n(ctx.colorBuffer.writeMask, 4, raster.colorWrite);
    raster.scissorTest = ctx.scissor.test;
    raster.scissor = {ctx.scissor.x, ctx.scissor.y, ctx.scissor.width, ctx.scissor.height};
    raster.flatShading = ctx.lighting.shadeModel == GL_FLAT;
    raster.perspectiveCorrect = true; // llvmpipe interpolates perspective-correctly whatever the hint
    raster.numVaryings = geometry::kVaryingCount;
    raster.colorVarying = geometry::kColorVarying;
    deriveFragmentState(ctx, raster);
}

// Mesa hands llvmpipe the user planes in clip space (eye plane times the inverse projection) and tests
// clip-space positions against them; doing the same gives the same rounding, and no eye position is
// needed per vertex.
void deriveUserClipPlanes(const Context& ctx, geometry::ClipPlanes& planes) {
    planes.enabledUserPlanes = 0;
    planes.userPlaneSpace = geometry::UserPlaneSpace::Clip;
    Mat4 inverseProjection = Mat4::identity();
    const bool invertible = ctx.projection.top().inverse(&inverseProjection);
    for (int i = 0; i < kMaxClipPlanes; ++i) {
        if (ctx.transform.clipPlaneEnabled[i]) planes.enabledUserPlanes |= 1u << i;
        planes.userPlanes[i] = invertible ? inverseProjection.transformRow(ctx.transform.eyeClipPlanes[i])
                                          : ctx.transform.eyeClipPlanes[i];
    }
}

} // namespace

void validate(Context& ctx) {
    geometry::PipelineState& pipeline = ctx.pipeline;
    if (ctx.dirty & kDirtyTransform) {
        pipeline.modelview = ctx.modelview.top();
        pipeline.modelviewProjection = ctx.projection.top() * ctx.modelview.top();
    }
    if (ctx.dirty & (kDirtyViewport | kDirtyFramebuffer)) {
        geometry::Viewport& viewport = pipeline.viewport;
        viewport.x = ctx.viewport.x;
        viewport.y = ctx.viewport.y;
        viewport.width = ctx.viewport.width;
        viewport.height = ctx.viewport.height;
        viewport.zNear = ctx.viewport.zNear;
        viewport.zFar = ctx.viewport.zFar;
        // Mesa renders the surface top-down; rounding like it needs the surface height.
        viewport.surfaceHeight = ctx.drawSurface ? ctx.drawSurface->height() : 0;
        viewport.fusedMultiplyAdd = geometry::cpuHasFma();
    }
    if (ctx.dirty & (kDirtyClipPlanes | kDirtyTransform)) deriveUserClipPlanes(ctx, pipeline.clipPlanes);
    if (ctx.dirty & (kDirtyRaster | kDirtyFramebuffer)) deriveRasterState(ctx, pipeline.raster);
    if (ctx.dirty & kDirtyPolygon) {
        pipeline.cullMode = toCullMode(ctx.polygon);
        pipeline.frontFaceCCW = ctx.polygon.frontFace == GL_CCW;
        pipeline.frontMode = toPolygonMode(ctx.polygon.frontMode);
        pipeline.backMode = toPolygonMode(ctx.polygon.backMode);
    }
    if (ctx.dirty & kDirtyFramebuffer)
        pipeline.framebuffer = ctx.drawSurface ? ctx.drawSurface->view() : raster::FramebufferView{};
    ctx.dirty = 0;
}

void flushBatch(Context& ctx, GLenum mode) {
    if (ctx.batch.size() > 0 && ctx.drawSurface) {
        validate(ctx);
        geometry::drawBatch(static_cast<geometry::PrimitiveType>(mode), ctx.batch, ctx.pipeline, ctx.scratch);
    }
    ctx.batch.clear();
}

} // namespace swgl::context
