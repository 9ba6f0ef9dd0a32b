#include "raster/blend.h"

#include <algorithm>

namespace swgl::raster {

namespace {

struct BlendInputs {
    const uint8_t* src;
    const uint8_t* dst;
    const uint8_t* constant;
};

// The factor of table 4.1 for one channel, in unorm8.
uint8_t factorValue(BlendFactor factor, int channel, const BlendInputs& in) {
    switch (factor) {
    case BlendFactor::Zero:
        return 0;
    case BlendFactor::One:
        return 255;
    case BlendFactor::SrcColor:
        return in.src[channel];
    case BlendFactor::OneMinusSrcColor:
        return uint8_t(255 - in.src[channel]);
    case BlendFactor::DstColor:
        return in.dst[channel];
    case BlendFactor::OneMinusDstColor:
        return uint8_t(255 - in.dst[channel]);
    case BlendFactor::SrcAlpha:
        return in.src[3];
    case BlendFactor::OneMinusSrcAlpha:
        return uint8_t(255 - in.src[3]);
    case BlendFactor::DstAlpha:
        return in.dst[3];
    case BlendFactor::OneMinusDstAlpha:
        return uint8_t(255 - in.dst[3]);
    case BlendFactor::ConstantColor:
        return in.constant[channel];
    case BlendFactor::OneMinusConstantColor:
        return uint8_t(255 - in.constant[channel]);
    case BlendFactor::ConstantAlpha:
        return in.constant[3];
    case BlendFactor::OneMinusConstantAlpha:
        return uint8_t(255 - in.constant[3]);
    case BlendFactor::SrcAlphaSaturate:
        // min(As, 1 - Ad) for colour, 1 for alpha.
        return channel == 3 ? 255 : std::min<uint8_t>(in.src[3], uint8_t(255 - in.dst[3]));
    }
    return 0;
}

uint8_t combine(BlendEquation equation, uint8_t src, uint8_t dst, uint8_t weightedSrc, uint8_t weightedDst) {
    switch (equation) {
    case BlendEquation::Add:
        return uint8_t(std::min(255, weightedSrc + weightedDst));
    case BlendEquation::Subtract:
        return uint8_t(std::max(0, weightedSrc - weightedDst));
    case BlendEquation::ReverseSubtract:
        return uint8_t(std::max(0, weightedDst - weightedSrc));
    case BlendEquation::Min:
        return std::min(src, dst);
    case BlendEquation::Max:
        return std::max(src, dst);
    }
    return src;
}

uint8_t logicOpValue(LogicOp op, uint8_t s, uint8_t d) {
    switch (op) {
    case LogicOp::Clear:
        return 0;
    case LogicOp::And:
        return s & d;
    case LogicOp::AndReverse:
        return s & ~d;
    case LogicOp::Copy:
        return s;
    case LogicOp::AndInverted:
        return ~s & d;
    case LogicOp::Noop:
        return d;
    case LogicOp::Xor:
        return s ^ d;
    case LogicOp::Or:
        return s | d;
    case LogicOp::Nor:
        return ~(s | d);
    case LogicOp::Equiv:
        return ~(s ^ d);
    case LogicOp::Invert:
        return ~d;
    case LogicOp::OrReverse:
        return s | ~d;
    case LogicOp::CopyInverted:
        return ~s;
    case LogicOp::OrInverted:
        return ~s | d;
    case LogicOp::Nand:
        return ~(s & d);
    case LogicOp::Set:
        return 0xFF;
    }
    return s;
}

} // namespace

void blendPixel(const BlendState& blend, const uint8_t dst[4], uint8_t color[4]) {
    const uint8_t src[4] = {color[0], color[1], color[2], color[3]};
    const BlendInputs in{src, dst, blend.constantColor};
    for (int channel = 0; channel < 4; ++channel) {
        const bool alpha = channel == 3;
        const BlendFactor srcFactor = alpha ? blend.srcAlpha : blend.srcRGB;
        const BlendFactor dstFactor = alpha ? blend.dstAlpha : blend.dstRGB;
        const uint8_t weightedSrc = multiplyUnorm8(src[channel], factorValue(srcFactor, channel, in));
        const uint8_t weightedDst = multiplyUnorm8(dst[channel], factorValue(dstFactor, channel, in));
        color[channel] = combine(alpha ? blend.equationAlpha : blend.equationRGB, src[channel], dst[channel],
                                 weightedSrc, weightedDst);
    }
}

void applyLogicOp(LogicOp op, const uint8_t dst[4], uint8_t color[4]) {
    for (int channel = 0; channel < 4; ++channel)
        color[channel] = uint8_t(logicOpValue(op, color[channel], dst[channel]));
}

} // namespace swgl::raster
