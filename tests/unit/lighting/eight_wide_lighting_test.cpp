// evaluateLightingEightWide against evaluateLighting, lane by lane, bit for bit, and the per-pixel
// lighting's fragment batches against one fragment at a time: random one-sided scenes (local viewer or
// not, separate specular or not, spots, attenuation, the fast mode's powers) at random vertices, among
// them the scalar code's unusual cases (a zero normal, a vertex at a positional light, lengths whose
// squares overflow, NaN).

#include "lighting/lighting_eight_wide.h"
#include "lighting/per_pixel_lighting.h"
#include "scene_generator.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>

namespace swgl::lighting_test {
namespace {

uint32_t bitsOf(float value) {
    uint32_t bits;
    std::memcpy(&bits, &value, sizeof(bits));
    return bits;
}

// A vertex position and normal, now and then one the eight-wide code hands back to the scalar code.
struct TestVertex {
    Vec3 eyePos, normal;
};

TestVertex randomVertex(SceneGenerator& generator, const LightingScene& scene) {
    TestVertex vertex{generator.point(8), generator.unitVector() * generator.uniform(0.5f, 1.5f)};
    switch (int(generator.uniform(0, 16))) {
    case 0:
        vertex.normal = {0, 0, 0};
        break;
    case 1:
        for (int i = 0; i < lighting::kMaxLights; ++i) {
            const Vec4& position = scene.lights[i].eyePosition;
            if (scene.lightEnabled[i] && position.w != 0.0f)
                vertex.eyePos = {position.x / position.w, position.y / position.w, position.z / position.w};
        }
        break;
    case 2:
        vertex.eyePos = vertex.eyePos * 1.0e20f;
        break;
    case 3:
        vertex.normal.y = std::numeric_limits<float>::quiet_NaN();
        break;
    case 4:
        vertex.eyePos = vertex.eyePos * 1.0e-22f;
        break;
    default:
        break;
    }
    return vertex;
}

void expectSameBits(const lighting::LitColor& expected, const lighting::EightLitColors& actual, int lane) {
    const float primary[4] = {expected.primary.x, expected.primary.y, expected.primary.z, expected.primary.w};
    const float secondary[4] = {expected.secondary.x, expected.secondary.y, expected.secondary.z,
                                expected.secondary.w};
    for (int c = 0; c < 4; ++c) {
        EXPECT_EQ(bitsOf(actual.primary[c][lane]), bitsOf(primary[c]))
            << "primary " << c << ": " << actual.primary[c][lane] << " vs " << primary[c];
        EXPECT_EQ(bitsOf(actual.secondary[c][lane]), bitsOf(secondary[c]))
            << "secondary " << c << ": " << actual.secondary[c][lane] << " vs " << secondary[c];
    }
}

TEST(EightWideLighting, MatchesEvaluateLightingBitForBit) {
    SceneGenerator generator(20261213);
    int compared = 0;
    for (int sceneIndex = 0; sceneIndex < 400; ++sceneIndex) {
        LightingScene scene = generator.scene();
        scene.model.twoSide = false;
        scene.colorMaterial = false;
        scene.model.specularModel = lighting::SpecularModel::HalfVector;
        lighting::PreparedLighting prepared = prepare(scene);
        prepared.powersBySquaring = generator.coin();
        if (!lighting::hasEightWideLighting(prepared)) GTEST_SKIP() << "no AVX2 here";
        for (int round = 0; round < 4; ++round) {
            lighting::EightVertices lanes;
            TestVertex vertices[lighting::kLightingLanes];
            for (int lane = 0; lane < lighting::kLightingLanes; ++lane) {
                vertices[lane] = randomVertex(generator, scene);
                lanes.eyeX[lane] = vertices[lane].eyePos.x;
                lanes.eyeY[lane] = vertices[lane].eyePos.y;
                lanes.eyeZ[lane] = vertices[lane].eyePos.z;
                lanes.normalX[lane] = vertices[lane].normal.x;
                lanes.normalY[lane] = vertices[lane].normal.y;
                lanes.normalZ[lane] = vertices[lane].normal.z;
            }
            lighting::EightLitColors lit;
            lighting::evaluateLightingEightWide(prepared, scene.material[0], lanes, &lit);
            for (int lane = 0; lane < lighting::kLightingLanes; ++lane) {
                SCOPED_TRACE(testing::Message() << "scene " << sceneIndex << " lane " << lane);
                expectSameBits(lighting::evaluateLighting(prepared, scene.material[0], vertices[lane].eyePos,
                                                          vertices[lane].normal),
                               lit, lane);
                ++compared;
            }
            if (HasFailure()) return;
        }
    }
    EXPECT_EQ(compared, 400 * 4 * lighting::kLightingLanes);
}

TEST(EightWideLighting, LeavesTwoSidedColourMaterialAndReflectionModelToTheScalarCode) {
    SceneGenerator generator(7);
    LightingScene scene = generator.scene();
    scene.model.twoSide = false;
    scene.colorMaterial = false;
    scene.model.specularModel = lighting::SpecularModel::HalfVector;
    if (!lighting::hasEightWideLighting(prepare(scene))) GTEST_SKIP() << "no AVX2 here";
    LightingScene twoSided = scene;
    twoSided.model.twoSide = true;
    EXPECT_FALSE(lighting::hasEightWideLighting(prepare(twoSided)));
    LightingScene colourMaterial = scene;
    colourMaterial.colorMaterial = true;
    EXPECT_FALSE(lighting::hasEightWideLighting(prepare(colourMaterial)));
    LightingScene reflection = scene;
    reflection.model.specularModel = lighting::SpecularModel::ReflectionVector;
    EXPECT_FALSE(lighting::hasEightWideLighting(prepare(reflection)));
}

// Where the per-pixel lighting tests keep a fragment's varyings: colour, eye position, normal, face.
constexpr int kColor = 0, kEyePosition = 4, kEyeNormal = 8, kBackFace = 11, kVaryings = 12;

lighting::PerPixelLighting perPixelLightingOf(const LightingScene& scene) {
    lighting::PerPixelLighting data;
    data.prepared = prepare(scene);
    data.material[0] = scene.material[0];
    data.material[1] = scene.material[1];
    data.colorVarying = kColor;
    data.eyePositionVarying = kEyePosition;
    data.eyeNormalVarying = kEyeNormal;
    data.backFaceVarying = kBackFace;
    return data;
}

// The per-pixel lighting of GL_PHONG_WIN fragments in batches (lightFragments) against one at a time
// (lightFragment): the same clamped colours, bit for bit, front and back faces, batches of 1 to 8.
TEST(EightWideLighting, FragmentBatchesMatchOneFragmentAtATime) {
    SceneGenerator generator(1213);
    for (int sceneIndex = 0; sceneIndex < 200; ++sceneIndex) {
        LightingScene scene = generator.scene();
        scene.colorMaterial = generator.coin() && generator.coin(); // mostly off: the eight-wide case
        const lighting::PerPixelLighting data = perPixelLightingOf(scene);
        const int count = 1 + sceneIndex % raster::kFragmentBatch;
        const bool backFace = generator.coin();
        float varyings[raster::kFragmentBatch][kVaryings];
        raster::FragmentInput inputs[raster::kFragmentBatch];
        for (int k = 0; k < count; ++k) {
            const Vec4 color = generator.color();
            const TestVertex vertex = randomVertex(generator, scene);
            // Interpolated normals are shorter than unit length; a few fragments of another face.
            const Vec3 normal = vertex.normal * generator.uniform(0.2f, 1.0f);
            const float face = (generator.uniform(0, 10) < 1) != backFace ? 1.0f : 0.0f;
            const float values[kVaryings] = {color.x,         color.y,         color.z,         color.w,
                                             vertex.eyePos.x, vertex.eyePos.y, vertex.eyePos.z, 0,
                                             normal.x,        normal.y,        normal.z,        face};
            std::memcpy(varyings[k], values, sizeof(values));
            inputs[k] = {k, 0, varyings[k]};
        }
        float primary[raster::kFragmentBatch][4], secondary[raster::kFragmentBatch][4];
        lighting::lightFragments(&data, inputs, count, primary, secondary);
        for (int k = 0; k < count; ++k) {
            float expectedPrimary[4], expectedSecondary[4];
            lighting::lightFragment(&data, inputs[k], expectedPrimary, expectedSecondary);
            for (int c = 0; c < 4; ++c) {
                ASSERT_EQ(bitsOf(primary[k][c]), bitsOf(expectedPrimary[c]))
                    << "scene " << sceneIndex << " fragment " << k;
                ASSERT_EQ(bitsOf(secondary[k][c]), bitsOf(expectedSecondary[c]))
                    << "scene " << sceneIndex << " fragment " << k;
            }
        }
    }
}

// The rasterizer's lanes (lightFragmentLanes: interpolated eye positions and normals, no varyings)
// against lightFragment on the same fragments, bit for bit, wherever hasLightingLanes holds; the
// normals as interpolated: shorter than unit length, now and then zero, tiny (squares that underflow)
// or NaN.
TEST(EightWideLighting, PixelLanesMatchOneFragmentAtATime) {
    SceneGenerator generator(1214);
    int scenesInLanes = 0;
    for (int sceneIndex = 0; sceneIndex < 200; ++sceneIndex) {
        LightingScene scene = generator.scene();
        scene.colorMaterial = false;
        const lighting::PerPixelLighting data = perPixelLightingOf(scene);
        if (!lighting::hasLightingLanes(data)) continue;
        ++scenesInLanes;
        raster::LitLanesInput lanes;
        float varyings[raster::kFragmentBatch][kVaryings];
        for (int lane = 0; lane < raster::kFragmentBatch; ++lane) {
            const TestVertex vertex = randomVertex(generator, scene);
            Vec3 normal = vertex.normal * generator.uniform(0.2f, 1.0f);
            if (generator.uniform(0, 16) < 1) normal = normal * 1.0e-25f;
            const float values[kVaryings] = {
                0,        0,        0,        0, vertex.eyePos.x, vertex.eyePos.y, vertex.eyePos.z, 0,
                normal.x, normal.y, normal.z, 0};
            std::memcpy(varyings[lane], values, sizeof(values));
            lanes.eyeX[lane] = vertex.eyePos.x, lanes.eyeY[lane] = vertex.eyePos.y;
            lanes.eyeZ[lane] = vertex.eyePos.z;
            lanes.normalX[lane] = normal.x, lanes.normalY[lane] = normal.y, lanes.normalZ[lane] = normal.z;
        }
        raster::LitLanesOutput lit;
        lighting::lightFragmentLanes(&data, lanes, &lit);
        for (int lane = 0; lane < raster::kFragmentBatch; ++lane) {
            float expectedPrimary[4], expectedSecondary[4];
            lighting::lightFragment(&data, {lane, 0, varyings[lane]}, expectedPrimary, expectedSecondary);
            for (int c = 0; c < 4; ++c) {
                ASSERT_EQ(bitsOf(lit.primary[c][lane]), bitsOf(expectedPrimary[c]))
                    << "scene " << sceneIndex << " lane " << lane;
                ASSERT_EQ(bitsOf(lit.secondary[c][lane]), bitsOf(expectedSecondary[c]))
                    << "scene " << sceneIndex << " lane " << lane;
            }
        }
    }
    if (scenesInLanes == 0) GTEST_SKIP() << "no AVX2 here";
    EXPECT_GT(scenesInLanes, 50);
}

} // namespace
} // namespace swgl::lighting_test
