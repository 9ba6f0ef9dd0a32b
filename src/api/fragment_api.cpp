// Per-fragment operation setters (GL 1.5 sections 4.1.4-4.1.10): alpha test, stencil test, blending
// (with GL 1.4's constant colour, separate functions and equations) and the logic op.

#include "context/submit.h"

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

bool isStencilOp(GLenum op) {
    constexpr GLenum kOps[] = {GL_KEEP, GL_ZERO,   GL_REPLACE,   GL_INCR,
                               GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
    return std::find(std::begin(kOps), std::end(kOps), op) != std::end(kOps);
}

// Mesa with llvmpipe accepts every factor on both sides: SRC_COLOR and friends as source factors are
// GL 1.4, SRC_ALPHA_SATURATE as a destination factor comes with ARB_blend_func_extended.
bool isBlendFactor(GLenum factor) {
    constexpr GLenum kFactors[] = {GL_ZERO,
                                   GL_ONE,
                                   GL_SRC_COLOR,
                                   GL_ONE_MINUS_SRC_COLOR,
                                   GL_DST_COLOR,
                                   GL_ONE_MINUS_DST_COLOR,
                                   GL_SRC_ALPHA,
                                   GL_ONE_MINUS_SRC_ALPHA,
                                   GL_DST_ALPHA,
                                   GL_ONE_MINUS_DST_ALPHA,
                                   GL_CONSTANT_COLOR,
                                   GL_ONE_MINUS_CONSTANT_COLOR,
                                   GL_CONSTANT_ALPHA,
                                   GL_ONE_MINUS_CONSTANT_ALPHA,
                                   GL_SRC_ALPHA_SATURATE};
    return std::find(std::begin(kFactors), std::end(kFactors), factor) != std::end(kFactors);
}

bool isBlendEquation(GLenum mode) {
    constexpr GLenum kModes[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
    return std::find(std::begin(kModes), std::end(kModes), mode) != std::end(kModes);
}

float clamp01(float value) {
    return std::isnan(value) ? 0.0f : std::clamp(value, 0.0f, 1.0f);
}

void setBlendFunc(GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha, GLenum dstAlpha) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!isBlendFactor(srcRGB) || !isBlendFactor(dstRGB) || !isBlendFactor(srcAlpha) ||
            !isBlendFactor(dstAlpha))
            return setError(ctx, GL_INVALID_ENUM);
        ColorBufferState& color = ctx.colorBuffer;
        color.blendSrcRGB = srcRGB;
        color.blendDstRGB = dstRGB;
        color.blendSrcAlpha = srcAlpha;
        color.blendDstAlpha = dstAlpha;
        ctx.dirty |= kDirtyRaster;
    });
}

void setBlendEquation(GLenum modeRGB, GLenum modeAlpha) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!isBlendEquation(modeRGB) || !isBlendEquation(modeAlpha)) return setError(ctx, GL_INVALID_ENUM);
        ctx.colorBuffer.blendEquationRGB = modeRGB;
        ctx.colorBuffer.blendEquationAlpha = modeAlpha;
        ctx.dirty |= kDirtyRaster;
    });
}

} // namespace

extern "C" {

void glAlphaFunc(GLenum func, GLclampf ref) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!isCompareFunc(func)) return setError(ctx, GL_INVALID_ENUM);
        ctx.colorBuffer.alphaFunc = func;
        ctx.colorBuffer.alphaRef = clamp01(ref);
        ctx.dirty |= kDirtyRaster;
    });
}

void glStencilFunc(GLenum func, GLint ref, GLuint mask) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!isCompareFunc(func)) return setError(ctx, GL_INVALID_ENUM);
        ctx.stencil.func = func;
        ctx.stencil.ref = ref;
        ctx.stencil.valueMask = mask;
        ctx.dirty |= kDirtyRaster;
    });
}

void glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!isStencilOp(fail) || !isStencilOp(zfail) || !isStencilOp(zpass))
            return setError(ctx, GL_INVALID_ENUM);
        ctx.stencil.fail = fail;
        ctx.stencil.depthFail = zfail;
        ctx.stencil.depthPass = zpass;
        ctx.dirty |= kDirtyRaster;
    });
}

void glBlendFunc(GLenum sfactor, GLenum dfactor) {
    setBlendFunc(sfactor, dfactor, sfactor, dfactor);
}

void glBlendFuncSeparate(GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha, GLenum dstAlpha) {
    setBlendFunc(srcRGB, dstRGB, srcAlpha, dstAlpha);
}

void glBlendEquation(GLenum mode) {
    setBlendEquation(mode, mode);
}

void glBlendEquationSeparate(GLenum modeRGB, GLenum modeAlpha) {
    setBlendEquation(modeRGB, modeAlpha);
}

void glBlendColor(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        // Clamped when specified (GL 1.5 section 4.1.7), so glGet reads it clamped, as Mesa does.
        ctx.colorBuffer.blendColor = {clamp01(red), clamp01(green), clamp01(blue), clamp01(alpha)};
        ctx.dirty |= kDirtyRaster;
    });
}

// GL_EXT_blend_color, GL_EXT_blend_minmax and GL_EXT_blend_func_separate names, exported by Mesa.
void glBlendColorEXT(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
    glBlendColor(red, green, blue, alpha);
}

void glBlendEquationEXT(GLenum mode) {
    glBlendEquation(mode);
}

void glBlendFuncSeparateEXT(GLenum srcRGB, GLenum dstRGB, GLenum srcAlpha, GLenum dstAlpha) {
    glBlendFuncSeparate(srcRGB, dstRGB, srcAlpha, dstAlpha);
}

void glLogicOp(GLenum opcode) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (opcode < GL_CLEAR || opcode > GL_SET) return setError(ctx, GL_INVALID_ENUM);
        ctx.colorBuffer.logicOp = opcode;
        ctx.dirty |= kDirtyRaster;
    });
}

} // extern "C"
