// glRasterPos and glWindowPos (GL 1.5 section 2.13, GL 1.4 section 2.12 "WindowPos"). Both are
// compiled into display lists. The position is transformed, clipped and mapped exactly as a vertex
// is (the same pipeline functions), so a glDrawPixels at a vertex lands where that vertex would.

#include "context/submit.h"
#include "geometry/clip.h"
#include "geometry/texgen.h"
#include "geometry/viewport.h"
#include "lighting/lighting_model.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

using namespace swgl;
using namespace swgl::context;

namespace {

float clamp01(float value) {
    return value > 0.0f ? std::min(value, 1.0f) : 0.0f;
}

Vec4 clampColor(const Vec4& color) {
    return {clamp01(color.x), clamp01(color.y), clamp01(color.z), clamp01(color.w)};
}

// The raster colour is lit like a vertex colour when lighting is on (section 2.13), front material.
Vec4 rasterColor(const Context& ctx, const Vec3& eyePos) {
    const geometry::VertexLighting& lighting = ctx.pipeline.lighting;
    if (!lighting.enabled) return clampColor(ctx.current.color);
    const Vec3& n = ctx.current.normal;
    const Vec4 transformed = lighting.normalMatrix.transform({n.x, n.y, n.z, 0});
    Vec3 eyeNormal{transformed.x, transformed.y, transformed.z};
    if (lighting.normalize)
        eyeNormal = normalize(eyeNormal);
    else if (lighting.rescaleNormal)
        eyeNormal = eyeNormal * lighting.rescaleFactor;
    const lighting::Material material =
        lighting::effectiveMaterial(lighting.prepared, ctx.lighting.material[0], false, ctx.current.color);
    return clampColor(lighting::evaluateLighting(lighting.prepared, material, eyePos, eyeNormal).primary);
}

// Texture coordinate generation applies to the raster position as to a vertex (section 2.13), except
// that Mesa 22 feeds the sphere, reflection and normal maps the object-space normal as is, neither
// transformed nor normalised (measured: GL_NORMAL_MAP under a rotation gives the glNormal values).
Vec4 rasterTexGen(const geometry::TexGenStage& vertexStage, const Vec4& objectPos, const Vec4& eyePos,
                  const Vec3& objectNormal, const Vec4& current) {
    geometry::TexGenStage stage = vertexStage;
    stage.normalMatrix = Mat4::identity();
    stage.normalize = false;
    stage.rescaleNormal = false;
    return geometry::generateTexCoord(stage, objectPos, eyePos, objectNormal, current);
}

// Section 2.13: an object position outside the view volume or a user clip plane makes the raster
// position invalid and changes nothing else (Mesa 22 keeps the previous values, measured).
void setRasterPos(Context& ctx, const Vec4& objectPos) {
    if (rejectInsideBeginEnd(ctx)) return;
    validate(ctx);
    const geometry::PipelineState& pipeline = ctx.pipeline;
    geometry::ClipVertex vertex{};
    vertex.clipPos = pipeline.modelviewProjection.transform(objectPos);
    vertex.eyePos = pipeline.modelview.transform(objectPos);
    RasterPosState& raster = ctx.rasterPos;
    raster.valid = geometry::clipCodes(vertex, pipeline.clipPlanes) == 0;
    if (!raster.valid) return;
    // Mesa maps the raster position bottom-up with a separate multiply and add (measured: y = 4.8000002
    // where the flipped, fused transform of vertices gives 4.7999992), unlike llvmpipe's vertices.
    geometry::Viewport viewport = pipeline.viewport;
    viewport.surfaceHeight = 0;
    viewport.fusedMultiplyAdd = false;
    const raster::RasterVertex window = geometry::toWindow(vertex, viewport, 0);
    raster.windowPos = {window.x, window.y, window.z, vertex.clipPos.w};
    const Vec3 eyePos{vertex.eyePos.x, vertex.eyePos.y, vertex.eyePos.z};
    raster.distance = length(eyePos); // Mesa reports the Euclidean eye distance (measured)
    raster.color = rasterColor(ctx, eyePos);
    const Vec4 texCoord = pipeline.texGen.enabled ? rasterTexGen(pipeline.texGen, objectPos, vertex.eyePos,
                                                                 ctx.current.normal, ctx.current.texCoord)
                                                  : ctx.current.texCoord;
    raster.texCoord =
        pipeline.textureMatrixIsIdentity ? texCoord : pipeline.textureMatrix.transform(texCoord);
    recordRasterPosHit(ctx);
}

// GL 1.4: the window position is given directly; z maps through the depth range; always valid; the
// colour and texture coordinates are the current ones, unlit and untransformed; the distance is 0
// (the fog coordinate, which swgl does not implement, defaults to 0).
void setWindowPos(Context& ctx, float x, float y, float z) {
    if (rejectInsideBeginEnd(ctx)) return;
    RasterPosState& raster = ctx.rasterPos;
    const double zNear = ctx.viewport.zNear, zFar = ctx.viewport.zFar;
    const double depth = zNear + std::clamp(double(z), 0.0, 1.0) * (zFar - zNear);
    raster.valid = true;
    raster.windowPos = {x, y, float(depth), 1.0f};
    raster.distance = 0.0f;
    raster.color = clampColor(ctx.current.color);
    raster.texCoord = ctx.current.texCoord;
    recordRasterPosHit(ctx);
}

void rasterPos(double x, double y, double z, double w) {
    const Vec4 objectPos{float(x), float(y), float(z), float(w)};
    submit([=](Context& ctx) { setRasterPos(ctx, objectPos); });
}

void windowPos(double x, double y, double z) {
    const float fx = float(x), fy = float(y), fz = float(z);
    submit([=](Context& ctx) { setWindowPos(ctx, fx, fy, fz); });
}

} // namespace

