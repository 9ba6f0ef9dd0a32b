// The reference accuracy mode (PipelineState::referenceArithmetic, SWGL_ACCURACY=reference) through the
// vertex stage: every clip position is the exact product rounded once to float, and every lit colour
// the independent double reference (tests/reference) rounded once, while the default float path misses
// the rounded exact product on some vertices (so the reference column measures something).

#include "geometry/pipeline.h"
#include "reference/lighting_reference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace swgl::geometry {
namespace {

// M * v with every product and sum in double, row by row over the float entries.
reference::DVec4 exactProduct(const Mat4& m, const reference::DVec4& v) {
    double out[4];
    for (int row = 0; row < 4; ++row)
        out[row] = double(m.at(row, 0)) * v.x + double(m.at(row, 1)) * v.y + double(m.at(row, 2)) * v.z +
                   double(m.at(row, 3)) * v.w;
    return {out[0], out[1], out[2], out[3]};
}

// Within one float ulp of the double value: what rounding it once allows (a different double summation
// order may round to the neighbour when the value lies that close to the midpoint).
bool withinOneUlp(float actual, double exact) {
    const float rounded = float(exact);
    return actual == rounded || actual == std::nextafter(rounded, actual);
}

class ReferenceArithmeticTest : public ::testing::Test {
  protected:
    void SetUp() override {
        state.modelview = Mat4::translation(0.3f, -0.2f, -6.0f) * Mat4::rotation(37.0f, 1, 2, 3) *
                          Mat4::scaling(1.1f, 0.9f, 1.3f);
        state.projection = Mat4::frustum(-1, 1, -1, 1, 1, 20);
        state.modelviewProjection = state.projection * state.modelview;
        state.viewport = Viewport{0, 0, 64, 64};
        state.clipVaryingCount = kRasterVaryingCount;

        scene.lightEnabled[0] = scene.lightEnabled[1] = true;
        scene.lights[0].diffuse = {0.9f, 0.7f, 0.5f, 1};
        scene.lights[0].specular = {1, 1, 1, 1};
        scene.lights[0].eyePosition = {1, 2, 3, 0};
        scene.lights[1].diffuse = {0.3f, 0.6f, 0.9f, 1};
        scene.lights[1].specular = {0.5f, 0.5f, 0.5f, 1};
        scene.lights[1].eyePosition = {-2, 1, -3, 1};
        scene.lights[1].linearAttenuation = 0.2f;
        scene.lights[1].eyeSpotDirection = {0.5f, -0.2f, -1};
        scene.lights[1].spotCutoff = 60;
        scene.lights[1].spotExponent = 7;
        scene.material[0].specular = {0.8f, 0.8f, 0.8f, 1};
        scene.material[0].shininess = 29;
        scene.material[1] = scene.material[0];

        VertexLighting& lighting = state.lighting;
        lighting.enabled = true;
        lighting.prepared = lighting::prepareLighting(scene.lights, scene.lightEnabled, scene.model,
                                                      scene.colorMaterial, scene.colorMaterialMode);
        lighting.referencePrepared = lighting::prepareLighting<double>(
            scene.lights, scene.lightEnabled, scene.model, scene.colorMaterial, scene.colorMaterialMode);
        lighting.material[0] = scene.material[0];
        lighting.material[1] = scene.material[1];
        Mat4 inverseModelview = Mat4::identity();
        ASSERT_TRUE(state.modelview.inverse(&inverseModelview));
        lighting.normalMatrix = inverseModelview.transposed();
        lighting.normalize = true;

        std::mt19937 random(31337);
        std::uniform_real_distribution<float> coordinate(-1.5f, 1.5f);
        for (int i = 0; i < 500; ++i) {
            const Vec4 position{coordinate(random), coordinate(random), coordinate(random), 1};
            const Vec3 normal{coordinate(random), coordinate(random), coordinate(random)};
            batch.append(position, {1, 1, 1, 1}, {0, 0, 0, 1}, 0, normal, {0, 0, 0, 1}, true);
        }
    }

    // Transforms and lights the batch (as points, which leave the per-vertex results in the scratch).
    const TransformedBatch& transform(bool referenceArithmetic) {
        state.referenceArithmetic = referenceArithmetic;
        drawBatch(PrimitiveType::Points, batch, state, scratch);
        return scratch.transformed;
    }

    PipelineState state;
    reference::LightingScene scene;
    VertexBatch batch;
    DrawScratch scratch;
};

TEST_F(ReferenceArithmeticTest, ClipPositionsAreTheExactProductRoundedOnce) {
    int defaultMisses = 0;
    for (bool referenceArithmetic : {true, false}) {
        const TransformedBatch& out = transform(referenceArithmetic);
        for (int i = 0; i < batch.size(); ++i) {
            const reference::DVec4 eye =
                exactProduct(state.modelview, reference::toDouble(batch.objectPos[i]));
            const reference::DVec4 clip = exactProduct(state.projection, eye);
            const double exact[4] = {clip.x, clip.y, clip.z, clip.w};
            for (int c = 0; c < 4; ++c) {
                const bool within = withinOneUlp(out.vertices[i].clipPos[c], exact[c]);
                if (referenceArithmetic)
                    EXPECT_TRUE(within) << "vertex " << i << " component " << c;
                else
                    defaultMisses += within ? 0 : 1;
            }
        }
    }
    // Float's product matrix rounds the entries of P * MV first and sums in float.
    EXPECT_GT(defaultMisses, 0);
}

TEST_F(ReferenceArithmeticTest, LitColoursAreTheDoubleReferenceRoundedOnce) {
    int defaultMisses = 0, compared = 0;
    for (bool referenceArithmetic : {true, false}) {
        const TransformedBatch& out = transform(referenceArithmetic);
        for (int i = 0; i < batch.size(); ++i) {
            const reference::DVec4 eye =
                exactProduct(state.modelview, reference::toDouble(batch.objectPos[i]));
            // The normal matrix is GL state the pipeline derived (float); applied here in double.
            const reference::DVec4 transformedNormal =
                exactProduct(state.lighting.normalMatrix, reference::toDouble(toVec4(batch.normal[i], 0.0f)));
            const reference::DVec3 normal{transformedNormal.x, transformedNormal.y, transformedNormal.z};
            const reference::ReferenceColor lit = reference::referenceLighting(
                scene, reference::Face::Front, {eye.x, eye.y, eye.z},
                normal * (1 / reference::length(normal)), reference::toDouble(batch.color[i]));
            if (lit.nearDiscontinuity) continue;
            const double expected[4] = {lit.primary.x, lit.primary.y, lit.primary.z, lit.primary.w};
            for (int c = 0; c < 4; ++c) {
                const double clamped = std::fmin(std::fmax(expected[c], 0.0), 1.0);
                const bool within = withinOneUlp(out.vertices[i].varyings[kColorVarying + c], clamped);
                if (referenceArithmetic)
                    EXPECT_TRUE(within) << "vertex " << i << " channel " << c;
                else
                    defaultMisses += within ? 0 : 1;
            }
            compared += referenceArithmetic ? 1 : 0;
        }
    }
    EXPECT_GT(compared, 450);
    EXPECT_GT(defaultMisses, 0); // float lighting is a few ulps off
}

} // namespace
} // namespace swgl::geometry
