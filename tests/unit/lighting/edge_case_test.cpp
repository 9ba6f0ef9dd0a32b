// The lighting equation's edge cases, each checked against the reference and against the value it must
// take, with the reason. Unless stated, light 0 is white and directional along +z, the material the
// GL default with a white specular.

#include "lighting_test_support.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>

namespace swgl::lighting_test {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kTolerance = 16 * FLT_EPSILON; // the random test's budget, for values of order 1

LightingScene whiteLightScene() {
    LightingScene scene = defaultScene();
    scene.material[0].specular = {1, 1, 1, 1};
    scene.material[0].shininess = 10;
    scene.material[1] = scene.material[0];
    return scene;
}

// Fast path == reference on every channel, and the fast path finite; returns the fast colour.
lighting::LitColor expectMatches(const LightingScene& scene, const Vec3& eyePos, const Vec3& eyeNormal,
                                 Face face = Face::Front, const Vec4& vertexColor = {1, 1, 1, 1}) {
    const lighting::LitColor fast = fastLighting(scene, face, eyePos, eyeNormal, vertexColor);
    const Channels actual = channelsOf(fast);
    const reference::ReferenceColor ref = referenceFor(scene, face, eyePos, eyeNormal, vertexColor);
    const Channels expected = channelsOf(ref);
    for (int c = 0; c < 7; ++c)
        EXPECT_NEAR(actual.value[c], expected.value[c], toleranceFor(ref)) << channelName(c);
    EXPECT_TRUE(allFinite(fast));
    return fast;
}

// The colour with no light reaching the face: emission + scene ambient * material ambient + light ambient
// * material ambient (for lights whose attenuation * spot is not 0). GL defaults: 0.2 * 0.2 = 0.04.
constexpr float kSceneAmbientOnly = 0.2f * 0.2f;

TEST(LightingEdges, NormalFacingAwayGivesNoDiffuseAndNoSpecular) {
    // n . l < 0: the diffuse max(n.l, 0) is 0, and f = 0 removes the specular although the local viewer
    // puts h on the normal's side.
    LightingScene scene = whiteLightScene();
    scene.model.localViewer = true;
    const lighting::LitColor lit = expectMatches(scene, {0, 0, -1}, normalize(Vec3{0.3f, 0, -1}));
    EXPECT_FLOAT_EQ(lit.primary.x, kSceneAmbientOnly);
}

TEST(LightingEdges, NormalPerpendicularToLightGivesNoSpecular) {
    // n . l = 0 exactly: diffuse 0, and the specular is off as well (f = 0 when n.l is not positive, GL
    // 1.5 2.14.1; Mesa's test is n.l > 0), so with shininess 0 the highlight does not become 1.
    LightingScene scene = whiteLightScene();
    scene.material[0].shininess = 0;
    const lighting::LitColor lit = expectMatches(scene, {0, 0, -1}, {1, 0, 0});
    EXPECT_FLOAT_EQ(lit.primary.x, kSceneAmbientOnly);
}

TEST(LightingEdges, HalfVectorBehindNormalGivesNoHighlightEvenWithShininessZero) {
    // Light along +x, infinite viewer (0, 0, 1), normal (1, 0, -1)/sqrt 2: n . l > 0 but n . h = 0;
    // tilting further (0.5, 0, -1) makes n . h < 0. Mesa's x^s is 0 for x <= 0 even when s = 0, where
    // C's pow would give 1. The diffuse stays.
    LightingScene scene = whiteLightScene();
    scene.lights[0].eyePosition = {1, 0, 0, 0};
    scene.material[0].shininess = 0;
    const Vec3 normal = normalize(Vec3{0.5f, 0, -1});
    const lighting::LitColor lit = expectMatches(scene, {0, 0, -1}, normal);
    EXPECT_FLOAT_EQ(lit.primary.x, kSceneAmbientOnly + 0.8f * normal.x);
}

TEST(LightingEdges, ShininessZeroGivesFullSpecularWhereverLit) {
    // x^0 = 1 for every x > 0: the whole specular colour is added wherever n . l > 0 and n . h > 0.
    LightingScene scene = whiteLightScene();
    scene.material[0].shininess = 0;
    const Vec3 normal = normalize(Vec3{0.6f, 0, 0.8f});
    const lighting::LitColor lit = expectMatches(scene, {0, 0, -1}, normal);
    EXPECT_NEAR(lit.primary.x, kSceneAmbientOnly + 0.8f * normal.z + 1.0f, kTolerance);
}

TEST(LightingEdges, ShininessMaximumGivesNarrowHighlight) {
    // s = 128: 1 on the half vector, cos^128 off it (cos 10 deg: 0.142), 0 to float precision at 45 deg.
    LightingScene scene = whiteLightScene();
    scene.material[0].shininess = 128;
    scene.model.separateSpecular = true;
    EXPECT_NEAR(expectMatches(scene, {0, 0, -1}, {0, 0, 1}).secondary.x, 1.0, kTolerance);
    // Light along the normal rotated: n = z, h at angle a from z with l = rotate(z, 2a).
    const double angle = 10 * M_PI / 180;
    scene.lights[0].eyePosition = {float(std::sin(2 * angle)), 0, float(std::cos(2 * angle)), 0};
    const double expected = std::pow(std::cos(angle), 128);
    // x^128 multiplies the ~1e-7 relative error of float's n . h by 128.
    EXPECT_NEAR(expectMatches(scene, {0, 0, -1}, {0, 0, 1}).secondary.x, expected, 128 * 4 * FLT_EPSILON);
}

// A positional spot light at the origin pointing down -z, the vertex at `eyePos`, normal towards it.
LightingScene spotScene(float cutoff, float exponent) {
    LightingScene scene = whiteLightScene();
    scene.lights[0].eyePosition = {0, 0, 0, 1};
    scene.lights[0].ambient = {0.5f, 0.5f, 0.5f, 1};
    scene.lights[0].spotCutoff = cutoff;
    scene.lights[0].spotExponent = exponent;
    return scene;
}

TEST(LightingEdges, SpotConeEdgeIsOutside) {
    // Cutoff 0: the only direction in the cone is the axis itself, where cos = 1 = cos(cutoff) exactly
    // (an axis vector normalizes exactly). Mesa's test is strict, so the light gives nothing, not even
    // its ambient.
    const LightingScene scene = spotScene(0, 0);
    const lighting::LitColor lit = expectMatches(scene, {0, 0, -5}, {0, 0, 1});
    EXPECT_FLOAT_EQ(lit.primary.x, kSceneAmbientOnly);
}

TEST(LightingEdges, SpotCutoffNinetyAtThePerpendicularGivesZero) {
    // Cutoff 90 with the vertex exactly beside the light (cos = 0): outside, as Mesa's cutoff cosine is
    // clamped to 0 (and its 0^e is 0 for every e, exponent 0 included). Just inside (89 deg off the axis)
    // the exponent-0 spot gives 1.
    const LightingScene scene = spotScene(90, 0);
    EXPECT_FLOAT_EQ(expectMatches(scene, {5, 0, 0}, {-1, 0, 0}).primary.x, kSceneAmbientOnly);
    const float inside = float(89 * M_PI / 180);
    const lighting::LitColor lit =
        expectMatches(scene, {5 * std::sin(inside), 0, -5 * std::cos(inside)}, {0, 0, 1});
    EXPECT_GT(lit.primary.x, kSceneAmbientOnly + 0.5f * 0.2f - 1e-6f);
}

TEST(LightingEdges, SpotConeEdgeIsDecidedAsLlvmpipeDecidesIt) {
    // Cell (7, 7) of the conformance scene spot_cone_edge_ulps: a light at infinity towards (0.36, 0.48,
    // 0.8), cutoff 15, the spot direction one float step from 15 degrees off it. llvmpipe lights the cell
    // (measured): the spot cosine clears the cutoff's only with the direction normalised twice (as Mesa
    // does at validate time) and the dot product summed x + (y + z) (as llvmpipe sums it); normalised
    // once, or summed (x + y) + z, it is outside and the light adds nothing.
    const double angle = 15 * M_PI / 180;
    LightingScene scene = spotScene(15, 0);
    scene.lights[0].eyePosition = {0.36f, 0.48f, 0.8f, 0};
    const float x = std::nextafter(float(-0.36 * std::cos(angle) + 0.8 * std::sin(angle)), -HUGE_VALF);
    scene.lights[0].eyeSpotDirection = {x, float(-0.48 * std::cos(angle) - 0.6 * std::sin(angle)),
                                        float(-0.8 * std::cos(angle))};
    const lighting::LitColor lit = fastLighting(scene, Face::Front, {0, 0, -5}, {0, 0, 1}, {1, 1, 1, 1});
    EXPECT_GT(lit.primary.x, kSceneAmbientOnly + 0.5f * 0.2f); // the light's ambient and diffuse
}

TEST(LightingEdges, SpotCutoff180LightsEveryDirection) {
    // Cutoff 180 turns the spot off: a vertex behind the light (cos = -1) is lit with spot factor 1, even
    // with an exponent set: ambient and diffuse. (No highlight: l = (0, 0, -1) and the infinite viewer's
    // (0, 0, 1) sum to zero, so h = 0 and n . h = 0.)
    const LightingScene scene = spotScene(180, 64);
    const lighting::LitColor lit = expectMatches(scene, {0, 0, 5}, {0, 0, -1});
    EXPECT_FLOAT_EQ(lit.primary.x, kSceneAmbientOnly + 0.5f * 0.2f + 0.8f);
}

TEST(LightingEdges, SpotAppliesToDirectionalLights) {
    // Mesa applies the cone to w = 0 lights too: a directional light along +z with its spot pointing
    // along +z (so PV = -z is opposite the spot direction) gives nothing.
    LightingScene scene = spotScene(30, 0);
    scene.lights[0].eyePosition = {0, 0, 1, 0};
    scene.lights[0].eyeSpotDirection = {0, 0, 1};
    EXPECT_FLOAT_EQ(expectMatches(scene, {0, 0, -5}, {0, 0, 1}).primary.x, kSceneAmbientOnly);
}

TEST(LightingEdges, DirectionalLightIgnoresAttenuation) {
    // Attenuation is 1 for w = 0 lights whatever k0, k1, k2 say (GL 1.5 2.14.1).
    LightingScene scene = whiteLightScene();
    const lighting::LitColor plain = expectMatches(scene, {3, 4, -50}, {0, 0, 1});
    scene.lights[0].constantAttenuation = 4;
    scene.lights[0].linearAttenuation = 2;
    scene.lights[0].quadraticAttenuation = 1;
    const lighting::LitColor attenuated = expectMatches(scene, {3, 4, -50}, {0, 0, 1});
    EXPECT_EQ(plain.primary.x, attenuated.primary.x);
}

TEST(LightingEdges, AttenuationScalesAmbientToo) {
    // att multiplies the light's ambient term as well as diffuse and specular (GL 1.5 2.14.1).
    LightingScene scene = spotScene(180, 0);
    scene.lights[0].constantAttenuation = 2;
    scene.lights[0].diffuse = scene.lights[0].specular = {0, 0, 0, 1};
    EXPECT_FLOAT_EQ(expectMatches(scene, {0, 0, -5}, {0, 0, 1}).primary.x,
                    kSceneAmbientOnly + 0.5f * 0.2f / 2);
}

TEST(LightingEdges, ZeroNormalGivesAmbientOnly) {
    // A zero normal (glNormal3f(0, 0, 0); GL_NORMALIZE leaves it zero, see normal_fog_test) makes every
    // n . l zero: diffuse and specular vanish, the colour is the ambient sum, finite.
    LightingScene scene = whiteLightScene();
    scene.lights[0].ambient = {0.5f, 0.5f, 0.5f, 1};
    EXPECT_FLOAT_EQ(expectMatches(scene, {0, 0, -1}, {0, 0, 0}).primary.x, kSceneAmbientOnly + 0.5f * 0.2f);
}

TEST(LightingEdges, LightAtTheVertex) {
    // d = 0: VP has no direction (taken as zero, so n . l = 0), attenuation is 1 / k0; a spot with a
    // cutoff below 90 sees cos = 0 and excludes the vertex. Finite either way.
    LightingScene scene = spotScene(180, 0);
    scene.lights[0].eyePosition = {1, 2, -3, 1};
    scene.lights[0].constantAttenuation = 2;
    EXPECT_FLOAT_EQ(expectMatches(scene, {1, 2, -3}, {0, 0, 1}).primary.x,
                    kSceneAmbientOnly + 0.5f * 0.2f / 2);
    scene.lights[0].spotCutoff = 45;
    EXPECT_FLOAT_EQ(expectMatches(scene, {1, 2, -3}, {0, 0, 1}).primary.x, kSceneAmbientOnly);
}

TEST(LightingEdges, AllZeroAttenuationGivesNoLightInsteadOfInfinity) {
    // k0 = k1 = k2 = 0 makes att = 1/0; GL leaves it undefined. swgl (and the reference) take the light
    // as contributing nothing, so the colour stays finite. At d = 0 with k0 = 0 the same holds.
    LightingScene scene = spotScene(180, 0);
    scene.lights[0].constantAttenuation = 0;
    EXPECT_FLOAT_EQ(expectMatches(scene, {0, 0, -5}, {0, 0, 1}).primary.x, kSceneAmbientOnly);
    scene.lights[0].linearAttenuation = 1;
    scene.lights[0].eyePosition = {0, 0, -5, 1};
    EXPECT_FLOAT_EQ(expectMatches(scene, {0, 0, -5}, {0, 0, 1}).primary.x, kSceneAmbientOnly);
}

// A positional light straight above the vertex at distance `scale` along the normal, the scene scaled by
// `scale` as a whole: lighting is scale-invariant without attenuation, so every scale gives the colour of
// scale 1.
class LightingScales : public ::testing::TestWithParam<float> {};

TEST_P(LightingScales, ScaleInvariantSceneGivesTheSameColour) {
    const float scale = GetParam();
    LightingScene scene = whiteLightScene();
    scene.model.localViewer = true;
    scene.lights[0].eyePosition = {0.3f * scale, 0.4f * scale, -1.0f * scale, 1};
    const Vec3 eyePos{0.1f * scale, -0.2f * scale, -2.0f * scale};
    const Vec3 normal = normalize(Vec3{0.2f, 0.3f, 1});
    const lighting::LitColor lit = expectMatches(scene, eyePos, normal);
    LightingScene unitScene = scene;
    unitScene.lights[0].eyePosition = {0.3f, 0.4f, -1.0f, 1};
    const lighting::LitColor unit =
        fastLighting(unitScene, Face::Front, {0.1f, -0.2f, -2.0f}, normal, {1, 1, 1, 1});
    // The scaled inputs round differently from the unit ones (1 ulp each), which the shininess of 10
    // amplifies: the same budget as against the reference.
    EXPECT_NEAR(
        lit.primary.x, unit.primary.x,
        toleranceFor(referenceFor(unitScene, Face::Front, {0.1f, -0.2f, -2.0f}, normal, {1, 1, 1, 1})));
}

INSTANTIATE_TEST_SUITE_P(TinyToHuge, LightingScales,
                         ::testing::Values(1e-30f, 1e-25f, 1e-20f, 1e-15f, 1e-10f, 1e-5f, 1.0f, 1e5f, 1e10f,
                                           1e15f, 1e20f));

TEST(LightingEdges, NonFiniteGeometryGivesFiniteColours) {
    // NaN or infinite normals, positions, light positions and spot directions (none of which GL
    // validates) must not make the raw fast-path colour NaN or infinite: the terms they reach drop out.
    const Vec3 badVectors[] = {{kNaN, 0, 1}, {kInf, 0, 1}, {-kInf, kInf, 0}, {kNaN, kNaN, kNaN}};
    for (const Vec3& bad : badVectors) {
        for (float w : {0.0f, 1.0f}) {
            LightingScene scene = spotScene(45, 2);
            scene.model.localViewer = true;
            scene.lights[0].eyePosition = {0, 0, 1, w};
            const Vec3 good{0, 0, 1};
            EXPECT_TRUE(allFinite(fastLighting(scene, Face::Front, bad, good, {1, 1, 1, 1})));
            EXPECT_TRUE(allFinite(fastLighting(scene, Face::Front, {0, 0, -1}, bad, {1, 1, 1, 1})));
            scene.lights[0].eyePosition = {bad.x, bad.y, bad.z, w};
            EXPECT_TRUE(allFinite(fastLighting(scene, Face::Front, {0, 0, -1}, good, {1, 1, 1, 1})));
            scene.lights[0].eyePosition = {0, 0, 1, w};
            scene.lights[0].eyeSpotDirection = bad;
            EXPECT_TRUE(allFinite(fastLighting(scene, Face::Front, {0, 0, -1}, good, {1, 1, 1, 1})));
        }
    }
}

TEST(LightingEdges, InfiniteAttenuationGivesNoLight) {
    // glLight accepts +inf attenuation (it only rejects negatives and NaN): att = 1/inf = 0, and at d = 0
    // inf * 0 is NaN in the polynomial, which must also come out as "no light", not NaN.
    LightingScene scene = spotScene(180, 0);
    scene.lights[0].linearAttenuation = kInf;
    EXPECT_FLOAT_EQ(expectMatches(scene, {0, 0, -5}, {0, 0, 1}).primary.x, kSceneAmbientOnly);
    EXPECT_TRUE(allFinite(fastLighting(scene, Face::Front, {0, 0, 0}, {0, 0, 1}, {1, 1, 1, 1})));
}

TEST(LightingEdges, UnnormalizedNormalWithZeroSpecularStaysFinite) {
    // Without GL_NORMALIZE a shrunk modelview lengthens normals: |n| = 4 and s = 128 make (n . h)^128
    // = 4^128 overflow float. With a zero specular colour (the GL default) the highlight must still add
    // nothing: inf * 0 would be NaN, which the pipeline's clamp turns into black instead of the diffuse
    // colour.
    LightingScene scene = whiteLightScene();
    scene.material[0].specular = {0, 0, 0, 1};
    scene.material[0].shininess = 128;
    const lighting::LitColor lit = fastLighting(scene, Face::Front, {0, 0, -1}, {0, 0, 4}, {1, 1, 1, 1});
    EXPECT_TRUE(allFinite(lit));
    EXPECT_GE(lit.primary.x, 1.0f); // 0.04 + 0.8 * 4: clamps to 1, as the reference's 3.24 does
}

TEST(LightingEdges, TwoSidedBackFaceUsesBackMaterialAndFlippedNormal) {
    // The back face is lit with the back material and -n: a normal pointing away from the light lights
    // the back face fully.
    LightingScene scene = whiteLightScene();
    scene.model.twoSide = true;
    scene.material[1].diffuse = {0, 1, 0, 0.5f};
    const lighting::LitColor back = expectMatches(scene, {0, 0, -1}, {0, 0, -1}, Face::Back);
    EXPECT_FLOAT_EQ(back.primary.y, 0.2f * 0.2f + 1.0f + 1.0f);
    EXPECT_FLOAT_EQ(back.primary.w, 0.5f); // alpha: the back material's diffuse alpha
}

TEST(LightingEdges, ColorMaterialReplacesTrackedProperty) {
    // GL_COLOR_MATERIAL with GL_DIFFUSE: the vertex colour is the diffuse (and so the alpha).
    LightingScene scene = whiteLightScene();
    scene.colorMaterial = true;
    scene.colorMaterialMode.property = lighting::ColorMaterialProperty::Diffuse;
    const lighting::LitColor lit =
        expectMatches(scene, {0, 0, -1}, {0, 0, 1}, Face::Front, {0.25f, 0.5f, 0.75f, 0.3f});
    EXPECT_FLOAT_EQ(lit.primary.z, kSceneAmbientOnly + 0.75f + 1.0f);
    EXPECT_FLOAT_EQ(lit.primary.w, 0.3f);
}

} // namespace
} // namespace swgl::lighting_test
