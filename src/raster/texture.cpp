#include "raster/texture.h"

#include "raster/fixed_point.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

// Sampling of texture unit 0 the way llvmpipe (Mesa 22) does it, measured with throwaway OSMesa probes
// on random 4x4 RGBA8 textures over stretched quads (every pixel, every channel exact):
// - NEAREST: texel floor(s * width) in float, then the wrap mode on the integer index.
// - LINEAR with REPEAT or CLAMP_TO_EDGE on both axes (llvmpipe's 8-bit "AoS" path): the coordinate goes
//   to 8 fractional bits, u = round(s * width * 256) - 128; texel floor(u / 256) and the next one, each
//   wrapped; weight u & 255; each 1D lerp is (a * 256 + (b - a) * w + 128) >> 8, first along s on both
//   rows, then along t.
// - LINEAR with CLAMP, CLAMP_TO_BORDER or MIRRORED_REPEAT on either axis is filtered in float, as GL
//   1.5 section 3.8.8 writes it (llvmpipe's SoA path; weights are float there too).
// - Minification and mipmaps from the derivatives over each 2x2 quad of pixels (the rasterizer's
//   TexCoordDerivatives): the exact rho, the min filter past rho = 1, the nearest level by the exact
//   lambda, the blend of two levels by a piecewise-linear one (minify below). Measured on mipmapped
//   ground planes under every min filter: the same bytes but for a pixel.

