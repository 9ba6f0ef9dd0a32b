#pragma once
// Per-fragment colour computation between rasterization and the fragment operations: per-pixel
// lighting (GL_WIN_phong_shading), texturing (GL 1.5 section 3.8), colour sum (3.9) and fog (3.10),
// in that order. The rasterizers call shadeFragment() for every covered pixel when
// RasterState::shading.enabled is set; it overwrites the colour varying with the shaded colour.
// Knows no Context: everything it needs is in FragmentShading, prepared by validate().

#include "raster/texture.h"

#include <cstdint>

namespace swgl::raster {

// What a per-pixel lighting function reads: the pixel and its interpolated varyings.
struct FragmentInput {
    int x = 0, y = 0;
    const float* varyings = nullptr;
    // Set by the triangle rasterizer where the texture needs them (TextureView::needsLod).
    const TexCoordDerivatives* texDerivatives = nullptr;
};

// Computes the lit primary and secondary colours of one fragment (src/lighting provides it).
using PerPixelLightingFn = void (*)(const void* lighting, const FragmentInput& input, float primary[4],
                                    float secondary[4]);

// The same for `count` (at most kFragmentBatch) fragments of one primitive at once: primary[k] and
// secondary[k] get exactly what the single-fragment function gives input[k].
constexpr int kFragmentBatch = 8;
using PerPixelLightingBatchFn = void (*)(const void* lighting, const FragmentInput* input, int count,
                                         float (*primary)[4], float (*secondary)[4]);

// Per-pixel lighting of kFragmentBatch fragments at once, where the lighting reads nothing but their
// eye-space positions and normals (FragmentShading::lightLanes): those, interpolated (the normals not
// yet renormalized), one array per coordinate.
struct LitLanesInput {
    float eyeX[kFragmentBatch], eyeY[kFragmentBatch], eyeZ[kFragmentBatch];
    float normalX[kFragmentBatch], normalY[kFragmentBatch], normalZ[kFragmentBatch];
};

// primary[c][lane] and secondary[c][lane]: what PerPixelLightingFn gives that lane's fragment.
struct LitLanesOutput {
    float primary[4][kFragmentBatch], secondary[4][kFragmentBatch];
};

using PerPixelLightingLanesFn = void (*)(const void* lighting, const LitLanesInput& input,
                                         LitLanesOutput* output);

enum class FogMode : uint8_t { Linear, Exp, Exp2 };

struct FogParams {
    bool enabled = false;
    FogMode mode = FogMode::Exp;
    float density = 1, start = 0, end = 1;
    float color[4] = {0, 0, 0, 0};
};

// GL 1.5 section 3.10, equations 3.24-3.26, clamped to [0, 1] (NaN: 1). z is the eye distance.
float fogFactor(const FogParams& fog, float z);

struct FragmentShading {
    bool enabled = false;        // false: the interpolated colour goes to the fragment operations unchanged
    int primaryVarying = 0;      // RGBA
    int secondaryVarying = -1;   // RGB specular colour added after texturing; -1: none (single colour)
    int fogDistanceVarying = -1; // eye-space distance the fog factor is computed from
    int texCoordVarying = -1;    // STRQ of texture unit 0

    // Per-pixel lighting replaces the interpolated primary/secondary colours when set.
    PerPixelLightingFn lightFragment = nullptr;
    PerPixelLightingBatchFn lightFragments = nullptr; // set with lightFragment
    const void* lighting = nullptr;
    // Also set where the lighting is one-sided, without colour material, and runs in lanes: then the
    // eye position and normal varyings (xyz each) are all it reads.
    PerPixelLightingLanesFn lightLanes = nullptr;
    int eyePositionVarying = -1, eyeNormalVarying = -1;

    TextureStage texture; // texture unit 0 (texture.h)
    FogParams fog;
};

// Shades one fragment: writes the final RGBA (before the fragment operations) to rgbaOut.
void shadeFragment(const FragmentShading& shading, const FragmentInput& input, float rgbaOut[4]);

// shadeFragment for a fragment whose per-pixel lighting is done (lightFragments): texturing, colour sum
// and fog on the lit colours.
void shadeLitFragment(const FragmentShading& shading, const FragmentInput& input, const float primary[4],
                      const float secondary[4], float rgbaOut[4]);

} // namespace swgl::raster
