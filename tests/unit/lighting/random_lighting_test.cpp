// evaluateLighting (float, prepared once) against the double reference on random scenes: random lights,
// materials, normals, positions and light-model switches, fixed seed, reporting the largest error of
// each channel.

#include "lighting_test_support.h"
#include "scene_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <random>

namespace swgl::lighting_test {
namespace {

struct ErrorStatistics {
    double maxAbsError[7] = {};
    double maxBudgetFraction = 0; // the largest error / tolerance seen
    int compared = 0, skippedNearStep = 0, beyondFloatRange = 0;
};

// Compares one face at one point; counts and returns false on the first channel beyond tolerance.
bool compareOne(const LightingScene& scene, Face face, const Vec3& eyePos, const Vec3& eyeNormal,
                const Vec4& color, ErrorStatistics& stats) {
    const reference::ReferenceColor ref = referenceFor(scene, face, eyePos, eyeNormal, color);
    if (ref.nearDiscontinuity) {
        ++stats.skippedNearStep;
        return true;
    }
    const Channels expected = channelsOf(ref);
    const Channels actual = channelsOf(fastLighting(scene, face, eyePos, eyeNormal, color));
    if (ref.beyondFloatRange) {
        // Float overflows (or flushes the factor that would cancel the overflow): no value to compare,
        // but never NaN, which the clamp would turn into black.
        ++stats.beyondFloatRange;
        for (int c = 0; c < 7; ++c)
            EXPECT_FALSE(std::isnan(actual.value[c])) << channelName(c);
        return true;
    }
    const double tolerance = toleranceFor(ref);
    ++stats.compared;
    bool within = true;
    for (int c = 0; c < 7; ++c) {
        const double error = std::fabs(actual.value[c] - expected.value[c]);
        stats.maxAbsError[c] = std::max(stats.maxAbsError[c], error);
        stats.maxBudgetFraction = std::max(stats.maxBudgetFraction, error / tolerance);
        if (!(error <= tolerance)) {
            ADD_FAILURE() << channelName(c) << ": fast " << actual.value[c] << " reference "
                          << expected.value[c] << " tolerance " << tolerance;
            within = false;
        }
    }
    return within;
}

void report(const char* name, const ErrorStatistics& stats) {
    std::printf(
        "[%s] %d comparisons; skipped: %d within 1e-5 of a step, %d with an intermediate beyond float's "
        "range; largest error %.2f FLT_EPSILON x (termMagnitude + "
        "exponentSensitivity)\n",
        name, stats.compared, stats.skippedNearStep, stats.beyondFloatRange, stats.maxBudgetFraction * 16);
    for (int c = 0; c < 7; ++c)
        std::printf("  max |fast - reference| %-12s %.3g\n", channelName(c), stats.maxAbsError[c]);
}

TEST(RandomLighting, FastPathMatchesReferenceOnRandomScenes) {
    SceneGenerator generate(20240611);
    ErrorStatistics stats;
    int failures = 0;
    for (int sceneIndex = 0; sceneIndex < 400 && failures < 10; ++sceneIndex) {
        const LightingScene scene = generate.scene();
        for (int sample = 0; sample < 25; ++sample) {
            const Vec3 eyePos = generate.point(10);
            const Vec3 eyeNormal = generate.unitVector();
            const Vec4 color = generate.color();
            for (Face face : {Face::Front, Face::Back})
                if (!compareOne(scene, face, eyePos, eyeNormal, color, stats)) ++failures;
        }
    }
    report("random scenes", stats);
    EXPECT_GT(stats.compared, 19000); // the near-step skips must stay rare
}

// Normals that are not unit length (no GL_NORMALIZE, a scaled modelview) enter the equation as they are.
TEST(RandomLighting, FastPathMatchesReferenceWithUnnormalizedNormals) {
    SceneGenerator generate(777);
    ErrorStatistics stats;
    for (int sceneIndex = 0; sceneIndex < 200; ++sceneIndex) {
        const LightingScene scene = generate.scene();
        for (int sample = 0; sample < 10; ++sample) {
            const Vec3 eyeNormal = generate.unitVector() * generate.uniform(0.1f, 3);
            const Vec3 eyePos = generate.point(10);
            const Vec4 color = generate.color();
            compareOne(scene, Face::Front, eyePos, eyeNormal, color, stats);
        }
    }
    report("unnormalized normals", stats);
    EXPECT_GT(stats.compared, 1900);
}

// The reference accuracy mode (SWGL_ACCURACY=reference) evaluates the same lighting code in double: on
// random scenes it agrees with the independent double reference to the float budget's reasoning applied
// to double's epsilon, so what the benchmark reports as error against it is float rounding alone.
TEST(RandomLighting, DoubleInstantiationMatchesReferenceToDoublePrecision) {
    SceneGenerator generate(99173);
    double largestBudgetFraction = 0;
    int compared = 0;
    for (int sceneIndex = 0; sceneIndex < 300; ++sceneIndex) {
        const LightingScene scene = generate.scene();
        const lighting::ReferenceLighting prepared = lighting::prepareLighting<double>(
            scene.lights, scene.lightEnabled, scene.model, scene.colorMaterial, scene.colorMaterialMode);
        for (int sample = 0; sample < 20; ++sample) {
            const Vec3 eyePos = generate.point(10);
            const Vec3 eyeNormal = generate.unitVector();
            const Vec4 color = generate.color();
            const reference::ReferenceColor ref = referenceFor(scene, Face::Front, eyePos, eyeNormal, color);
            if (ref.nearDiscontinuity) continue;
            const lighting::Material material =
                lighting::effectiveMaterial(prepared, scene.material[0], false, color);
            const lighting::BasicLitColor<double> lit = lighting::evaluateLighting(
                prepared, material, convertVector<double>(eyePos), convertVector<double>(eyeNormal));
            const double actual[7] = {lit.primary.x,   lit.primary.y,   lit.primary.z,  lit.primary.w,
                                      lit.secondary.x, lit.secondary.y, lit.secondary.z};
            const Channels expected = channelsOf(ref);
            const double tolerance =
                16 * DBL_EPSILON * (ref.termMagnitude + ref.exponentSensitivity) + DBL_MIN;
            for (int c = 0; c < 7; ++c) {
                const double error = std::fabs(actual[c] - expected.value[c]);
                largestBudgetFraction = std::max(largestBudgetFraction, error / tolerance);
                EXPECT_LE(error, tolerance) << channelName(c);
            }
            ++compared;
        }
    }
    std::printf("[double instantiation] %d comparisons, largest error %.2f DBL_EPSILON x (termMagnitude + "
                "exponentSensitivity)\n",
                compared, largestBudgetFraction * 16);
    EXPECT_GT(compared, 5500);
}

// The fast accuracy mode (SWGL_ACCURACY=fast) computes whole specular and spot exponents by repeated
// squaring: on random scenes with whole exponents it stays within a hundredth of an 8-bit step of the
// default path, and with fractional exponents it is the default path exactly.
TEST(RandomLighting, PowersBySquaringStayWithinAHundredthOfAStep) {
    SceneGenerator generate(4242);
    double largest = 0;
    int compared = 0;
    for (int sceneIndex = 0; sceneIndex < 300; ++sceneIndex) {
        LightingScene scene = generate.scene();
        // Two scenes in three with whole exponents, the third with exponents halfway between two.
        const bool whole = sceneIndex % 3 != 0;
        auto adjust = [whole](float exponent) {
            return whole ? std::round(exponent) : std::min(127.5f, std::floor(exponent) + 0.5f);
        };
        for (lighting::Light& light : scene.lights)
            light.spotExponent = adjust(light.spotExponent);
        for (lighting::Material& material : scene.material)
            material.shininess = adjust(material.shininess);
        lighting::PreparedLighting usual = prepare(scene);
        lighting::PreparedLighting squaring = usual;
        squaring.powersBySquaring = true;
        for (int sample = 0; sample < 20; ++sample) {
            const Vec3 eyePos = generate.point(10);
            const Vec3 eyeNormal = generate.unitVector();
            const lighting::Material& material = scene.material[0];
            const Channels expected =
                channelsOf(lighting::evaluateLighting(usual, material, eyePos, eyeNormal));
            const Channels actual =
                channelsOf(lighting::evaluateLighting(squaring, material, eyePos, eyeNormal));
            for (int c = 0; c < 7; ++c) {
                const double error = std::fabs(actual.value[c] - expected.value[c]);
                if (!whole) {
                    EXPECT_EQ(error, 0.0) << channelName(c);
                }
                largest = std::max(largest, error);
            }
            ++compared;
        }
    }
    std::printf("[powers by squaring] %d comparisons, largest difference %.3g (an 8-bit step is %.3g)\n",
                compared, largest, 1.0 / 255);
    EXPECT_LT(largest, 0.01 / 255);
}

} // namespace
} // namespace swgl::lighting_test