namespace swgl::raster {

namespace {

struct Texel {
    float rgba[4];
};

// i modulo size in [0, size): a mask for the usual power-of-two sizes (two's complement gives the same
// for negative i), else one division.
int repeatIndex(int i, int size) {
    if ((size & (size - 1)) == 0) return i & (size - 1);
    const int remainder = i % size;
    return remainder < 0 ? remainder + size : remainder;
}

// Integer coordinate i in [0, size) after the wrap, or -1 for "use the border colour".
int wrapIndex(int i, int size, TextureWrap wrap) {
    switch (wrap) {
    case TextureWrap::Repeat:
        return repeatIndex(i, size);
    case TextureWrap::ClampToBorder:
        return i < 0 || i >= size ? -1 : i;
    case TextureWrap::Clamp: // CLAMP's texels outside the image are border texels (section 3.8.8)
        return i < 0 || i >= size ? -1 : i;
    default:
        return std::clamp(i, 0, size - 1);
    }
}

// GL 1.5 section 3.8.7: MIRRORED_REPEAT reflects the coordinate: fract(s) on even, 1 - fract(s) on odd
// integer parts.
float mirror(float s) {
    const float integer = std::floor(s);
    const float fraction = s - integer;
    return std::fmod(integer, 2.0f) == 0.0f ? fraction : 1.0f - fraction;
}

// The coordinate before it is scaled by the size: CLAMP clamps it to [0, 1] (section 3.8.7).
float wrapCoordinate(float s, TextureWrap wrap) {
    if (wrap == TextureWrap::Clamp) return std::clamp(s, 0.0f, 1.0f);
    if (wrap == TextureWrap::MirroredRepeat) return mirror(s);
    return s;
}

// After mirroring, indices clamp to the edge.
TextureWrap indexWrap(TextureWrap wrap) {
    return wrap == TextureWrap::MirroredRepeat ? TextureWrap::ClampToEdge : wrap;
}

const uint8_t* texelBytes(const TextureLevel& level, int i, int j) {
    return level.texels + (static_cast<size_t>(j) * level.width + i) * 4;
}

// k / 255.0f for every byte k, looked up: the same floats without a division a channel.
struct UnormToFloat {
    float value[256];
    constexpr UnormToFloat() : value() {
        for (int k = 0; k < 256; ++k)
            value[k] = float(k) / 255.0f;
    }
};
constexpr UnormToFloat kUnormToFloat;

Texel fetch(const TextureView& view, const TextureLevel& level, int i, int j) {
    Texel texel;
    if (i < 0 || j < 0) {
        std::copy_n(view.borderColor, 4, texel.rgba);
        return texel;
    }
    const uint8_t* bytes = texelBytes(level, i, j);
    for (int c = 0; c < 4; ++c)
        texel.rgba[c] = kUnormToFloat.value[bytes[c]];
    return texel;
}

// A float that is not finite would make the integer conversions undefined; it samples texel 0.
float finiteOrZero(float value) {
    return std::isfinite(value) ? value : 0.0f;
}

// Keeps s * size well inside int range: beyond 2^20 texels repetition has no fractional bits left.
float limitScaled(float scaled) {
    return std::clamp(scaled, -1048576.0f, 1048576.0f);
}

Texel sampleNearest(const TextureView& view, const TextureLevel& level, float s, float t) {
    const float ws = wrapCoordinate(s, view.wrapS), wt = wrapCoordinate(t, view.wrapT);
    int i = static_cast<int>(std::floor(limitScaled(ws * level.width)));
    int j = static_cast<int>(std::floor(limitScaled(wt * level.height)));
    // NEAREST never reads the border of a CLAMP texture: s = 1 picks the last texel (section 3.8.8).
    const auto nearestWrap = [](TextureWrap wrap) {
        return wrap == TextureWrap::Clamp ? TextureWrap::ClampToEdge : indexWrap(wrap);
    };
    i = wrapIndex(i, level.width, nearestWrap(view.wrapS));
    j = wrapIndex(j, level.height, nearestWrap(view.wrapT));
    return fetch(view, level, i, j);
}

bool usesEightBitPath(const TextureView& view) {
    const auto simple = [](TextureWrap wrap) {
        return wrap == TextureWrap::Repeat || wrap == TextureWrap::ClampToEdge;
    };
    return simple(view.wrapS) && simple(view.wrapT);
}

#if !defined(__SSE2__)
int lerp8(int a, int b, int weight) {
    return (a * 256 + (b - a) * weight + 128) >> 8;
}
#endif

Texel sampleLinearEightBit(const TextureView& view, const TextureLevel& level, float s, float t) {
    // Within 2^28 after limitScaled: the conversion rounds to nearest even, as nearbyint does.
    const int u = roundToNearestEven(limitScaled(s * level.width) * 256.0f) - 128;
    const int v = roundToNearestEven(limitScaled(t * level.height) * 256.0f) - 128;
    const int weightS = u & 255, weightT = v & 255;
    const int i0 = wrapIndex(u >> 8, level.width, view.wrapS),
              i1 = wrapIndex((u >> 8) + 1, level.width, view.wrapS);
    const int j0 = wrapIndex(v >> 8, level.height, view.wrapT),
              j1 = wrapIndex((v >> 8) + 1, level.height, view.wrapT);
    const uint8_t *a = texelBytes(level, i0, j0), *b = texelBytes(level, i1, j0);
    const uint8_t *c = texelBytes(level, i0, j1), *d = texelBytes(level, i1, j1);
    Texel texel;
#if defined(__SSE2__)
    // lerp8 on the four channels at once: a * 256 + (b - a) * weight is one multiply-add of the 16-bit
    // pairs (a, b - a) and (256, weight) into 32 bits; the same integers, and k / 255.0f in lanes.
    const __m128i zero = _mm_setzero_si128();
    const auto channels = [&](const uint8_t* texelAddress) {
        int word;
        std::memcpy(&word, texelAddress, 4);
        return _mm_unpacklo_epi8(_mm_cvtsi32_si128(word), zero); // four 16-bit channels
    };
    const auto lerpLanes = [&](__m128i from, __m128i to, int weight) { // 16-bit in, 32-bit out
        const __m128i pairs = _mm_unpacklo_epi16(from, _mm_sub_epi16(to, from));
        const __m128i factors = _mm_set1_epi32((weight << 16) | 256);
        return _mm_srai_epi32(_mm_add_epi32(_mm_madd_epi16(pairs, factors), _mm_set1_epi32(128)), 8);
    };
    const __m128i bottom = lerpLanes(channels(a), channels(b), weightS);
    const __m128i top = lerpLanes(channels(c), channels(d), weightS);
    const __m128i filtered = lerpLanes(_mm_packs_epi32(bottom, zero), _mm_packs_epi32(top, zero), weightT);
    _mm_storeu_ps(texel.rgba, _mm_div_ps(_mm_cvtepi32_ps(filtered), _mm_set1_ps(255.0f)));
#else
    for (int k = 0; k < 4; ++k) {
        const int bottom = lerp8(a[k], b[k], weightS), top = lerp8(c[k], d[k], weightS);
        texel.rgba[k] = kUnormToFloat.value[lerp8(bottom, top, weightT)];
    }
#endif
    return texel;
}

Texel sampleLinearFloat(const TextureView& view, const TextureLevel& level, float s, float t) {
    const float u = limitScaled(wrapCoordinate(s, view.wrapS) * level.width) - 0.5f;
    const float v = limitScaled(wrapCoordinate(t, view.wrapT) * level.height) - 0.5f;
    const float floorU = std::floor(u), floorV = std::floor(v);
    const float alpha = u - floorU, beta = v - floorV;
    const int i = static_cast<int>(floorU), j = static_cast<int>(floorV);
    const TextureWrap wrapS = indexWrap(view.wrapS), wrapT = indexWrap(view.wrapT);
    const int i0 = wrapIndex(i, level.width, wrapS), i1 = wrapIndex(i + 1, level.width, wrapS);
    const int j0 = wrapIndex(j, level.height, wrapT), j1 = wrapIndex(j + 1, level.height, wrapT);
    const Texel a = fetch(view, level, i0, j0), b = fetch(view, level, i1, j0),
                c = fetch(view, level, i0, j1), d = fetch(view, level, i1, j1);
    Texel texel;
    for (int k = 0; k < 4; ++k) {
        const float bottom = a.rgba[k] + alpha * (b.rgba[k] - a.rgba[k]);
        const float top = c.rgba[k] + alpha * (d.rgba[k] - c.rgba[k]);
        texel.rgba[k] = bottom + beta * (top - bottom);
    }
    return texel;
}

Texel sampleLevel(const TextureView& view, int level, TextureFilter filter, float s, float t) {
    const TextureLevel& image = view.levels[level];
    if (filter == TextureFilter::Nearest) return sampleNearest(view, image, s, t);
    return usesEightBitPath(view) ? sampleLinearEightBit(view, image, s, t)
                                  : sampleLinearFloat(view, image, s, t);
}

// rho squared (GL 1.5 equation 3.17 without its square roots): the larger squared length of (du/dx,
// dv/dx) and (du/dy, dv/dy), u and v in texels of the base level. The spec's rho, not the max-of-
// absolute-values approximation the spec allows: llvmpipe's, measured (every level choice of the
// mipmap conformance scenes the same).
float rhoSquaredOf(const TextureLevel& base, const TexCoordDerivatives& d) {
    const float dudx = d.dsdx * float(base.width), dvdx = d.dtdx * float(base.height);
    const float dudy = d.dsdy * float(base.width), dvdy = d.dtdy * float(base.height);
    return std::max(dudx * dudx + dvdx * dvdx, dudy * dudy + dvdy * dvdy);
}

// log2 as the exponent plus the mantissa less one: piecewise linear between powers of two, where it is
// exact (and off by up to 0.086 between them).
float piecewiseLinearLog2(float value) {
    const uint32_t bits = std::bit_cast<uint32_t>(value);
    const int exponent = int((bits >> 23) & 0xFF) - 127;
    const float mantissa = std::bit_cast<float>((bits & 0x7FFFFFu) | 0x3F800000u); // in [1, 2)
    return float(exponent) + (mantissa - 1.0f);
}

// Lambda (GL 1.4 equation 3.18) as llvmpipe computes it, measured on the mipmap conformance scenes
// (every level and blend weight the same): half the log2 of rho squared, moved by the bias and clamped
// to [minLod, maxLod]. The log2 is exact where nothing moves lambda and the nearest level is taken (or
// none), else piecewise linear (a blend of two levels, a bias, or a clamp within the levels). NaN
// stays NaN.
float lambdaOf(const TextureView& view, float rhoSquared) {
    const bool moved = view.lodBias != 0.0f || view.minLod > 0.0f || view.maxLod < float(view.levelCount - 1);
    const bool piecewise = moved || view.mipmap == MipmapFilter::Linear;
    const float lambda =
        view.lodBias + 0.5f * (piecewise ? piecewiseLinearLog2(rhoSquared) : std::log2(rhoSquared));
    return lambda < view.minLod ? view.minLod : lambda > view.maxLod ? view.maxLod : lambda;
}

// A minified fragment's texel (lambda > 0: llvmpipe switches there for every filter pair, where
// section 3.8.8 would switch at 0.5 for NEAREST_MIPMAP_* beside a LINEAR mag filter).
Texel minify(const TextureView& view, float lambda, float s, float t) {
    const int maxLevel = view.levelCount - 1;
    if (view.mipmap == MipmapFilter::None || maxLevel == 0) return sampleLevel(view, 0, view.minFilter, s, t);
    if (view.mipmap == MipmapFilter::Nearest) {
        // d = ceil(lambda + 1/2) - 1 past 1/2 (equation 3.22), at most the last level; lambda limited
        // first, so that the conversion stays in int range.
        lambda = std::min(lambda, float(maxLevel) + 1.0f);
        const int level = lambda <= 0.5f ? 0 : std::min(maxLevel, int(std::ceil(lambda + 0.5f)) - 1);
        return sampleLevel(view, level, view.minFilter, s, t);
    }
    if (!(lambda < float(maxLevel))) return sampleLevel(view, maxLevel, view.minFilter, s, t);
    const float lower = std::floor(lambda);
    const int level = int(lower);
    const float weight = lambda - lower;
    const Texel first = sampleLevel(view, level, view.minFilter, s, t);
    const Texel second = sampleLevel(view, level + 1, view.minFilter, s, t);
    Texel blended;
    for (int c = 0; c < 4; ++c)
        blended.rgba[c] = first.rgba[c] + weight * (second.rgba[c] - first.rgba[c]);
    return blended;
}

Texel sample(const TextureView& view, float s, float t, const TexCoordDerivatives* derivatives) {
    s = finiteOrZero(s);
    // A 1D texture's row read at its centre: every filter and wrap mode then reads that row alone.
    t = view.oneDimensional ? 0.5f : finiteOrZero(t);
    if (derivatives && view.needsLod()) {
        TexCoordDerivatives alongS = *derivatives;
        if (view.oneDimensional) alongS.dtdx = alongS.dtdy = 0.0f;
        const float lambda = lambdaOf(view, rhoSquaredOf(view.levels[0], alongS));
        if (lambda > 0.0f) return minify(view, lambda, s, t); // NaN: magnified
    }
    return sampleLevel(view, 0, view.magFilter, s, t);
}

float clamp01(float value) {
    return std::clamp(value, 0.0f, 1.0f);
}

// The texture functions of GL 1.5 tables 3.22 and 3.23. Texels are expanded so that L and I are in
// red, and an absent alpha is 1: the per-format rows then differ only in which parts they apply to.
struct FormatChannels {
    bool color; // the texture has colour (L, I, RGB): RGB rows use Ct (or Lt, It)
    bool alpha; // the texture has alpha (A, LA, I, RGBA)
};

FormatChannels channelsOf(TextureBaseFormat format) {
    switch (format) {
    case TextureBaseFormat::Alpha:
        return {false, true};
    case TextureBaseFormat::Luminance:
        return {true, false};
    case TextureBaseFormat::Rgb:
        return {true, false};
    default:
        return {true, true}; // LuminanceAlpha, Intensity, Rgba
    }
}

// One argument of GL_COMBINE: a source's colour or alpha read through its operand (table 3.20).
// `primary` is the fragment's colour before this unit; for unit 0 it is also the previous result.
struct CombineSources {
    const float* texel;
    const float* constant;
    const float* primary;

