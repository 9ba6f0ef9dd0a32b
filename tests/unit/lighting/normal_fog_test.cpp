// The normal transform and the fog factor against the reference. The pipeline builds the normal matrix
// from Mat4::inverse().transposed() and the rescale factor from the inverse's third row
// (src/context/validate.cpp); fog is raster::shadeFragment's.

#include "math/mat4.h"
#include "raster/fragment_shading.h"
#include "reference/lighting_reference.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <random>

namespace swgl::lighting_test {
namespace {

using reference::DVec3;

// What deriveLighting + eyeNormalOf compute, from the same Mat4 pieces.
Vec3 pipelineEyeNormal(const Mat4& modelview, const Vec3& normal, bool normalizeIt, bool rescale) {
    Mat4 inverse = Mat4::identity();
    modelview.inverse(&inverse);
    const Vec4 transformed = inverse.transposed().transform({normal.x, normal.y, normal.z, 0});
    const Vec3 eyeNormal{transformed.x, transformed.y, transformed.z};
    if (normalizeIt) return normalize(eyeNormal);
    if (!rescale) return eyeNormal;
    const float row = std::sqrt(inverse.at(2, 0) * inverse.at(2, 0) + inverse.at(2, 1) * inverse.at(2, 1) +
                                inverse.at(2, 2) * inverse.at(2, 2));
    return eyeNormal * (1.0f / row);
}

TEST(NormalTransform, InverseTransposeMatchesReferenceOnRandomAffineMatrices) {
    std::mt19937 random(99);
    std::uniform_real_distribution<float> entry(-2, 2);
    double maxError = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        float m[16] = {};
        for (int col = 0; col < 3; ++col)
            for (int row = 0; row < 3; ++row)
                m[col * 4 + row] = entry(random);
        m[12] = entry(random), m[13] = entry(random), m[14] = entry(random), m[15] = 1;
        double md[16];
        for (int i = 0; i < 16; ++i)
            md[i] = m[i];
        const Mat4 modelview = Mat4::fromColumnMajor(m);
        const Vec3 normal{entry(random), entry(random), entry(random)};
        for (int mode = 0; mode < 3; ++mode) {
            const Vec3 fast = pipelineEyeNormal(modelview, normal, mode == 1, mode == 2);
            const DVec3 ref =
                reference::referenceEyeNormal(md, reference::toDouble(normal), mode == 1, mode == 2);
            // A 3x3 inverse loses about cond(M) ulps; badly conditioned random matrices are measured by
            // the reference's own size, so compare relative to |reference|.
            const double error =
                reference::length(reference::toDouble(fast) - ref) / std::max(1.0, reference::length(ref));
            maxError = std::max(maxError, error);
        }
    }
    std::printf("[normal transform] max relative error %.3g\n", maxError);
    EXPECT_LT(maxError, 1e-4); // cond(M) up to ~1e3 on these draws times FLT_EPSILON, with room
}

TEST(NormalTransform, RescaleMakesUniformlyScaledNormalsUnit) {
    // GL_RESCALE_NORMAL exists for uniform scales: a rotation times scale 3 gives unit normals.
    const Mat4 modelview = Mat4::rotation(30, 1, 2, 3) * Mat4::scaling(3, 3, 3);
    const Vec3 eyeNormal = pipelineEyeNormal(modelview, normalize(Vec3{1, -2, 0.5f}), false, true);
    EXPECT_NEAR(length(eyeNormal), 1.0, 4 * FLT_EPSILON);
}

TEST(NormalTransform, ZeroNormalStaysZeroWithNormalize) {
    // GL leaves normalizing a zero normal undefined; swgl and the reference keep it zero (no NaN).
    const Vec3 eyeNormal = pipelineEyeNormal(Mat4::scaling(2, 2, 2), {0, 0, 0}, true, false);
    EXPECT_EQ(eyeNormal.x, 0.0f);
    EXPECT_EQ(eyeNormal.y, 0.0f);
    EXPECT_EQ(eyeNormal.z, 0.0f);
    const double identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    EXPECT_EQ(reference::length(reference::referenceEyeNormal(identity, {}, true, false)), 0.0);
}

// raster::shadeFragment on one fragment with only fog: the output red is f * 1 + (1 - f) * 0 = f.
float fastFogFactor(raster::FogMode mode, float density, float start, float end, float z) {
    raster::FragmentShading shading;
    shading.enabled = true;
    shading.fog.enabled = true;
    shading.fog.mode = mode;
    shading.fog.density = density;
    shading.fog.start = start;
    shading.fog.end = end;
    shading.fogDistanceVarying = 4;
    const float varyings[5] = {1, 1, 1, 1, z};
    float rgba[4];
    shadeFragment(shading, {0, 0, varyings}, rgba);
    return rgba[0];
}

TEST(Fog, FactorsMatchReference) {
    const std::pair<raster::FogMode, reference::FogMode> modes[] = {
        {raster::FogMode::Linear, reference::FogMode::Linear},
        {raster::FogMode::Exp, reference::FogMode::Exp},
        {raster::FogMode::Exp2, reference::FogMode::Exp2}};
    double maxError = 0;
    for (const auto& [fastMode, refMode] : modes)
        for (float z = 0; z <= 20; z += 0.25f) {
            const float density = 0.35f, start = 2, end = 15;
            const double error = std::fabs(fastFogFactor(fastMode, density, start, end, z) -
                                           reference::referenceFogFactor(refMode, density, start, end, z));
            maxError = std::max(maxError, error);
        }
    std::printf("[fog] max |fast - reference| %.3g\n", maxError);
    // A few float roundings of values <= 1 (a division, or exp's <= 1 ulp after a product).
    EXPECT_LT(maxError, 8 * FLT_EPSILON);
}

} // namespace
} // namespace swgl::lighting_test
