#include "raster/fragment_shading.h"

#include <algorithm>
#include <cmath>

namespace swgl::raster {

float fogFactor(const FogParams& fog, float z) {
    float factor = 1.0f;
    switch (fog.mode) {
    case FogMode::Linear:
        factor = fog.end == fog.start ? 1.0f : (fog.end - z) / (fog.end - fog.start);
        break;
    case FogMode::Exp:
        factor = std::exp(-fog.density * z);
        break;
    case FogMode::Exp2: {
        const float densityTimesZ = fog.density * z;
        factor = std::exp(-densityTimesZ * densityTimesZ);
        break;
    }
    }
    return std::isnan(factor) ? 1.0f : std::clamp(factor, 0.0f, 1.0f);
}

void shadeFragment(const FragmentShading& shading, const FragmentInput& input, float rgbaOut[4]) {
    float primary[4], secondary[4] = {0, 0, 0, 0};
    if (shading.lightFragment) {
        shading.lightFragment(shading.lighting, input, primary, secondary);
    } else {
        std::copy_n(input.varyings + shading.primaryVarying, 4, primary);
        if (shading.secondaryVarying >= 0)
            std::copy_n(input.varyings + shading.secondaryVarying, 3, secondary);
    }
    shadeLitFragment(shading, input, primary, secondary, rgbaOut);
}

void shadeLitFragment(const FragmentShading& shading, const FragmentInput& input, const float primary[4],
                      const float secondary[4], float rgbaOut[4]) {
    const float* varyings = input.varyings;
    std::copy_n(primary, 4, rgbaOut);
    if (shading.texture.enabled && shading.texCoordVarying >= 0) {
        const ProjectedTexCoord coord = projectTexCoord(varyings + shading.texCoordVarying);
        applyTexture(shading.texture, coord.s, coord.t, input.texDerivatives, rgbaOut);
    }
    // Colour sum (3.9): the secondary colour is added to RGB. Mesa leaves the sum unclamped until the
    // colour is written, so fog blends the unclamped sum (measured on a fogged highlight).
    for (int c = 0; c < 3; ++c)
        rgbaOut[c] += secondary[c];
    if (shading.fog.enabled && shading.fogDistanceVarying >= 0) {
        const float factor = fogFactor(shading.fog, varyings[shading.fogDistanceVarying]);
        for (int c = 0; c < 3; ++c)
            rgbaOut[c] = factor * rgbaOut[c] + (1.0f - factor) * shading.fog.color[c];
    }
}

} // namespace swgl::raster
