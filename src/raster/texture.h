#pragma once
// Texture sampling and the texture environment for texture unit 0 (GL 1.5 sections 3.8.8-3.8.13).
// The texture objects themselves live in the context; the rasterizer sees a TextureView of the bound,
// complete texture.

#include <cstdint>

namespace swgl::raster {

enum class TextureWrap : uint8_t { Repeat, Clamp, ClampToEdge, ClampToBorder, MirroredRepeat };
enum class TextureFilter : uint8_t { Nearest, Linear };
enum class TexEnvMode : uint8_t { Modulate, Replace, Decal, Blend, Add };
// Base internal format of the texture (GL 1.5 table 3.15): which of R, G, B, A, L, I it holds.
enum class TextureBaseFormat : uint8_t { Alpha, Luminance, LuminanceAlpha, Intensity, Rgb, Rgba };

struct TextureView {
    int width = 0, height = 0;
    const uint8_t* texels = nullptr; // RGBA8 rows bottom-up (t = 0 first); missing channels expanded
    TextureBaseFormat baseFormat = TextureBaseFormat::Rgba;
    TextureWrap wrapS = TextureWrap::Repeat, wrapT = TextureWrap::Repeat;
    TextureFilter minFilter = TextureFilter::Nearest, magFilter = TextureFilter::Linear;
    float borderColor[4] = {0, 0, 0, 0};
};

struct TextureStage {
    bool enabled = false; // GL_TEXTURE_2D enabled and the bound texture complete
    TextureView view;
    TexEnvMode envMode = TexEnvMode::Modulate;
    float envColor[4] = {0, 0, 0, 0};
};

// Applies texture unit 0 to `color` (RGBA, in/out) at texture coordinates (s, t, q already divided).
void applyTexture(const TextureStage& stage, float s, float t, float color[4]);

} // namespace swgl::raster