extern "C" {

void glRasterPos2s(GLshort x, GLshort y) {
    rasterPos(x, y, 0, 1);
}
void glRasterPos2i(GLint x, GLint y) {
    rasterPos(x, y, 0, 1);
}
void glRasterPos2f(GLfloat x, GLfloat y) {
    rasterPos(x, y, 0, 1);
}
void glRasterPos2d(GLdouble x, GLdouble y) {
    rasterPos(x, y, 0, 1);
}
void glRasterPos3s(GLshort x, GLshort y, GLshort z) {
    rasterPos(x, y, z, 1);
}
void glRasterPos3i(GLint x, GLint y, GLint z) {
    rasterPos(x, y, z, 1);
}
void glRasterPos3f(GLfloat x, GLfloat y, GLfloat z) {
    rasterPos(x, y, z, 1);
}
void glRasterPos3d(GLdouble x, GLdouble y, GLdouble z) {
    rasterPos(x, y, z, 1);
}
void glRasterPos4s(GLshort x, GLshort y, GLshort z, GLshort w) {
    rasterPos(x, y, z, w);
}
void glRasterPos4i(GLint x, GLint y, GLint z, GLint w) {
    rasterPos(x, y, z, w);
}
void glRasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
    rasterPos(x, y, z, w);
}
void glRasterPos4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
    rasterPos(x, y, z, w);
}
void glRasterPos2sv(const GLshort* v) {
    rasterPos(v[0], v[1], 0, 1);
}
void glRasterPos2iv(const GLint* v) {
    rasterPos(v[0], v[1], 0, 1);
}
void glRasterPos2fv(const GLfloat* v) {
    rasterPos(v[0], v[1], 0, 1);
}
void glRasterPos2dv(const GLdouble* v) {
    rasterPos(v[0], v[1], 0, 1);
}
void glRasterPos3sv(const GLshort* v) {
    rasterPos(v[0], v[1], v[2], 1);
}
void glRasterPos3iv(const GLint* v) {
    rasterPos(v[0], v[1], v[2], 1);
}
void glRasterPos3fv(const GLfloat* v) {
    rasterPos(v[0], v[1], v[2], 1);
}
void glRasterPos3dv(const GLdouble* v) {
    rasterPos(v[0], v[1], v[2], 1);
}
void glRasterPos4sv(const GLshort* v) {
    rasterPos(v[0], v[1], v[2], v[3]);
}
void glRasterPos4iv(const GLint* v) {
    rasterPos(v[0], v[1], v[2], v[3]);
}
void glRasterPos4fv(const GLfloat* v) {
    rasterPos(v[0], v[1], v[2], v[3]);
}
void glRasterPos4dv(const GLdouble* v) {
    rasterPos(v[0], v[1], v[2], v[3]);
}

