// Texture sampling and the texture functions (raster/texture.cpp) against plain references: the
// measured llvmpipe rules for NEAREST and 8-bit LINEAR, GL 1.5's float LINEAR for the other wraps, and
// tables 3.22/3.23 for every environment mode on every base format.
#include "raster/texture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace swgl::raster {
namespace {

// A 4x2 texture whose red channel is 10 * i + 100 * j + 5, green 255 - red, blue 7, alpha 200.
struct TestTexture {
    std::vector<uint8_t> texels;
    TextureStage stage;

    explicit TestTexture(TextureFilter filter, TextureWrap wrap) {
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 4; ++i) {
                const uint8_t red = static_cast<uint8_t>(10 * i + 100 * j + 5);
                texels.insert(texels.end(), {red, static_cast<uint8_t>(255 - red), 7, 200});
            }
        stage.enabled = true;
        stage.envMode = TexEnvMode::Replace;
        TextureView& view = stage.view;
        view.levels[0] = {4, 2, texels.data()};
        view.minFilter = view.magFilter = filter;
        view.wrapS = view.wrapT = wrap;
        const float border[4] = {1.0f, 0.5f, 0.25f, 0.0f};
        std::copy_n(border, 4, view.borderColor);
    }

    // The red channel (0..255) applyTexture gives at (s, t) with REPLACE on RGBA.
    float red(float s, float t) const {
        float color[4] = {0, 0, 0, 0};
        applyTexture(stage, s, t, nullptr, color);
        return color[0] * 255.0f;
    }
};

float redAt(int i, int j) {
    return 10.0f * i + 100.0f * j + 5.0f;
}

TEST(TextureNearest, PicksTheTexelContainingTheCoordinate) {
    TestTexture texture(TextureFilter::Nearest, TextureWrap::Repeat);
    EXPECT_FLOAT_EQ(texture.red(0.01f, 0.01f), redAt(0, 0));
    EXPECT_FLOAT_EQ(texture.red(0.26f, 0.51f), redAt(1, 1));
    EXPECT_FLOAT_EQ(texture.red(0.99f, 0.49f), redAt(3, 0));
    EXPECT_FLOAT_EQ(texture.red(0.25f, 0.0f), redAt(1, 0)); // floor(s * width): an edge belongs right
}

TEST(TextureNearest, EveryWrapModeOutsideTheImage) {
    struct Case {
        TextureWrap wrap;
        float s;
        float expectedRed;
    };
    const Case cases[] = {
        {TextureWrap::Repeat, 1.1f, redAt(0, 0)},          {TextureWrap::Repeat, -0.1f, redAt(3, 0)},
        {TextureWrap::Clamp, 1.5f, redAt(3, 0)},           {TextureWrap::Clamp, -3.0f, redAt(0, 0)},
        {TextureWrap::ClampToEdge, 7.0f, redAt(3, 0)},     {TextureWrap::ClampToBorder, 1.1f, 255.0f},
        {TextureWrap::ClampToBorder, -0.1f, 255.0f},       {TextureWrap::MirroredRepeat, 1.1f, redAt(3, 0)},
        {TextureWrap::MirroredRepeat, -0.3f, redAt(1, 0)}, {TextureWrap::MirroredRepeat, 2.1f, redAt(0, 0)},
    };
    for (const Case& c : cases) {
        TestTexture texture(TextureFilter::Nearest, c.wrap);
        EXPECT_FLOAT_EQ(texture.red(c.s, 0.1f), c.expectedRed) << "wrap " << int(c.wrap) << " s " << c.s;
    }
}

// llvmpipe's 8-bit bilinear filter (texture.cpp), written out plainly for one channel.
int eightBitBilinear(const TestTexture& texture, float s, float t, int channel) {
    const auto wrap = [&](int i, int size) {
        return texture.stage.view.wrapS == TextureWrap::Repeat ? ((i % size) + size) % size
                                                               : std::clamp(i, 0, size - 1);
    };
    const auto at = [&](int i, int j) {
        return int(texture.texels[(wrap(j, 2) * 4 + wrap(i, 4)) * 4 + channel]);
    };
    const int u = int(std::nearbyint(s * 4 * 256)) - 128, v = int(std::nearbyint(t * 2 * 256)) - 128;
    const int i = u >> 8, j = v >> 8, a = u & 255, b = v & 255;
    const auto lerp = [](int x, int y, int w) { return (x * 256 + (y - x) * w + 128) >> 8; };
    return lerp(lerp(at(i, j), at(i + 1, j), a), lerp(at(i, j + 1), at(i + 1, j + 1), a), b);
}

