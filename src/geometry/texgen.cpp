#include "geometry/texgen.h"

#include <cmath>

namespace swgl::geometry {

namespace {

Vec3 eyeNormalOf(const TexGenStage& stage, const Vec3& objectNormal) {
    const Vec3 normal = toVec3(stage.normalMatrix.transform(toVec4(objectNormal, 0.0f)));
    if (stage.normalize) return swgl::normalize(normal);
    if (stage.rescaleNormal) return normal * stage.rescaleFactor;
    return normal;
}

// What the sphere, reflection and normal maps read, computed once per vertex whichever of them run.
struct EyeVectors {
    Vec3 normal;     // n': the eye-space normal
    Vec3 reflection; // r = u - 2 n' (n' . u), u the unit vector from the eye to the vertex
};

EyeVectors eyeVectorsOf(const TexGenStage& stage, const Vec4& eyePos, const Vec3& objectNormal) {
    EyeVectors vectors;
    vectors.normal = eyeNormalOf(stage, objectNormal);
    const Vec3 u = swgl::normalize(toVec3(eyePos));
    vectors.reflection = u - vectors.normal * (2.0f * dot(vectors.normal, u));
    return vectors;
}

// Sphere map: m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2), s = rx / m + 1/2, t = ry / m + 1/2.
float sphereCoordinate(const Vec3& reflection, int coord) {
    const Vec3 shifted{reflection.x, reflection.y, reflection.z + 1.0f};
    const float lengthSquared = dot(shifted, shifted);
    const float halfInverseM = lengthSquared > 0.0f ? 0.5f / std::sqrt(lengthSquared) : 0.0f;
    const float r = coord == 0 ? reflection.x : reflection.y;
    return r * halfInverseM + 0.5f;
}

float component(const Vec3& v, int coord) {
    return coord == 0 ? v.x : coord == 1 ? v.y : v.z;
}

} // namespace

void summarizeTexGen(TexGenStage& stage) {
    stage.enabled = stage.coordMask != 0;
    stage.needsEyePos = false;
    stage.needsEyeNormal = false;
    for (int coord = 0; coord < 4; ++coord) {
        if (!((stage.coordMask >> coord) & 1)) continue;
        const TexGenMode mode = stage.mode[coord];
        stage.needsEyePos |= mode != TexGenMode::ObjectLinear;
        stage.needsEyeNormal |= mode != TexGenMode::ObjectLinear && mode != TexGenMode::EyeLinear;
    }
}

Vec4 generateTexCoord(const TexGenStage& stage, const Vec4& objectPos, const Vec4& eyePos,
                      const Vec3& objectNormal, const Vec4& current) {
    float coords[4] = {current.x, current.y, current.z, current.w};
    const EyeVectors vectors =
        stage.needsEyeNormal ? eyeVectorsOf(stage, eyePos, objectNormal) : EyeVectors{};
    for (int coord = 0; coord < 4; ++coord) {
        if (!((stage.coordMask >> coord) & 1)) continue;
        switch (stage.mode[coord]) {
        case TexGenMode::ObjectLinear:
            coords[coord] = dot(stage.objectPlane[coord], objectPos);
            break;
        case TexGenMode::EyeLinear:
            coords[coord] = dot(stage.eyePlane[coord], eyePos);
            break;
        case TexGenMode::SphereMap:
            coords[coord] = sphereCoordinate(vectors.reflection, coord);
            break;
        case TexGenMode::ReflectionMap:
            coords[coord] = component(vectors.reflection, coord);
            break;
        case TexGenMode::NormalMap:
            coords[coord] = component(vectors.normal, coord);
            break;
        }
    }
    return {coords[0], coords[1], coords[2], coords[3]};
}

} // namespace swgl::geometry
