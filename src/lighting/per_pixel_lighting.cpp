#include "lighting/per_pixel_lighting.h"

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

} // namespace

void lightFragment(const void* lighting, const raster::FragmentInput& input, float primary[4],
                   float secondary[4]) {
    const auto& data = *static_cast<const PerPixelLighting*>(lighting);
    const float* varyings = input.varyings;
    const bool backFace = varyings[data.backFaceVarying] > 0.5f;
    // Interpolated normals are shorter than unit length between vertices: renormalize per pixel.
    Vec3 normal = normalize(varyingVec3(varyings, data.eyeNormalVarying));
    if (backFace) normal = normal * -1.0f;
    const Vec3 eyePos = varyingVec3(varyings, data.eyePositionVarying);
    const Vec4 vertexColor{varyings[data.colorVarying], varyings[data.colorVarying + 1],
                           varyings[data.colorVarying + 2], varyings[data.colorVarying + 3]};
    const Material material =
        effectiveMaterial(data.prepared, data.material[backFace ? 1 : 0], backFace, vertexColor);
    const LitColor lit = evaluateLighting(data.prepared, material, eyePos, normal);
    const Vec4 outPrimary = lit.primary, outSecondary = lit.secondary;
    for (int c = 0; c < 4; ++c) {
        primary[c] = clamp01(outPrimary[c]);
        secondary[c] = clamp01(outSecondary[c]);
    }
}

} // namespace swgl::lighting