TEST(TextureLinear, RepeatAndClampToEdgeUseEightBitWeights) {
    for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::ClampToEdge}) {
        TestTexture texture(TextureFilter::Linear, wrap);
        for (float s = -0.7f; s < 1.7f; s += 0.0173f)
            for (float t : {-0.3f, 0.1f, 0.37f, 0.5f, 0.81f, 1.2f}) {
                float color[4] = {0, 0, 0, 0};
                applyTexture(texture.stage, s, t, nullptr, color);
                for (int c = 0; c < 4; ++c)
                    ASSERT_EQ(color[c], float(eightBitBilinear(texture, s, t, c)) / 255.0f)
                        << "s " << s << " t " << t << " channel " << c;
            }
    }
}

TEST(TextureLinear, TexelCentresReturnTheTexel) {
    TestTexture texture(TextureFilter::Linear, TextureWrap::Repeat);
    EXPECT_FLOAT_EQ(texture.red(1.5f / 4, 0.5f / 2), redAt(1, 0));
    EXPECT_NEAR(texture.red(2.0f / 4, 0.5f / 2), (redAt(1, 0) + redAt(2, 0)) / 2, 0.5f);
}

TEST(TextureLinear, ClampToBorderAndClampBlendWithTheBorderColour) {
    for (TextureWrap wrap : {TextureWrap::ClampToBorder, TextureWrap::Clamp}) {
        TestTexture texture(TextureFilter::Linear, wrap);
        // s = 1: halfway between the last texel and the border (red 255); t at a row centre.
        EXPECT_NEAR(texture.red(1.0f, 0.25f), (redAt(3, 0) + 255.0f) / 2, 1e-3f);
    }
    TestTexture borderTexture(TextureFilter::Linear, TextureWrap::ClampToBorder);
    EXPECT_NEAR(borderTexture.red(1.5f, 0.25f), 255.0f, 1e-3f); // far outside: the border alone
    TestTexture clampTexture(TextureFilter::Linear, TextureWrap::Clamp);
    EXPECT_NEAR(clampTexture.red(1.5f, 0.25f), (redAt(3, 0) + 255.0f) / 2, 1e-3f); // s clamped to 1
}

TEST(TextureLinear, MirroredRepeatReflectsAndClampsToTheEdge) {
    TestTexture texture(TextureFilter::Linear, TextureWrap::MirroredRepeat);
    EXPECT_NEAR(texture.red(1.0f + 0.5f / 4, 0.25f), redAt(3, 0), 1e-3f);
    EXPECT_NEAR(texture.red(-1.5f / 4, 0.25f), redAt(1, 0), 1e-3f);
    EXPECT_NEAR(texture.red(1.0f, 0.25f), redAt(3, 0), 1e-3f);
}

// Tables 3.22 and 3.23 written per format, one plain row each: (Cf, Af), texel (Ct, At), env (Cc, Ac).
struct EnvCase {
    TextureBaseFormat format;
    TexEnvMode mode;
    float expected[4];
};

