#pragma once
// Helpers shared by the lighting unit tests: run the fast path (src/lighting) on a reference scene the way
// the vertex pipeline does (src/geometry/pipeline.cpp lightVertex), and compare with the reference.

#include "lighting/lighting_model.h"
#include "reference/lighting_reference.h"

#include <cfloat>
#include <cmath>

namespace swgl::lighting_test {

using reference::DVec3;
using reference::DVec4;
using reference::Face;
using reference::LightingScene;

inline lighting::PreparedLighting prepare(const LightingScene& scene) {
    return lighting::prepareLighting(scene.lights, scene.lightEnabled, scene.model, scene.colorMaterial,
                                     scene.colorMaterialMode);
}

// One face lit by the fast path: the back face takes the back material and the negated normal, as
// lightVertex does for two-sided lighting.
inline lighting::LitColor fastLighting(const LightingScene& scene, Face face, const Vec3& eyePos,
                                       const Vec3& eyeNormal, const Vec4& vertexColor) {
    const lighting::PreparedLighting prepared = prepare(scene);
    const bool back = face == Face::Back;
    const lighting::Material material =
        lighting::effectiveMaterial(prepared, scene.material[back ? 1 : 0], back, vertexColor);
    return lighting::evaluateLighting(prepared, material, eyePos, back ? eyeNormal * -1.0f : eyeNormal);
}

inline reference::ReferenceColor referenceFor(const LightingScene& scene, Face face, const Vec3& eyePos,
                                              const Vec3& eyeNormal, const Vec4& vertexColor) {
    return reference::referenceLighting(scene, face, reference::toDouble(eyePos),
                                        reference::toDouble(eyeNormal), reference::toDouble(vertexColor));
}

// Error budget, relative to the reference's termMagnitude (the sum of |every product| in the channel) plus
// its exponentSensitivity (the same products times their exponents, since x^s turns a relative error e of
// x into s * e). Each channel sums up to 1 + 2 + 8 * 3 products of ~10 float operations each (dot
// products, a sqrt and a division to normalize, the attenuation polynomial and its reciprocal, std::pow's
// <= 1 ulp), each rounding by at most FLT_EPSILON / 2. Rounding errors of independent operations add like
// a random walk, so ~27 * 10 of them stay within about sqrt(270) ~ 16 half-epsilons; the worst case
// (all of one sign) would be ~135. Measured: 1.2 FLT_EPSILON on 20000 comparisons, so 16 FLT_EPSILON
// (1.9e-6 relative) holds that with room and still catches any wrong term (errors of order 1e-2 and up).
inline constexpr double kRelativeBudget = 16 * FLT_EPSILON;

inline double toleranceFor(const reference::ReferenceColor& ref) {
    return kRelativeBudget * (ref.termMagnitude + ref.exponentSensitivity) + FLT_MIN;
}

// The seven lit channels in one array: primary RGBA, secondary RGB.
struct Channels {
    double value[7];
};
inline Channels channelsOf(const lighting::LitColor& lit) {
    return {{lit.primary.x, lit.primary.y, lit.primary.z, lit.primary.w, lit.secondary.x, lit.secondary.y,
             lit.secondary.z}};
}
inline Channels channelsOf(const reference::ReferenceColor& ref) {
    return {{ref.primary.x, ref.primary.y, ref.primary.z, ref.primary.w, ref.secondary.x, ref.secondary.y,
             ref.secondary.z}};
}
inline const char* channelName(int channel) {
    static const char* const names[7] = {"primary R",   "primary G",   "primary B",  "primary A",
                                         "secondary R", "secondary G", "secondary B"};
    return names[channel];
}

inline bool allFinite(const lighting::LitColor& lit) {
    const Channels channels = channelsOf(lit);
    for (double value : channels.value)
        if (!std::isfinite(value)) return false;
    return true;
}

// A scene with light 0 enabled and everything else at the GL defaults.
inline LightingScene defaultScene() {
    LightingScene scene;
    scene.lights[0].diffuse = {1, 1, 1, 1};
    scene.lights[0].specular = {1, 1, 1, 1};
    scene.lightEnabled[0] = true;
    scene.material[1] = scene.material[0];
    return scene;
}

} // namespace swgl::lighting_test