void glWindowPos2s(GLshort x, GLshort y) {
    windowPos(x, y, 0);
}
void glWindowPos2i(GLint x, GLint y) {
    windowPos(x, y, 0);
}
void glWindowPos2f(GLfloat x, GLfloat y) {
    windowPos(x, y, 0);
}
void glWindowPos2d(GLdouble x, GLdouble y) {
    windowPos(x, y, 0);
}
void glWindowPos3s(GLshort x, GLshort y, GLshort z) {
    windowPos(x, y, z);
}
void glWindowPos3i(GLint x, GLint y, GLint z) {
    windowPos(x, y, z);
}
void glWindowPos3f(GLfloat x, GLfloat y, GLfloat z) {
    windowPos(x, y, z);
}
void glWindowPos3d(GLdouble x, GLdouble y, GLdouble z) {
    windowPos(x, y, z);
}
void glWindowPos2sv(const GLshort* v) {
    windowPos(v[0], v[1], 0);
}
void glWindowPos2iv(const GLint* v) {
    windowPos(v[0], v[1], 0);
}
void glWindowPos2fv(const GLfloat* v) {
    windowPos(v[0], v[1], 0);
}
void glWindowPos2dv(const GLdouble* v) {
    windowPos(v[0], v[1], 0);
}
void glWindowPos3sv(const GLshort* v) {
    windowPos(v[0], v[1], v[2]);
}
void glWindowPos3iv(const GLint* v) {
    windowPos(v[0], v[1], v[2]);
}
void glWindowPos3fv(const GLfloat* v) {
    windowPos(v[0], v[1], v[2]);
}
void glWindowPos3dv(const GLdouble* v) {
    windowPos(v[0], v[1], v[2]);
}

// ARB_window_pos: the same commands under the extension's names.
void glWindowPos2sARB(GLshort x, GLshort y) {
    glWindowPos2s(x, y);
}
void glWindowPos2iARB(GLint x, GLint y) {
    glWindowPos2i(x, y);
}
void glWindowPos2fARB(GLfloat x, GLfloat y) {
    glWindowPos2f(x, y);
}
void glWindowPos2dARB(GLdouble x, GLdouble y) {
    glWindowPos2d(x, y);
}
void glWindowPos3sARB(GLshort x, GLshort y, GLshort z) {
    glWindowPos3s(x, y, z);
}
void glWindowPos3iARB(GLint x, GLint y, GLint z) {
    glWindowPos3i(x, y, z);
}
void glWindowPos3fARB(GLfloat x, GLfloat y, GLfloat z) {
    glWindowPos3f(x, y, z);
}
void glWindowPos3dARB(GLdouble x, GLdouble y, GLdouble z) {
    glWindowPos3d(x, y, z);
}
void glWindowPos2svARB(const GLshort* v) {
    glWindowPos2sv(v);
}
void glWindowPos2ivARB(const GLint* v) {
    glWindowPos2iv(v);
}
void glWindowPos2fvARB(const GLfloat* v) {
    glWindowPos2fv(v);
}
void glWindowPos2dvARB(const GLdouble* v) {
    glWindowPos2dv(v);
}
void glWindowPos3svARB(const GLshort* v) {
    glWindowPos3sv(v);
}
void glWindowPos3ivARB(const GLint* v) {
    glWindowPos3iv(v);
}
void glWindowPos3fvARB(const GLfloat* v) {
    glWindowPos3fv(v);
}
void glWindowPos3dvARB(const GLdouble* v) {
    glWindowPos3dv(v);
}

} // extern "C"