TEST(TextureEnvironment, EveryModeOnEveryBaseFormat) {
    const float cf[4] = {0.5f, 0.4f, 0.2f, 0.8f};
    const float cc[4] = {0.1f, 0.9f, 0.3f, 0.7f};
    // Texel bytes as storage expands them (texture_objects.h): L = 0.6, A = 0.25, RGB = (0.6, 0.2, 1).
    const float l = 153 / 255.0f, a = 64 / 255.0f, g = 51 / 255.0f;
    const auto lerpTo = [](float f, float c, float t) { return f * (1 - t) + c * t; };
    using F = TextureBaseFormat;
    using M = TexEnvMode;
    const EnvCase cases[] = {
        {F::Alpha, M::Replace, {cf[0], cf[1], cf[2], a}},
        {F::Luminance, M::Replace, {l, l, l, cf[3]}},
        {F::LuminanceAlpha, M::Replace, {l, l, l, a}},
        {F::Intensity, M::Replace, {l, l, l, l}},
        {F::Rgb, M::Replace, {l, g, 1, cf[3]}},
        {F::Rgba, M::Replace, {l, g, 1, a}},
        {F::Alpha, M::Modulate, {cf[0], cf[1], cf[2], cf[3] * a}},
        {F::Luminance, M::Modulate, {cf[0] * l, cf[1] * l, cf[2] * l, cf[3]}},
        {F::LuminanceAlpha, M::Modulate, {cf[0] * l, cf[1] * l, cf[2] * l, cf[3] * a}},
        {F::Intensity, M::Modulate, {cf[0] * l, cf[1] * l, cf[2] * l, cf[3] * l}},
        {F::Rgb, M::Modulate, {cf[0] * l, cf[1] * g, cf[2], cf[3]}},
        {F::Rgba, M::Modulate, {cf[0] * l, cf[1] * g, cf[2], cf[3] * a}},
        {F::Rgb, M::Decal, {l, g, 1, cf[3]}},
        {F::Rgba, M::Decal, {lerpTo(cf[0], l, a), lerpTo(cf[1], g, a), lerpTo(cf[2], 1, a), cf[3]}},
        {F::Alpha, M::Blend, {cf[0], cf[1], cf[2], cf[3] * a}},
        {F::Luminance,
         M::Blend,
         {lerpTo(cf[0], cc[0], l), lerpTo(cf[1], cc[1], l), lerpTo(cf[2], cc[2], l), cf[3]}},
        {F::LuminanceAlpha,
         M::Blend,
         {lerpTo(cf[0], cc[0], l), lerpTo(cf[1], cc[1], l), lerpTo(cf[2], cc[2], l), cf[3] * a}},
        {F::Intensity,
         M::Blend,
         {lerpTo(cf[0], cc[0], l), lerpTo(cf[1], cc[1], l), lerpTo(cf[2], cc[2], l),
          lerpTo(cf[3], cc[3], l)}},
        {F::Rgb, M::Blend, {lerpTo(cf[0], cc[0], l), lerpTo(cf[1], cc[1], g), cc[2], cf[3]}},
        {F::Rgba, M::Blend, {lerpTo(cf[0], cc[0], l), lerpTo(cf[1], cc[1], g), cc[2], cf[3] * a}},
        {F::Alpha, M::Add, {cf[0], cf[1], cf[2], cf[3] * a}},
        {F::Luminance, M::Add, {std::min(cf[0] + l, 1.0f), cf[1] + l, cf[2] + l, cf[3]}},
        {F::LuminanceAlpha, M::Add, {std::min(cf[0] + l, 1.0f), cf[1] + l, cf[2] + l, cf[3] * a}},
        {F::Intensity, M::Add, {std::min(cf[0] + l, 1.0f), cf[1] + l, cf[2] + l, std::min(cf[3] + l, 1.0f)}},
        {F::Rgb, M::Add, {std::min(cf[0] + l, 1.0f), cf[1] + g, 1, cf[3]}},
        {F::Rgba, M::Add, {std::min(cf[0] + l, 1.0f), cf[1] + g, 1, cf[3] * a}},
    };
    for (const EnvCase& c : cases) {
        // One texel, expanded for its base format as texture_objects.h describes.
        uint8_t texel[4] = {153, 51, 255, 64};
        if (c.format == F::Alpha) texel[0] = texel[1] = texel[2] = 0;
        if (c.format == F::Luminance || c.format == F::LuminanceAlpha || c.format == F::Intensity)
            texel[1] = texel[2] = 153;
        if (c.format == F::Luminance || c.format == F::Rgb) texel[3] = 255;
        if (c.format == F::Intensity) texel[3] = 153;
        TextureStage stage;
        stage.enabled = true;
        stage.envMode = c.mode;
        std::copy_n(cc, 4, stage.envColor);
        stage.view.levels[0] = {1, 1, texel};
        stage.view.baseFormat = c.format;
        float color[4];
        std::copy_n(cf, 4, color);
        applyTexture(stage, 0.5f, 0.5f, nullptr, color);
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(color[k], c.expected[k], 1e-6f)
                << "format " << int(c.format) << " mode " << int(c.mode) << " channel " << k;
    }
}

TEST(TextureEnvironment, DisabledStageLeavesTheColour) {
    TestTexture texture(TextureFilter::Nearest, TextureWrap::Repeat);
    texture.stage.enabled = false;
    float color[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    applyTexture(texture.stage, 0.3f, 0.3f, nullptr, color);
    EXPECT_FLOAT_EQ(color[0], 0.1f);
    EXPECT_FLOAT_EQ(color[3], 0.4f);
}

} // namespace
} // namespace swgl::raster
