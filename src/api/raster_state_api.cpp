// Per-fragment and polygon state setters and glClear (GL 1.5 sections 2.12, 3.3-3.5, 4.1-4.2).

#include "context/accum_buffer.h"
#include "context/draw_buffers.h"
#include "context/submit.h"
#include "raster/fixed_point.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

using namespace swgl;
using namespace swgl::context;

namespace {

bool isCompareFunc(GLenum func) {
    return func >= GL_NEVER && func <= GL_ALWAYS;
}
bool isFace(GLenum face) {
    return face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK;
}
bool isPolygonMode(GLenum mode) {
    return mode == GL_POINT || mode == GL_LINE || mode == GL_FILL;
}

// Clear values given as floats are clamped to [0, 1] (GL 1.5 section 4.2.3); NaN becomes 0.
float clamp01(double value) {
    return std::isnan(value) ? 0.0f : static_cast<float>(std::clamp(value, 0.0, 1.0));
}

// Whether a colour clear sets every pixel of a colour buffer (no scissor cut, no channel masked).
bool clearReplacesAll(const raster::RasterState& state, const raster::FramebufferView& view) {
    if (!std::all_of(state.colorWrite, state.colorWrite + 4, [](bool write) { return write; })) return false;
    const raster::ScissorRect& box = state.scissor;
    return !state.scissorTest ||
           (box.x <= 0 && box.y <= 0 && box.x + box.width >= view.width && box.y + box.height >= view.height);
}

// Each colour buffer of the draw buffer is cleared; depth and stencil, shared, once. The clears go
// through the triangle queue, in order with the drawing, on the rasterizer's threads.
void clearColorBuffers(Context& ctx) {
    const raster::RasterState& state = ctx.pipeline.raster;
    raster::FramebufferView view = ctx.pipeline.framebuffer;
    const Vec4& c = ctx.colorBuffer.clearColor;
    raster::ClearRequest request;
    request.color = true;
    // The same float-to-8-bit rounding as drawn fragments (round half to even in float, as llvmpipe).
    const float channels[4] = {c.x, c.y, c.z, c.w};
    for (int i = 0; i < 4; ++i)
        request.rgba[i] = raster::floatToUnorm8(channels[i]);
    const DrawColorBuffers targets = drawColorBuffers(ctx);
    const bool replacesAll = clearReplacesAll(state, view);
    for (int i = 0; i < targets.count; ++i) {
        view.color = ctx.drawSurface->writableColor(targets.buffers[i], replacesAll);
        // After writableColor, which may finish what was pending.
        raster::TriangleQueue& queue = queueForDrawSurface(ctx);
        queue.setTarget(state, view, nullptr, 0);
        queue.addClear(request);
    }
}

void clearBuffers(Context& ctx, GLbitfield mask) {
    validate(ctx);
    const raster::FramebufferView& view = ctx.pipeline.framebuffer;
    const raster::RasterState& state = ctx.pipeline.raster;
    if (mask & GL_COLOR_BUFFER_BIT) clearColorBuffers(ctx);
    if (mask & GL_ACCUM_BUFFER_BIT) clearAccumBuffer(ctx);
    raster::ClearRequest request;
    request.depth = (mask & GL_DEPTH_BUFFER_BIT) && view.depth && ctx.depth.writeMask;
    request.depth24 = static_cast<uint32_t>(std::lround(ctx.depth.clearValue * 0xFFFFFF));
    request.stencil = (mask & GL_STENCIL_BUFFER_BIT) && view.stencil;
    request.stencilValue = static_cast<uint8_t>(ctx.stencil.clearValue);
    request.stencilWriteMask = static_cast<uint8_t>(ctx.stencil.writeMask);
    if (!request.depth && !request.stencil) return;
    raster::TriangleQueue& queue = queueForDrawSurface(ctx);
    queue.setTarget(state, view, nullptr, 0);
    queue.addClear(request);
}

} // namespace

extern "C" {

void glClear(GLbitfield mask) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        constexpr GLbitfield kLegalBits =
            GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if (mask & ~kLegalBits) return setError(ctx, GL_INVALID_VALUE);
        // Selection and feedback clear nothing (Mesa 22, measured).
        if (ctx.drawSurface && ctx.renderMode.mode == GL_RENDER) clearBuffers(ctx, mask);
    });
}

void glClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        ctx.colorBuffer.clearColor = {clamp01(r), clamp01(g), clamp01(b), clamp01(a)};
    });
}

void glClearDepth(GLdouble depth) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        // Kept as a double: Mesa clears with the double (0.9 clears to 15099494, float 0.9 to 15099493).
        ctx.depth.clearValue = std::isnan(depth) ? 0.0 : std::clamp(depth, 0.0, 1.0);
    });
}

void glClearStencil(GLint value) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        ctx.stencil.clearValue = value;
    });
}

void glDepthFunc(GLenum func) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!isCompareFunc(func)) return setError(ctx, GL_INVALID_ENUM);
        ctx.depth.func = func;
        ctx.dirty |= kDirtyRaster;
    });
}

void glDepthMask(GLboolean flag) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        ctx.depth.writeMask = flag != GL_FALSE;
        ctx.dirty |= kDirtyRaster;
    });
}

void glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        const bool mask[4] = {r != GL_FALSE, g != GL_FALSE, b != GL_FALSE, a != GL_FALSE};
        std::copy_n(mask, 4, ctx.colorBuffer.writeMask);
        ctx.dirty |= kDirtyRaster;
    });
}

