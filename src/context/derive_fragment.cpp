#include "context/derive_fragment.h"

#include "context/context.h"

#include <GL/glext.h>

#include <algorithm>
#include <cmath>

namespace swgl::context {

namespace {

// llvmpipe's GL_ALIASED_POINT_SIZE_RANGE and GL_ALIASED_LINE_WIDTH_RANGE, both 1..255 in Mesa 22.
constexpr float kMinLineWidth = 1.0f, kMaxLineWidth = 255.0f;

raster::CompareFunc toCompareFunc(GLenum func) {
    // GL_NEVER .. GL_ALWAYS are 0x0200 .. 0x0207 in the same order as CompareFunc.
    return static_cast<raster::CompareFunc>(func - GL_NEVER);
}

struct FactorName {
    GLenum name;
    raster::BlendFactor factor;
};

constexpr FactorName kBlendFactors[] = {
    {GL_ZERO, raster::BlendFactor::Zero},
    {GL_ONE, raster::BlendFactor::One},
    {GL_SRC_COLOR, raster::BlendFactor::SrcColor},
    {GL_ONE_MINUS_SRC_COLOR, raster::BlendFactor::OneMinusSrcColor},
    {GL_DST_COLOR, raster::BlendFactor::DstColor},
    {GL_ONE_MINUS_DST_COLOR, raster::BlendFactor::OneMinusDstColor},
    {GL_SRC_ALPHA, raster::BlendFactor::SrcAlpha},
    {GL_ONE_MINUS_SRC_ALPHA, raster::BlendFactor::OneMinusSrcAlpha},
    {GL_DST_ALPHA, raster::BlendFactor::DstAlpha},
    {GL_ONE_MINUS_DST_ALPHA, raster::BlendFactor::OneMinusDstAlpha},
    {GL_CONSTANT_COLOR, raster::BlendFactor::ConstantColor},
    {GL_ONE_MINUS_CONSTANT_COLOR, raster::BlendFactor::OneMinusConstantColor},
    {GL_CONSTANT_ALPHA, raster::BlendFactor::ConstantAlpha},
    {GL_ONE_MINUS_CONSTANT_ALPHA, raster::BlendFactor::OneMinusConstantAlpha},
    {GL_SRC_ALPHA_SATURATE, raster::BlendFactor::SrcAlphaSaturate},
};

raster::BlendFactor toBlendFactor(GLenum name) {
    for (const FactorName& entry : kBlendFactors)
        if (entry.name == name) return entry.factor;
    return raster::BlendFactor::One; // setters accept only the names above
}

raster::BlendEquation toBlendEquation(GLenum equation) {
    switch (equation) {
    case GL_FUNC_SUBTRACT:
        return raster::BlendEquation::Subtract;
    case GL_FUNC_REVERSE_SUBTRACT:
        return raster::BlendEquation::ReverseSubtract;
    case GL_MIN:
        return raster::BlendEquation::Min;
    case GL_MAX:
        return raster::BlendEquation::Max;
    default:
        return raster::BlendEquation::Add;
    }
}

raster::StencilOp toStencilOp(GLenum op) {
    switch (op) {
    case GL_ZERO:
        return raster::StencilOp::Zero;
    case GL_REPLACE:
        return raster::StencilOp::Replace;
    case GL_INCR:
        return raster::StencilOp::Incr;
    case GL_DECR:
        return raster::StencilOp::Decr;
    case GL_INVERT:
        return raster::StencilOp::Invert;
    case GL_INCR_WRAP:
        return raster::StencilOp::IncrWrap;
    case GL_DECR_WRAP:
        return raster::StencilOp::DecrWrap;
    default:
        return raster::StencilOp::Keep;
    }
}

// The blend colour (clamped to [0, 1] by glBlendColor, GL 1.4 section 4.1.7) is used as unorm8,
// like the other blend inputs.
uint8_t toUnorm8(float value) {
    const float clamped = value > 0.0f ? (value < 1.0f ? value : 1.0f) : 0.0f; // NaN -> 0
    return static_cast<uint8_t>(std::nearbyint(clamped * 255.0f));
}

void deriveBlend(const ColorBufferState& color, raster::BlendState& blend) {
    blend.enabled = color.blend;
    blend.srcRGB = toBlendFactor(color.blendSrcRGB);
    blend.dstRGB = toBlendFactor(color.blendDstRGB);
    blend.srcAlpha = toBlendFactor(color.blendSrcAlpha);
    blend.dstAlpha = toBlendFactor(color.blendDstAlpha);
    blend.equationRGB = toBlendEquation(color.blendEquationRGB);
    blend.equationAlpha = toBlendEquation(color.blendEquationAlpha);
    const Vec4& c = color.blendColor;
    const float constant[4] = {c.x, c.y, c.z, c.w};
    for (int i = 0; i < 4; ++i)
        blend.constantColor[i] = toUnorm8(constant[i]);
}

// GL 1.5 4.1.5: the reference is clamped to [0, 2^s - 1]; masks apply to the s stencil bits. With
// no stencil buffer the test always passes (the rasterizer also skips it without one).
void deriveStencil(const Context& ctx, raster::StencilState& stencil) {
    const bool haveStencil = ctx.drawSurface && ctx.drawSurface->stencilBits() > 0;
    stencil.enabled = ctx.stencil.test && haveStencil;
    stencil.func = toCompareFunc(ctx.stencil.func);
    stencil.ref = static_cast<uint8_t>(std::clamp(ctx.stencil.ref, 0, 255));
    stencil.valueMask = static_cast<uint8_t>(ctx.stencil.valueMask);
    stencil.writeMask = static_cast<uint8_t>(ctx.stencil.writeMask);
    stencil.fail = toStencilOp(ctx.stencil.fail);
    stencil.depthFail = toStencilOp(ctx.stencil.depthFail);
    stencil.depthPass = toStencilOp(ctx.stencil.depthPass);
}

} // namespace

void deriveFragmentState(const Context& ctx, raster::RasterState& raster) {
    raster.lineWidth = std::clamp(ctx.pointLine.lineWidth, kMinLineWidth, kMaxLineWidth);
    raster.lineStipple = ctx.pointLine.lineStipple;
    raster.lineStippleFactor = ctx.pointLine.lineStippleFactor;
    raster.lineStipplePattern = ctx.pointLine.lineStipplePattern;
    raster.polygonStipple = ctx.polygon.stipple;
    raster.polygonStipplePattern = ctx.polygonStipple.pattern;
    raster.offsetFill = ctx.polygon.offsetFill;
    raster.offsetLine = ctx.polygon.offsetLine;
    raster.offsetPoint = ctx.polygon.offsetPoint;
    raster.offsetFactor = ctx.polygon.offsetFactor;
    raster.offsetUnits = ctx.polygon.offsetUnits;
    raster.alphaTest = ctx.colorBuffer.alphaTest;
    raster.alphaFunc = toCompareFunc(ctx.colorBuffer.alphaFunc);
    raster.alphaRef = ctx.colorBuffer.alphaRef;
    deriveStencil(ctx, raster.stencil);
    deriveBlend(ctx.colorBuffer, raster.blend);
    raster.logicOpEnabled = ctx.colorBuffer.colorLogicOp;
    raster.logicOp = static_cast<raster::LogicOp>(ctx.colorBuffer.logicOp - GL_CLEAR);
}

} // namespace swgl::context
