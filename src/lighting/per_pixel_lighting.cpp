#include "lighting/per_pixel_lighting.h"

#include "lighting/lighting_eight_wide.h"

#include <algorithm>
#include <cmath>

namespace swgl::lighting {

namespace {

float clamp01(float value) {
    return value > 0.0f ? std::min(value, 1.0f) : 0.0f;
} // NaN -> 0

Vec3 varyingVec3(const float* varyings, int index) {
    return {varyings[index], varyings[index + 1], varyings[index + 2]};
}

// Interpolated normals are shorter than unit length between vertices: renormalized per pixel, in Real.
template <class Real>
LitColor lightAt(const BasicPreparedLighting<Real>& prepared, const Material& material, const Vec3& eyePos,
                 const Vec3& interpolatedNormal, bool backFace) {
    Vector3<Real> normal = normalize(convertVector<Real>(interpolatedNormal));
    if (backFace) normal = normal * Real(-1);
    const BasicLitColor<Real> lit = evaluateLighting(prepared, material, convertVector<Real>(eyePos), normal);
    return {convertVector<float>(lit.primary), convertVector<float>(lit.secondary)};
}

} // namespace

void lightFragment(const void* lighting, const raster::FragmentInput& input, float primary[4],
                   float secondary[4]) {
    const auto& data = *static_cast<const PerPixelLighting*>(lighting);
    const float* varyings = input.varyings;
    const bool backFace = varyings[data.backFaceVarying] > 0.5f;
    const Vec3 normal = varyingVec3(varyings, data.eyeNormalVarying);
    const Vec3 eyePos = varyingVec3(varyings, data.eyePositionVarying);
    const Vec4 vertexColor{varyings[data.colorVarying], varyings[data.colorVarying + 1],
                           varyings[data.colorVarying + 2], varyings[data.colorVarying + 3]};
    const Material material =
        effectiveMaterial(data.prepared, data.material[backFace ? 1 : 0], backFace, vertexColor);
    const LitColor lit = data.reference ? lightAt(data.referencePrepared, material, eyePos, normal, backFace)
                                        : lightAt(data.prepared, material, eyePos, normal, backFace);
    for (int c = 0; c < 4; ++c) {
        primary[c] = clamp01(lit.primary[c]);
        secondary[c] = clamp01(lit.secondary[c]);
    }
}

void lightFragments(const void* lighting, const raster::FragmentInput* input, int count, float (*primary)[4],
                    float (*secondary)[4]) {
    const auto& data = *static_cast<const PerPixelLighting*>(lighting);
    const bool backFace = count > 0 && input[0].varyings[data.backFaceVarying] > 0.5f;
    bool oneFace = true;
    for (int k = 1; k < count; ++k)
        oneFace = oneFace && (input[k].varyings[data.backFaceVarying] > 0.5f) == backFace;
    // Eight-wide only where it gives lightFragment's bits: float, no colour material (one material).
    // Eight lanes (their powers in lanes too) cost about as much as two fragments one at a time.
    constexpr int kFewestForEightWide = 2;
    if (data.reference || !oneFace || count < kFewestForEightWide || count > kLightingLanes ||
        !hasEightWideLighting(data.prepared)) {
        for (int k = 0; k < count; ++k)
            lightFragment(lighting, input[k], primary[k], secondary[k]);
        return;
    }
    EightVertices lanes;
    for (int lane = 0; lane < kLightingLanes; ++lane) {
        const float* varyings = input[std::min(lane, count - 1)].varyings;
        // lightAt's normal: renormalized in float, flipped for a back face.
        Vec3 normal = normalize(varyingVec3(varyings, data.eyeNormalVarying));
        if (backFace) normal = normal * -1.0f;
        const Vec3 eyePos = varyingVec3(varyings, data.eyePositionVarying);
        lanes.eyeX[lane] = eyePos.x, lanes.eyeY[lane] = eyePos.y, lanes.eyeZ[lane] = eyePos.z;
        lanes.normalX[lane] = normal.x, lanes.normalY[lane] = normal.y, lanes.normalZ[lane] = normal.z;
    }
    EightLitColors lit;
    evaluateLightingEightWide(data.prepared, data.material[backFace ? 1 : 0], lanes, &lit);
    for (int k = 0; k < count; ++k) {
        for (int c = 0; c < 4; ++c) {
            primary[k][c] = clamp01(lit.primary[c][k]);
            secondary[k][c] = clamp01(lit.secondary[c][k]);
        }
    }
}

} // namespace swgl::lighting
