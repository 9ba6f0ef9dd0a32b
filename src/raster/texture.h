#pragma once
// Texture sampling and the texture environment for texture unit 0 (GL 1.5 sections 3.8.8-3.8.13).
// The texture objects themselves live in the context; the rasterizer sees a TextureView of the bound,
// complete texture.

#include <cstdint>

namespace swgl::raster {

enum class TextureWrap : uint8_t { Repeat, Clamp, ClampToEdge, ClampToBorder, MirroredRepeat };
enum class TextureFilter : uint8_t { Nearest, Linear };
enum class TexEnvMode : uint8_t { Modulate, Replace, Decal, Blend, Add, Combine };
// Base internal format of the texture (GL 1.5 table 3.15): which of R, G, B, A, L, I it holds.
enum class TextureBaseFormat : uint8_t { Alpha, Luminance, LuminanceAlpha, Intensity, Rgb, Rgba };

// The most mipmap levels a texture has (down to 1x1 from 16384, the largest size).
constexpr int kMaxTextureLevels = 15;
// GL_MAX_TEXTURE_LOD_BIAS (GL 1.4), Mesa's: the sum of the biases is clamped to +-this.
constexpr float kMaxTextureLodBias = 16.0f;

// One level's image.
struct TextureLevel {
    int width = 0, height = 0;
    const uint8_t* texels = nullptr; // RGBA8 rows bottom-up (t = 0 first); missing channels expanded
};

// Which mipmap levels minification reads (GL 1.5 table 3.19): the base level only, the nearest
// level, or the two nearest blended.
enum class MipmapFilter : uint8_t { None, Nearest, Linear };

struct TextureView {
    TextureLevel levels[kMaxTextureLevels]; // [0] the base level
    int levelCount = 1;                     // where mipmapped, every level down to 1x1
    TextureBaseFormat baseFormat = TextureBaseFormat::Rgba;
    TextureWrap wrapS = TextureWrap::Repeat, wrapT = TextureWrap::Repeat;
    // minFilter is the filter within a level; mipmap says which levels.
    TextureFilter minFilter = TextureFilter::Nearest, magFilter = TextureFilter::Linear;
    MipmapFilter mipmap = MipmapFilter::None;
    float borderColor[4] = {0, 0, 0, 0};
    // Lambda (relative to levels[0], the texture's base level) moved by the bias, then clamped.
    float lodBias = 0.0f, minLod = -1000.0f, maxLod = 1000.0f;
    bool oneDimensional = false; // a 1D texture (its levels one row high): t is not read

    // Whether the scale factor lambda decides anything: the filters differ or mipmaps are read.
    bool needsLod() const { return mipmap != MipmapFilter::None || minFilter != magFilter; }
};

// How fast the texture coordinates (s and t after the division by q) change along window x and y
// at a fragment: what lambda (section 3.8.8) is computed from.
struct TexCoordDerivatives {
    float dsdx = 0, dtdx = 0, dsdy = 0, dtdy = 0;
};

// GL_COMBINE (GL 1.5 section 3.8.13, table 3.20): each of RGB and alpha is a function of up to three
// arguments, each a source (the texel, the environment colour, the fragment's primary colour or the
// previous unit's result: for unit 0 the last two are the same) read through an operand, then scaled by
// 1, 2 or 4 and clamped to [0, 1].
enum class CombineFunction : uint8_t {
    Replace,
    Modulate,
    Add,
    AddSigned,
    Interpolate,
    Subtract,
    Dot3Rgb,
    Dot3Rgba
};
enum class CombineSource : uint8_t { Texture, Constant, PrimaryColor, Previous };
enum class CombineOperand : uint8_t { SrcColor, OneMinusSrcColor, SrcAlpha, OneMinusSrcAlpha };

struct TexEnvCombine {
    CombineFunction rgbFunction = CombineFunction::Modulate, alphaFunction = CombineFunction::Modulate;
    CombineSource rgbSource[3] = {CombineSource::Texture, CombineSource::Previous, CombineSource::Constant};
    CombineSource alphaSource[3] = {CombineSource::Texture, CombineSource::Previous, CombineSource::Constant};
    CombineOperand rgbOperand[3] = {CombineOperand::SrcColor, CombineOperand::SrcColor,
                                    CombineOperand::SrcAlpha};
    CombineOperand alphaOperand[3] = {CombineOperand::SrcAlpha, CombineOperand::SrcAlpha,
                                      CombineOperand::SrcAlpha};
    float rgbScale = 1.0f, alphaScale = 1.0f;
};

struct TextureStage {
    bool enabled = false; // GL_TEXTURE_2D enabled and the bound texture complete
    TextureView view;
    TexEnvMode envMode = TexEnvMode::Modulate;
    float envColor[4] = {0, 0, 0, 0};
    TexEnvCombine combine; // read where envMode is Combine
};

// The texture coordinates (s / q, t / q) of interpolated STRQ, as texturing reads them; a q of 0 is
// taken as 1. The derivatives are of these too.
struct ProjectedTexCoord {
    float s, t;
};
inline ProjectedTexCoord projectTexCoord(const float stpq[4]) {
    const float q = stpq[3];
    if (q == 0.0f || q == 1.0f) return {stpq[0], stpq[1]}; // the usual q: no divisions
    return {stpq[0] / q, stpq[1] / q};
}

// Applies texture unit 0 to `color` (RGBA, in/out) at texture coordinates (s, t, q already divided).
// `derivatives` decide between minification and magnification and the mipmap level; without them
// (points, lines) the texture is taken to be magnified.
void applyTexture(const TextureStage& stage, float s, float t, const TexCoordDerivatives* derivatives,
                  float color[4]);

} // namespace swgl::raster