    const float* of(CombineSource source) const {
        return source == CombineSource::Texture    ? texel
               : source == CombineSource::Constant ? constant
                                                   : primary;
    }
};

void rgbArgument(const CombineSources& sources, CombineSource source, CombineOperand operand,
                 float argument[3]) {
    const float* value = sources.of(source);
    for (int c = 0; c < 3; ++c) {
        const bool alpha = operand == CombineOperand::SrcAlpha || operand == CombineOperand::OneMinusSrcAlpha;
        const float read = alpha ? value[3] : value[c];
        const bool inverted =
            operand == CombineOperand::OneMinusSrcColor || operand == CombineOperand::OneMinusSrcAlpha;
        argument[c] = inverted ? 1.0f - read : read;
    }
}

float alphaArgument(const CombineSources& sources, CombineSource source, CombineOperand operand) {
    const float read = sources.of(source)[3];
    return operand == CombineOperand::OneMinusSrcAlpha ? 1.0f - read : read;
}

// The function of table 3.19 on one channel; the dot products are done by the caller.
float combineChannel(CombineFunction function, float a0, float a1, float a2) {
    switch (function) {
    case CombineFunction::Replace:
        return a0;
    case CombineFunction::Modulate:
        return a0 * a1;
    case CombineFunction::Add:
        return a0 + a1;
    case CombineFunction::AddSigned:
        return a0 + a1 - 0.5f;
    case CombineFunction::Interpolate: // a0 a2 + a1 (1 - a2), as the lerp a1 + a2 (a0 - a1), fused
        return std::fma(a2, a0 - a1, a1);
    case CombineFunction::Subtract:
        return a0 - a1;
    default:
        return 0.0f; // the dot products
    }
}

// 4 ((r0 - 0.5)(r1 - 0.5) + (g0 - 0.5)(g1 - 0.5) + (b0 - 0.5)(b1 - 0.5)), the DOT3 functions' value,
// computed as Mesa's fixed-function shader does: the dot product of (2 a0 - 1) and (2 a1 - 1).
float dot3(const float a0[3], const float a1[3]) {
    float sum = 0.0f;
    for (int c = 0; c < 3; ++c)
        sum += (2.0f * a0[c] - 1.0f) * (2.0f * a1[c] - 1.0f);
    return sum;
}

void applyCombine(const TexEnvCombine& combine, const CombineSources& sources, float color[4]) {
    float rgb[3][3];
    float alpha[3];
    for (int i = 0; i < 3; ++i) {
        rgbArgument(sources, combine.rgbSource[i], combine.rgbOperand[i], rgb[i]);
        alpha[i] = alphaArgument(sources, combine.alphaSource[i], combine.alphaOperand[i]);
    }
    const bool dot =
        combine.rgbFunction == CombineFunction::Dot3Rgb || combine.rgbFunction == CombineFunction::Dot3Rgba;
    const float dotValue = dot ? dot3(rgb[0], rgb[1]) : 0.0f;
    float result[4];
    for (int c = 0; c < 3; ++c)
        result[c] = dot ? dotValue : combineChannel(combine.rgbFunction, rgb[0][c], rgb[1][c], rgb[2][c]);
    // DOT3_RGBA writes its value into alpha too, and GL_COMBINE_ALPHA is then not used; GL_ALPHA_SCALE
    // still scales it (Mesa, for the GL 1.3 names; only EXT_texture_env_dot3's ignored the scales).
    result[3] = combine.rgbFunction == CombineFunction::Dot3Rgba
                    ? dotValue
                    : combineChannel(combine.alphaFunction, alpha[0], alpha[1], alpha[2]);
    for (int c = 0; c < 3; ++c)
        color[c] = clamp01(result[c] * combine.rgbScale);
    color[3] = clamp01(result[3] * combine.alphaScale);
}

void applyEnvironment(const TextureStage& stage, const Texel& texel, float color[4]) {
    const TextureBaseFormat format = stage.view.baseFormat;
    const FormatChannels has = channelsOf(format);
    const float* ct = texel.rgba;
    const float at = ct[3];
    const bool intensity = format == TextureBaseFormat::Intensity;
    switch (stage.envMode) {
    case TexEnvMode::Replace:
        if (has.color) std::copy_n(ct, 3, color);
        if (has.alpha) color[3] = at;
        break;
    case TexEnvMode::Modulate:
        for (int c = 0; c < 3 && has.color; ++c)
            color[c] *= ct[c];
        if (has.alpha) color[3] *= at;
        break;
    case TexEnvMode::Decal: // defined for RGB and RGBA only; other formats leave the fragment as it is
        if (format == TextureBaseFormat::Rgb) std::copy_n(ct, 3, color);
        if (format == TextureBaseFormat::Rgba)
            for (int c = 0; c < 3; ++c)
                color[c] = color[c] * (1.0f - at) + ct[c] * at;
        break;
    case TexEnvMode::Blend:
        for (int c = 0; c < 3 && has.color; ++c)
            color[c] = color[c] * (1.0f - ct[c]) + stage.envColor[c] * ct[c];
        if (intensity)
            color[3] = color[3] * (1.0f - at) + stage.envColor[3] * at;
        else if (has.alpha)
            color[3] *= at;
        break;
    case TexEnvMode::Add:
        for (int c = 0; c < 3 && has.color; ++c)
            color[c] = clamp01(color[c] + ct[c]);
        if (intensity)
            color[3] = clamp01(color[3] + at);
        else if (has.alpha)
            color[3] *= at;
        break;
    case TexEnvMode::Combine: {
        const float primary[4] = {color[0], color[1], color[2], color[3]};
        applyCombine(stage.combine, {ct, stage.envColor, primary}, color);
        break;
    }
    }
}

} // namespace

void applyTexture(const TextureStage& stage, float s, float t, const TexCoordDerivatives* derivatives,
                  float color[4]) {
    const TextureLevel& base = stage.view.levels[0];
    if (!stage.enabled || !base.texels || base.width <= 0 || base.height <= 0) return;
    applyEnvironment(stage, sample(stage.view, s, t, derivatives), color);
}

} // namespace swgl::raster
