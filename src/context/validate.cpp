#include "context/context.h"

#include "context/derive_fragment.h"
#include "context/derive_texture.h"
#include "context/draw_buffers.h"
#include "context/point_parameters.h"
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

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
    case GL_POINT:
        return geometry::PolygonMode::Point;
    case GL_LINE:
        return geometry::PolygonMode::Line;
    default:
        return geometry::PolygonMode::Fill;
    }
}

geometry::CullMode toCullMode(const PolygonState& polygon) {
    if (!polygon.cullFace) return geometry::CullMode::None;
    switch (polygon.cullFaceMode) {
    case GL_FRONT:
        return geometry::CullMode::Front;
    case GL_FRONT_AND_BACK:
        return geometry::CullMode::FrontAndBack;
    default:
        return geometry::CullMode::Back;
    }
}

void deriveRasterState(const Context& ctx, raster::RasterState& raster) {
    const bool haveDepth = ctx.drawSurface && ctx.drawSurface->depthBits() > 0;
    raster.depthTest = ctx.depth.test && haveDepth; // no depth buffer: the test always passes (GL 4.1.5)
    raster.depthFunc = toCompareFunc(ctx.depth.func);
    raster.depthWrite = ctx.depth.writeMask;
    std::copy_n(ctx.colorBuffer.writeMask, 4, raster.colorWrite);
    if (ctx.colorBuffer.drawBuffer == GL_NONE) std::fill_n(raster.colorWrite, 4, false); // no colour buffer
    raster.scissorTest = ctx.scissor.test;
    raster.scissor = {ctx.scissor.x, ctx.scissor.y, ctx.scissor.width, ctx.scissor.height};
    raster.flatShading = ctx.lighting.shadeModel == GL_FLAT;
    // llvmpipe interpolates perspective-correctly whatever the hint; GL_FASTEST is our accuracy mode
    // of screen-linear varyings, which section 3.5.1 allows.
    raster.perspectiveCorrect = ctx.hints.perspectiveCorrection != GL_FASTEST;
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

// The vertex lighting stage: prepared lights, materials, the normal transform (GL 1.5 section 2.11.3).
void deriveLighting(const Context& ctx, geometry::PipelineState& pipeline) {
    geometry::VertexLighting& lighting = pipeline.lighting;
    const LightingState& state = ctx.lighting;
    lighting.enabled = state.lighting;
    // GL_PHONG_HINT_WIN GL_FASTEST is our accuracy mode of Phong lit per vertex (Gouraud).
    lighting.perPixel = state.shadeModel == GL_PHONG_WIN && ctx.hints.phong != GL_FASTEST;
    if (!lighting.enabled) return;
    lighting.prepared = lighting::prepareLighting(state.lights, state.lightEnabled, state.model,
                                                  state.colorMaterial, state.colorMaterialTracking);
    lighting.prepared.powersBySquaring = ctx.accuracy == Context::Accuracy::Fast;
    const bool reference = ctx.accuracy == Context::Accuracy::Reference;
    if (reference)
        lighting.referencePrepared = lighting::prepareLighting<double>(
            state.lights, state.lightEnabled, state.model, state.colorMaterial, state.colorMaterialTracking);
    lighting.material[0] = state.material[0];
    lighting.material[1] = state.material[1];
    Mat4 inverseModelview = Mat4::identity();
    ctx.modelview.top().inverse(&inverseModelview);
    lighting.normalMatrix = inverseModelview.transposed();
    lighting.normalize = ctx.transform.normalize;
    lighting.rescaleNormal = ctx.transform.rescaleNormal;
    // GL 1.5 equation 2.1: f = 1 / sqrt(m31^2 + m32^2 + m33^2) over the inverse modelview's third row.
    const float rowLengthSquared = inverseModelview.at(2, 0) * inverseModelview.at(2, 0) +
                                   inverseModelview.at(2, 1) * inverseModelview.at(2, 1) +
                                   inverseModelview.at(2, 2) * inverseModelview.at(2, 2);
    lighting.rescaleFactor = rowLengthSquared > 0.0f ? 1.0f / std::sqrt(rowLengthSquared) : 1.0f;

    lighting::PerPixelLighting& perPixel = pipeline.perPixelLighting;
    perPixel.prepared = lighting.prepared;
    perPixel.reference = reference;
    if (reference) perPixel.referencePrepared = lighting.referencePrepared;
    perPixel.material[0] = lighting.material[0];
    perPixel.material[1] = lighting.material[1];
    perPixel.colorVarying = geometry::kColorVarying;
    perPixel.eyePositionVarying = geometry::kEyePositionVarying;
    perPixel.eyeNormalVarying = geometry::kEyeNormalVarying;
    perPixel.backFaceVarying = geometry::kBackFaceVarying;
}

raster::FogParams deriveFog(const FogState& fog) {
    raster::FogParams params;
    params.enabled = fog.enabled;
    params.mode = fog.mode == GL_LINEAR ? raster::FogMode::Linear
                  : fog.mode == GL_EXP2 ? raster::FogMode::Exp2
                                        : raster::FogMode::Exp;
    params.density = fog.density;
    params.start = fog.start;
    params.end = fog.end;
    const float color[4] = {fog.color.x, fog.color.y, fog.color.z, fog.color.w};
    std::copy_n(color, 4, params.color);
    return params;
}

// How many varyings (a prefix, see pipeline.h) the rasterizer interpolates: only what the enabled
// per-fragment stages read, since interpolation is per pixel.
int rasterVaryingCount(bool perPixel, bool colorSum, bool fog, bool texture) {
    if (perPixel) return geometry::kVaryingCount;
    if (fog) return geometry::kFogDistanceVarying + 1;
    if (colorSum) return geometry::kSecondaryColorVarying + 4;
    if (texture) return geometry::kTexCoordVarying + 4;
    return geometry::kColorVarying + 4;
}

// The groups of four varyings (pipeline.h's layout) below rasterVaryingCount that no fragment stage
// reads: the back-face colours always (facing copied the chosen ones into the front slots), and each
// stage's inputs when the stage is off. Per-pixel lighting makes its own colours: it reads the
// vertex colour only for colour material.
uint32_t unreadVaryingGroups(bool perPixel, bool colorMaterial, bool colorSum, bool fog, bool texture) {
    static_assert(geometry::kColorVarying == 0 && geometry::kTexCoordVarying == 4 &&
                  geometry::kSecondaryColorVarying == 8 && geometry::kFogDistanceVarying == 12 &&
                  geometry::kBackColorVarying == 13 && geometry::kEyePositionVarying == 21 &&
                  geometry::kEyeNormalVarying == 24);
    uint32_t unread = 1u << 4; // varyings 16..19: back colours
    if (perPixel && !colorMaterial) unread |= 1u << 0;
    if (!texture) unread |= 1u << 1;
    if (!colorSum || perPixel) unread |= 1u << 2;
    if (!fog) unread |= 1u << 3; // 12 fog distance, 13..15 back colour
    if (!perPixel) unread |= (1u << 5) | (1u << 6);
    return unread;
}

// Which varyings are carried and which per-fragment stages run, from lighting, fog and texturing.
void deriveShading(const Context& ctx, geometry::PipelineState& pipeline) {
    const geometry::VertexLighting& lighting = pipeline.lighting;
    raster::FragmentShading& shading = pipeline.raster.shading;
    const bool separateSpecular = lighting.enabled && lighting.prepared.separateSpecular;
    // GL 1.5 section 3.9: lit, the secondary colour is the separate specular term whatever GL_COLOR_SUM
    // says; unlit, the vertex's secondary colour is added only with GL_COLOR_SUM on (Mesa 22 the same).
    pipeline.unlitSecondaryColor = !lighting.enabled && ctx.fog.colorSum;
    const bool colorSum = separateSpecular || pipeline.unlitSecondaryColor;
    const bool perPixel = lighting.enabled && lighting.perPixel;
    // GL_FOG_HINT GL_FASTEST is our accuracy mode of fog per vertex (section 3.10 allows it), blended
    // into the vertex colours where nothing per fragment comes before fog; elsewhere fog stays per
    // fragment, as Mesa computes it.
    pipeline.fogPerVertex =
        ctx.fog.enabled && ctx.hints.fog == GL_FASTEST && !colorSum && !perPixel && !shading.texture.enabled;
    const bool fogPerFragment = ctx.fog.enabled && !pipeline.fogPerVertex;
    pipeline.fog = fogPerFragment;
    pipeline.fogFromCoordinate = ctx.fog.coordinateSource == GL_FOG_COORDINATE;
    shading.fog = deriveFog(ctx.fog); // the vertex stage reads these parameters too (fogPerVertex)
    shading.fog.enabled = fogPerFragment;
    shading.primaryVarying = geometry::kColorVarying;
    shading.fogDistanceVarying = geometry::kFogDistanceVarying;
    shading.secondaryVarying = colorSum ? geometry::kSecondaryColorVarying : -1;
    shading.lightFragment = perPixel ? lighting::lightFragment : nullptr;
    shading.lightFragments = perPixel ? lighting::lightFragments : nullptr;
    shading.lighting = perPixel ? &pipeline.perPixelLighting : nullptr;
    const bool lanes = perPixel && lighting::hasLightingLanes(pipeline.perPixelLighting);
    shading.lightLanes = lanes ? lighting::lightFragmentLanes : nullptr;
    shading.eyePositionVarying = geometry::kEyePositionVarying;
    shading.eyeNormalVarying = geometry::kEyeNormalVarying;
    shading.enabled = fogPerFragment || colorSum || perPixel || shading.texture.enabled;
    const bool twoSide = lighting.enabled && lighting.prepared.twoSide;
    pipeline.clipVaryingCount =
        (twoSide || perPixel) ? geometry::kVaryingCount : geometry::kRasterVaryingCount;
    pipeline.raster.numVaryings =
        rasterVaryingCount(perPixel, colorSum, fogPerFragment, shading.texture.enabled);
    pipeline.raster.unreadVaryingGroups = unreadVaryingGroups(
        perPixel, lighting.prepared.colorMaterial, colorSum, fogPerFragment, shading.texture.enabled);
}

} // namespace

