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
    // Without colour material the rasterizer does not interpolate the vertex colour (nothing reads it).
    const float* color = varyings + data.colorVarying;
    const Vec4 vertexColor =
        data.prepared.colorMaterial ? Vec4{color[0], color[1], color[2], color[3]} : Vec4{0, 0, 0, 0};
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
    // The lanes light front faces (with one-sided lighting no fragment is marked as a back face).
    bool anyBackFace = false;
    for (int k = 0; k < count; ++k)
        anyBackFace = anyBackFace || input[k].varyings[data.backFaceVarying] > 0.5f;
    // Eight lanes (their powers in lanes too) cost about as much as two fragments one at a time.
    constexpr int kFewestForLanes = 2;
    if (count < kFewestForLanes || count > raster::kFragmentBatch || anyBackFace || !hasLightingLanes(data)) {
        for (int k = 0; k < count; ++k)
            lightFragment(lighting, input[k], primary[k], secondary[k]);
        return;
    }
    raster::LitLanesInput lanes;
    for (int lane = 0; lane < raster::kFragmentBatch; ++lane) {
        const float* varyings = input[std::min(lane, count - 1)].varyings;
        lanes.eyeX[lane] = varyings[data.eyePositionVarying];
        lanes.eyeY[lane] = varyings[data.eyePositionVarying + 1];
        lanes.eyeZ[lane] = varyings[data.eyePositionVarying + 2];
        lanes.normalX[lane] = varyings[data.eyeNormalVarying];
        lanes.normalY[lane] = varyings[data.eyeNormalVarying + 1];
        lanes.normalZ[lane] = varyings[data.eyeNormalVarying + 2];
    }
    raster::LitLanesOutput lit;
    lightFragmentLanes(lighting, lanes, &lit);
    for (int k = 0; k < count; ++k) {
        for (int c = 0; c < 4; ++c) {
            primary[k][c] = lit.primary[c][k];
            secondary[k][c] = lit.secondary[c][k];
        }
    }
}

bool hasLightingLanes(const PerPixelLighting& lighting) {
    static_assert(raster::kFragmentBatch == kLightingLanes);
    return !lighting.reference && hasEightWideLighting(lighting.prepared);
}

void lightFragmentLanes(const void* lighting, const raster::LitLanesInput& input,
                        raster::LitLanesOutput* output) {
    const auto& data = *static_cast<const PerPixelLighting*>(lighting);
    EightVertices interpolated;
    std::copy_n(input.eyeX, kLightingLanes, interpolated.eyeX);
    std::copy_n(input.eyeY, kLightingLanes, interpolated.eyeY);
    std::copy_n(input.eyeZ, kLightingLanes, interpolated.eyeZ);
    std::copy_n(input.normalX, kLightingLanes, interpolated.normalX);
    std::copy_n(input.normalY, kLightingLanes, interpolated.normalY);
    std::copy_n(input.normalZ, kLightingLanes, interpolated.normalZ);
    EightLitColors lit;
    lightPixelsEightWide(data.prepared, data.material[0], interpolated, &lit);
    for (int c = 0; c < 4; ++c) {
        std::copy_n(lit.primary[c], kLightingLanes, output->primary[c]);
        std::copy_n(lit.secondary[c], kLightingLanes, output->secondary[c]);
    }
}

} // namespace swgl::lighting
