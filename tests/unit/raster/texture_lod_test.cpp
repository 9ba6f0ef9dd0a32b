// Minification and mipmapping (raster/texture.cpp, GL 1.5 section 3.8.8) from given derivatives: the
// switch between the mag and min filters at rho = 1, the nearest level of NEAREST mipmapping, and the
// blend of two levels by llvmpipe's piecewise-linear lambda.
#include "raster/texture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace swgl::raster {
namespace {

// A min filter as the view holds it: the filter within a level and which levels.
struct MinFilter {
    TextureFilter withinLevel;
    MipmapFilter mipmap;
};

// An 8x8 texture with its four mipmap levels, each level one grey: 200, 150, 100, 50 (level 0 to 3),
// except texel (0, 0) of level 0, which is 10 (so NEAREST and LINEAR differ there).
struct MipmappedTexture {
    std::vector<uint8_t> levelTexels[4];
    TextureStage stage;

    MipmappedTexture(MinFilter minFilter, TextureFilter magFilter) {
        stage.enabled = true;
        stage.envMode = TexEnvMode::Replace;
        TextureView& view = stage.view;
        for (int level = 0; level < 4; ++level) {
            const int size = 8 >> level;
            const auto grey = uint8_t(200 - 50 * level);
            levelTexels[level].assign(size_t(size) * size * 4, grey);
            view.levels[level] = {size, size, levelTexels[level].data()};
        }
        std::fill_n(levelTexels[0].begin(), 3, uint8_t(10));
        view.levelCount = 4;
        view.minFilter = minFilter.withinLevel;
        view.mipmap = minFilter.mipmap;
        view.magFilter = magFilter;
    }

    // The grey applyTexture gives near texel (0, 0)'s centre with d(s, t)/dx = d(s, t)/dy = step.
    float grey(float step) const {
        TexCoordDerivatives derivatives;
        derivatives.dsdx = derivatives.dtdy = step;
        float color[4] = {0, 0, 0, 0};
        applyTexture(stage, 0.07f, 0.07f, &derivatives, color);
        return color[0] * 255.0f;
    }
};

// One texel a pixel of the 8x8 base level is rho = 1: magnified up to it, minified past it.
TEST(TextureLod, MinFilterPastOneTexelAPixel) {
    MipmappedTexture texture({TextureFilter::Nearest, MipmapFilter::None}, TextureFilter::Linear);
    const float oneTexel = 1.0f / 8.0f;
    const float linearAtCorner = texture.grey(oneTexel); // LINEAR blends texel (0, 0) with its neighbours
    EXPECT_GT(linearAtCorner, 10.0f);
    EXPECT_LT(linearAtCorner, 200.0f);
    EXPECT_FLOAT_EQ(texture.grey(oneTexel * 1.001f), 10.0f); // NEAREST: texel (0, 0) alone
    EXPECT_FLOAT_EQ(texture.grey(0.0f), linearAtCorner);     // no change at all: magnified
}

TEST(TextureLod, NearestMipmapPicksTheNearestLevel) {
    MipmappedTexture texture({TextureFilter::Nearest, MipmapFilter::Nearest}, TextureFilter::Nearest);
    const float texel = 1.0f / 8.0f;
    EXPECT_FLOAT_EQ(texture.grey(texel * 1.3f), 10.0f);   // lambda 0.38: level 0
    EXPECT_FLOAT_EQ(texture.grey(texel * 1.5f), 150.0f);  // lambda 0.58: level 1
    EXPECT_FLOAT_EQ(texture.grey(texel * 2.9f), 100.0f);  // lambda 1.54: level 2
    EXPECT_FLOAT_EQ(texture.grey(texel * 100.0f), 50.0f); // past the last level: level 3
}

// lambda = exponent + mantissa - 1 of rho squared, halved: rho^2 = 8 gives 1.5, rho^2 = 12 gives
// (3 + 0.5) / 2 = 1.75 (the exact log2 would give 1.79).
TEST(TextureLod, LinearMipmapBlendsByThePiecewiseLinearLambda) {
    MipmappedTexture texture({TextureFilter::Nearest, MipmapFilter::Linear}, TextureFilter::Nearest);
    const float texel = 1.0f / 8.0f;
    EXPECT_NEAR(texture.grey(texel * std::sqrt(8.0f)), 150.0f + 0.5f * (100.0f - 150.0f), 1e-3f);
    EXPECT_NEAR(texture.grey(texel * std::sqrt(12.0f)), 150.0f + 0.75f * (100.0f - 150.0f), 1e-3f);
}

TEST(TextureLod, NotFiniteDerivativesMagnify) {
    MipmappedTexture texture({TextureFilter::Nearest, MipmapFilter::Nearest}, TextureFilter::Linear);
    const float magnified = texture.grey(0.0f);
    EXPECT_FLOAT_EQ(texture.grey(std::numeric_limits<float>::quiet_NaN()), magnified);
    EXPECT_FLOAT_EQ(texture.grey(std::numeric_limits<float>::infinity()), 50.0f); // minified all the way
}

} // namespace
} // namespace swgl::raster
