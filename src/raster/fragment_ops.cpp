#include "raster/fragment_ops.h"

#include "raster/fixed_point.h"

#include <algorithm>

namespace swgl::raster {

PixelBounds scissorBounds(const RasterState& state, const FramebufferView& fb) {
    PixelBounds bounds{0, 0, std::max(fb.width, 0), std::max(fb.height, 0)};
    if (state.scissorTest) {
        // Computed in 64 bits: x + width may exceed INT_MAX for a hostile scissor box.
        const int64_t sx1 = int64_t(state.scissor.x) + std::max(state.scissor.width, 0);
        const int64_t sy1 = int64_t(state.scissor.y) + std::max(state.scissor.height, 0);
        bounds.x0 = std::max(bounds.x0, state.scissor.x);
        bounds.y0 = std::max(bounds.y0, state.scissor.y);
        bounds.x1 = int(std::min<int64_t>(bounds.x1, sx1));
        bounds.y1 = int(std::min<int64_t>(bounds.y1, sy1));
    }
    return bounds;
}

bool compareDepth(CompareFunc func, uint32_t fragmentDepth, uint32_t storedDepth) {
    switch (func) {
    case CompareFunc::Never:
        return false;
    case CompareFunc::Less:
        return fragmentDepth < storedDepth;
    case CompareFunc::Equal:
        return fragmentDepth == storedDepth;
    case CompareFunc::LessEqual:
        return fragmentDepth <= storedDepth;
    case CompareFunc::Greater:
        return fragmentDepth > storedDepth;
    case CompareFunc::NotEqual:
        return fragmentDepth != storedDepth;
    case CompareFunc::GreaterEqual:
        return fragmentDepth >= storedDepth;
    case CompareFunc::Always:
        return true;
    }
    return false;
}

namespace {

// GL 1.5 4.1.6: with the test disabled (or no depth buffer) the fragment passes and the buffer is
// left alone. The stored word keeps its upper 8 bits (FramebufferView uses only the low 24).
bool depthTestAndWrite(const RasterState& state, const FramebufferView& fb, const Fragment& fragment) {
    if (!state.depthTest || fb.depth == nullptr) return true;
    uint32_t& stored = fb.depth[size_t(fragment.y) * size_t(fb.width) + size_t(fragment.x)];
    if (!compareDepth(state.depthFunc, fragment.depth24, stored & kDepthMax)) return false;
    if (state.depthWrite) stored = (stored & ~kDepthMax) | fragment.depth24;
    return true;
}

void writeColor(const RasterState& state, const FramebufferView& fb, const Fragment& fragment) {
    if (fb.color == nullptr) return;
    uint8_t* pixel = fb.color + (size_t(fragment.y) * size_t(fb.width) + size_t(fragment.x)) * 4;
    const float* rgba = fragment.varyings + state.colorVarying;
    for (int channel = 0; channel < 4; ++channel) {
        if (state.colorWrite[channel]) pixel[channel] = floatToUnorm8(rgba[channel]);
    }
}

} // namespace

void writeFragment(const RasterState& state, const FramebufferView& fb, const Fragment& fragment) {
    // Alpha test and stencil test go here, in that order.
    if (!depthTestAndWrite(state, fb, fragment)) return;
    // Blending goes here.
    writeColor(state, fb, fragment);
}

} // namespace swgl::raster