void glStencilMask(GLuint mask) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        ctx.stencil.writeMask = mask;
        ctx.dirty |= kDirtyRaster;
    });
}

void glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (width < 0 || height < 0) return setError(ctx, GL_INVALID_VALUE);
        ctx.scissor.x = x;
        ctx.scissor.y = y;
        ctx.scissor.width = width;
        ctx.scissor.height = height;
        ctx.dirty |= kDirtyRaster;
    });
}

void glCullFace(GLenum mode) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!isFace(mode)) return setError(ctx, GL_INVALID_ENUM);
        ctx.polygon.cullFaceMode = mode;
        ctx.dirty |= kDirtyPolygon;
    });
}

void glFrontFace(GLenum mode) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (mode != GL_CW && mode != GL_CCW) return setError(ctx, GL_INVALID_ENUM);
        ctx.polygon.frontFace = mode;
        ctx.dirty |= kDirtyPolygon;
    });
}

void glPolygonMode(GLenum face, GLenum mode) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!isFace(face) || !isPolygonMode(mode)) return setError(ctx, GL_INVALID_ENUM);
        if (face != GL_BACK) ctx.polygon.frontMode = mode;
        if (face != GL_FRONT) ctx.polygon.backMode = mode;
        ctx.dirty |= kDirtyPolygon;
    });
}

void glPolygonOffset(GLfloat factor, GLfloat units) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        ctx.polygon.offsetFactor = factor;
        ctx.polygon.offsetUnits = units;
        ctx.dirty |= kDirtyRaster;
    });
}

void glShadeModel(GLenum mode) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        // GL_PHONG_WIN (GL_WIN_phong_shading) lights every fragment from the interpolated normal.
        if (mode != GL_FLAT && mode != GL_SMOOTH && mode != GL_PHONG_WIN)
            return setError(ctx, GL_INVALID_ENUM);
        ctx.lighting.shadeModel = mode;
        ctx.dirty |= kDirtyRaster | kDirtyLighting;
    });
}

void glPointSize(GLfloat size) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!(size > 0.0f)) return setError(ctx, GL_INVALID_VALUE);
        ctx.pointLine.pointSize = size;
        ctx.dirty |= kDirtyRaster;
    });
}

void glLineWidth(GLfloat width) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!(width > 0.0f)) return setError(ctx, GL_INVALID_VALUE);
        ctx.pointLine.lineWidth = width;
        ctx.dirty |= kDirtyRaster;
    });
}

void glLineStipple(GLint factor, GLushort pattern) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        ctx.pointLine.lineStippleFactor = std::clamp(factor, 1, 256);
        ctx.pointLine.lineStipplePattern = pattern;
        ctx.dirty |= kDirtyRaster;
    });
}

void glClipPlane(GLenum plane, const GLdouble* equation) {
    if (!equation) return;
    const Vec4 objectPlane{static_cast<float>(equation[0]), static_cast<float>(equation[1]),
                           static_cast<float>(equation[2]), static_cast<float>(equation[3])};
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        const unsigned index = plane - GL_CLIP_PLANE0;
        if (index >= static_cast<unsigned>(kMaxClipPlanes)) return setError(ctx, GL_INVALID_ENUM);
        // Stored in eye space: the plane times the inverse of the modelview current now (GL 1.5 2.12).
        Mat4 inverseModelview = Mat4::identity();
        ctx.modelview.top().inverse(&inverseModelview);
        // A plane is a row vector: eyePlane = objectPlane * inverse = transpose(inverse) * objectPlane.
        const Vec4 eyePlane = inverseModelview.transposed().transform(objectPlane);
        ctx.transform.eyeClipPlanes[index] = eyePlane;
        ctx.dirty |= kDirtyClipPlanes;
    });
}

void glGetClipPlane(GLenum plane, GLdouble* equation) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        const unsigned index = plane - GL_CLIP_PLANE0;
        if (index >= static_cast<unsigned>(kMaxClipPlanes)) return setError(ctx, GL_INVALID_ENUM);
        if (!equation) return;
        const Vec4& eyePlane = ctx.transform.eyeClipPlanes[index];
        for (int i = 0; i < 4; ++i)
            equation[i] = eyePlane[i];
    });
}

void glHint(GLenum target, GLenum mode) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE)
            return setError(ctx, GL_INVALID_ENUM);
        switch (target) {
        case GL_PERSPECTIVE_CORRECTION_HINT:
            ctx.hints.perspectiveCorrection = mode;
            break;
        case GL_POINT_SMOOTH_HINT:
            ctx.hints.pointSmooth = mode;
            break;
        case GL_LINE_SMOOTH_HINT:
            ctx.hints.lineSmooth = mode;
            break;
        case GL_POLYGON_SMOOTH_HINT:
            ctx.hints.polygonSmooth = mode;
            break;
        case GL_FOG_HINT:
            ctx.hints.fog = mode;
            break;
        case GL_PHONG_HINT_WIN:
            ctx.hints.phong = mode;
            break;
        default:
            return setError(ctx, GL_INVALID_ENUM);
        }
        // Three hints choose accuracy modes (validate.cpp).
        ctx.dirty |= kDirtyRaster | kDirtyLighting | kDirtyFog;
    });
}

} // extern "C"
