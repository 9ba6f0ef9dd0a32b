#pragma once
// Per-pixel lighting for GL_WIN_phong_shading: the vertex stage interpolates the eye-space position and
// normal, and every fragment evaluates the same lighting equation as the vertex path
// (lighting_model.h), with the normal renormalized.

#include "lighting/lighting_model.h"
#include "raster/fragment_shading.h"

namespace swgl::lighting {

// Everything the fragment function reads; lives in the geometry PipelineState during a draw.
struct PerPixelLighting {
    PreparedLighting prepared;
    // The reference accuracy mode (SWGL_ACCURACY=reference): the same lighting in double.
    bool reference = false;
    ReferenceLighting referencePrepared;
    Material material[2];       // front, back
    int colorVarying = 0;       // the vertex colour, for colour material
    int eyePositionVarying = 0; // xyz
    int eyeNormalVarying = 0;   // xyz
    int backFaceVarying = 0;    // 1 on back-facing primitives with two-sided lighting
};

// A raster::PerPixelLightingFn; `lighting` points to a PerPixelLighting.
void lightFragment(const void* lighting, const raster::FragmentInput& input, float primary[4],
                   float secondary[4]);
// A raster::PerPixelLightingBatchFn: lightFragment for several fragments, eight at a time where
// hasLightingLanes says so.
void lightFragments(const void* lighting, const raster::FragmentInput* input, int count, float (*primary)[4],
                    float (*secondary)[4]);

// Whether lightFragmentLanes serves this state: evaluateLightingEightWide covers it (one-sided, so
// every fragment takes the front material and its normal as interpolated), and not the reference mode.
bool hasLightingLanes(const PerPixelLighting& lighting);
// A raster::PerPixelLightingLanesFn, where hasLightingLanes: lightFragment's colours, eight lanes at once.
void lightFragmentLanes(const void* lighting, const raster::LitLanesInput& input,
                        raster::LitLanesOutput* output);

} // namespace swgl::lighting
