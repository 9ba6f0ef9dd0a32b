#include "raster/fragment_ops.h"

#include "raster/blend.h"
#include "raster/compare.h"
#include "raster/fixed_point.h"
#include "raster/stencil.h"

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

namespace {

// One comparison for the depth, stencil and alpha tests: "fragment value FUNC stored value".

size_t pixelIndex(const FramebufferView& fb, const Fragment& fragment) {
    return size_t(fragment.y) * size_t(fb.width) + size_t(fragment.x);
}

// GL 1.5 4.1.4: llvmpipe compares the fragment's float alpha with the float reference (clamped to
// [0, 1] by glAlphaFunc) before any conversion to the 8-bit target.
bool alphaTestPasses(const RasterState& state, const float* rgba) {
    if (!state.alphaTest) return true;
    return compareValues(state.alphaFunc, rgba[3], state.alphaRef);
}

// GL 1.5 4.1.6: with the test disabled (or no depth buffer) the fragment passes and the buffer is
// left alone. The stored word keeps its upper 8 bits (FramebufferView uses only the low 24).
bool depthTestAndWrite(const RasterState& state, const FramebufferView& fb, const Fragment& fragment) {
    if (!state.depthTest || fb.depth == nullptr) return true;
    uint32_t& stored = fb.depth[pixelIndex(fb, fragment)];
    if (!fragment.depthTestPassed && !compareDepth(state.depthFunc, fragment.depth24, stored & kDepthMax))
        return false;
    if (state.depthWrite) stored = (stored & ~kDepthMax) | fragment.depth24;
    return true;
}

// Stencil (4.1.5) and depth (4.1.6) together: the depth result chooses the stencil operation.
bool stencilAndDepthPass(const RasterState& state, const FramebufferView& fb, const Fragment& fragment) {
    const StencilState& stencil = state.stencil;
    if (!stencil.enabled || fb.stencil == nullptr) return depthTestAndWrite(state, fb, fragment);
    uint8_t& stored = fb.stencil[pixelIndex(fb, fragment)];
    if (!stencilTestPasses(stencil, stored)) {
        stored = applyStencilOp(stencil, stencil.fail, stored);
        return false;
    }
    const bool depthPasses = depthTestAndWrite(state, fb, fragment);
    stored = applyStencilOp(stencil, depthPasses ? stencil.depthPass : stencil.depthFail, stored);
    return depthPasses;
}

void writeColor(const RasterState& state, const FramebufferView& fb, const Fragment& fragment,
                const float* rgba) {
    if (fb.color == nullptr) return;
    uint8_t* pixel = fb.color + pixelIndex(fb, fragment) * 4;
    uint8_t color[4];
    for (int channel = 0; channel < 4; ++channel)
        color[channel] = floatToUnorm8(rgba[channel]);
    // 4.1.8 / 4.1.10: with a logic op enabled, blending is skipped for RGBA targets.
    if (state.logicOpEnabled) {
        applyLogicOp(state.logicOp, pixel, color);
    } else if (state.blend.enabled) {
        blendPixel(state.blend, pixel, color);
    }
    for (int channel = 0; channel < 4; ++channel) {
        if (state.colorWrite[channel]) pixel[channel] = color[channel];
    }
}

} // namespace

bool compareDepth(CompareFunc func, uint32_t fragmentDepth, uint32_t storedDepth) {
    return compareValues(func, fragmentDepth, storedDepth);
}

bool isSimpleFragmentPath(const RasterState& state, const FramebufferView& fb) {
    return !state.shading.enabled && isSimpleAfterShading(state, fb);
}

bool isSimpleAfterShading(const RasterState& state, const FramebufferView& fb) {
    const bool allChannels =
        state.colorWrite[0] && state.colorWrite[1] && state.colorWrite[2] && state.colorWrite[3];
    return fb.color && allChannels && !state.alphaTest && !(state.stencil.enabled && fb.stencil) &&
           !state.logicOpEnabled && !state.blend.enabled && !state.polygonStipple;
}

bool earlyDepthTest(const RasterState& state, const FramebufferView& fb) {
    return state.depthTest && fb.depth != nullptr && !state.alphaTest &&
           !(state.stencil.enabled && fb.stencil);
}

bool depthTestPasses(const RasterState& state, const FramebufferView& fb, int x, int y, uint32_t depth24) {
    const uint32_t stored = fb.depth[size_t(y) * size_t(fb.width) + size_t(x)];
    return compareDepth(state.depthFunc, depth24, stored & kDepthMax);
}

void useProvokingColors(int colorVarying, int secondaryVarying, const float* provoking, float* varyings) {
    std::copy_n(provoking + colorVarying, 4, varyings + colorVarying);
    if (secondaryVarying >= 0) std::copy_n(provoking + secondaryVarying, 3, varyings + secondaryVarying);
}

void writeFragment(const RasterState& state, const FramebufferView& fb, const Fragment& fragment) {
    // Texturing, colour sum, fog and per-pixel lighting come first (GL 1.5 sections 3.8-3.10).
    float shaded[4];
    const float* rgba = fragment.varyings + state.colorVarying;
    if (state.shading.enabled) {
        shadeFragment(state.shading, {fragment.x, fragment.y, fragment.varyings, fragment.texDerivatives},
                      shaded);
        rgba = shaded;
    }
    writeShadedFragment(state, fb, fragment, rgba);
}

void writeShadedFragment(const RasterState& state, const FramebufferView& fb, const Fragment& fragment,
                         const float rgba[4]) {
    if (!alphaTestPasses(state, rgba)) return;
    if (!stencilAndDepthPass(state, fb, fragment)) return;
    writeColor(state, fb, fragment, rgba);
}

} // namespace swgl::raster