void validate(Context& ctx) {
    geometry::PipelineState& pipeline = ctx.pipeline;
    if (ctx.dirty & kDirtyTransform) {
        pipeline.modelview = ctx.modelview.top();
        pipeline.modelviewProjection = ctx.projection.top() * ctx.modelview.top();
        pipeline.projection = ctx.projection.top();
        pipeline.referenceArithmetic = ctx.accuracy == Context::Accuracy::Reference;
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
    if (ctx.dirty & (kDirtyRaster | kDirtyFramebuffer)) {
        deriveRasterState(ctx, pipeline.raster);
        derivePointSizing(ctx, pipeline); // writes raster.pointSize
    }
    if (ctx.dirty & kDirtyPolygon) {
        pipeline.cullMode = toCullMode(ctx.polygon);
        pipeline.frontFaceCCW = ctx.polygon.frontFace == GL_CCW;
        pipeline.frontMode = toPolygonMode(ctx.polygon.frontMode);
        pipeline.backMode = toPolygonMode(ctx.polygon.backMode);
    }
    if (ctx.dirty & (kDirtyLighting | kDirtyTransform)) deriveLighting(ctx, pipeline);
    if (ctx.dirty & kDirtyTransform) {
        pipeline.textureMatrix = ctx.textureMatrix.top();
        pipeline.textureMatrixIsIdentity = pipeline.textureMatrix.isIdentity();
    }
    if (ctx.dirty & (kDirtyTexture | kDirtyTransform | kDirtyLighting)) deriveTexGen(ctx, pipeline.texGen);
    if (ctx.dirty & kDirtyTexture)
        pipeline.recordTexCoords =
            ctx.renderMode.mode == GL_FEEDBACK && feedbackHasTexCoords(ctx.renderMode.feedback.type);
    // Texturing first: deriveShading ORs shading.texture.enabled into shading.enabled.
    if (ctx.dirty & (kDirtyTexture | kDirtyRaster)) deriveTextureStage(ctx, pipeline.raster.shading);
    if (ctx.dirty & (kDirtyLighting | kDirtyFog | kDirtyRaster | kDirtyTransform | kDirtyTexture))
        deriveShading(ctx, pipeline);
    if (ctx.dirty & kDirtyFramebuffer)
        pipeline.framebuffer = ctx.drawSurface ? ctx.drawSurface->view() : raster::FramebufferView{};
    ctx.dirty = 0;
}

raster::TriangleQueue& queueForDrawSurface(Context& ctx) {
    if (!ctx.workers) {
        ctx.workers = std::make_unique<raster::WorkerPool>(raster::WorkerPool::defaultThreadCount());
        ctx.scratch.workers = ctx.workers.get();
        ctx.scratch.triangles.startThreads(ctx.workers->threadCount());
    }
    ctx.drawSurface->setPendingDrawing(&ctx.scratch.triangles);
    return ctx.scratch.triangles;
}

void drawBatchPiece(Context& ctx, GLenum mode, geometry::PrimitivePiece& piece) {
    if (ctx.batch.size() == 0) return;
    // GL_SELECT and GL_FEEDBACK: the primitives go to the hits or the buffer, never to a pixel.
    if (ctx.renderMode.mode != GL_RENDER) {
        validate(ctx);
        return recordBatchForRenderMode(ctx, mode, piece);
    }
    if (!ctx.drawSurface) return;
    validate(ctx);
    const geometry::PrimitivePiece start = piece;
    drawIntoColorBuffers(ctx, ctx.pipeline.raster, [&] {
        // After the pass has set up its buffers (which finishes what was pending). Every buffer's pass
        // starts from the same stipple position.
        queueForDrawSurface(ctx);
        piece = start;
        geometry::drawBatch(static_cast<geometry::PrimitiveType>(mode), ctx.batch, ctx.pipeline, ctx.scratch,
                            piece);
    });
}

void flushBatch(Context& ctx, GLenum mode) {
    geometry::PrimitivePiece whole;
    drawBatchPiece(ctx, mode, whole);
    ctx.batch.clear();
}

} // namespace swgl::context
