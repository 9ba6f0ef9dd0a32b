#pragma once
// The lighting equation for eight vertices at once (AVX2, structure of arrays): evaluateLighting<float>
// lane by lane, the same float operations in the same order, so the colours are the same bits. The
// vertex stage uses it for runs of vertices that share one material (pipeline.cpp).

#include "lighting/lighting_model.h"

namespace swgl::lighting {

constexpr int kLightingLanes = 8;

// Eye-space positions and normals of eight vertices, as evaluateLighting takes them one at a time.
struct EightVertices {
    float eyeX[kLightingLanes], eyeY[kLightingLanes], eyeZ[kLightingLanes];
    float normalX[kLightingLanes], normalY[kLightingLanes], normalZ[kLightingLanes];
};

// Their lit colours: primary[c][lane] and secondary[c][lane], c = R, G, B, A (unclamped, as
// evaluateLighting returns them).
struct EightLitColors {
    float primary[4][kLightingLanes];
    float secondary[4][kLightingLanes];
};

// Whether evaluateLightingEightWide runs here for this state: the CPU's AVX2 code is on
// (raster::hasEightWidePath(): AVX2, and SWGL_SIMD does not say sse2), and the lighting is
// one-sided, without colour material, with the half-vector highlight (the rest stays one vertex at a
// time).
bool hasEightWideLighting(const PreparedLighting& lighting);

// evaluateLighting(lighting, material, eyePos[lane], eyeNormal[lane]) for the eight lanes. A lane
// whose vectors leave the usual range (a squared length that is not a normal float) is handed to
// evaluateLighting itself; the powers are powerOf's, in lanes (power_kernel.h) but for unusual bases.
void evaluateLightingEightWide(const PreparedLighting& lighting, const Material& material,
                               const EightVertices& vertices, EightLitColors* out);

// Per-pixel lighting of eight fragments: `interpolated` holds their eye positions and normals as
// interpolated; each normal is renormalized as normalize() does (a zero normal stays as it is), the
// lanes are lit as evaluateLightingEightWide lights them, and the colours clamped to [0, 1] (NaN: 0).
void lightPixelsEightWide(const PreparedLighting& lighting, const Material& material,
                          const EightVertices& interpolated, EightLitColors* out);

} // namespace swgl::lighting
