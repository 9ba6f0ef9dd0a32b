#pragma once
// A lit sphere in eye space, rendered through libswgl's OSMesa API (flat, Gouraud or GL_PHONG_WIN) and
// evaluated per pixel in double by ray-casting the true sphere through each pixel centre and lighting
// the hit point with the reference (lighting_reference.h). Shared by the image test and the
// bench/lighting_accuracy program.

#include "reference/lighting_reference.h"

#include <cstdint>
#include <vector>

namespace swgl::reference {

enum class ShadeMode { Flat, Gouraud, Phong };

struct SphereScene {
    int width = 160, height = 160;
    double frustumHalfSize = 0.3, zNear = 1, zFar = 20; // glFrustum(-h, h, -h, h, near, far)
    DVec3 centre{0, 0, -5};
    double radius = 1.3;
    int slices = 24, stacks = 16; // the tessellation drawn through GL
    LightingScene lighting;       // lights in eye space (set under an identity modelview)
};

// A positional white key light with a tight highlight (shininess 40) and a dim directional fill.
SphereScene defaultSphereScene();

// RGBA8 rows bottom-up (glReadPixels order); background (0, 0, 0, 0), the sphere's alpha 255.
std::vector<uint8_t> renderSphere(const SphereScene& scene, ShadeMode mode);

struct ReferenceImage {
    std::vector<double> rgb;     // clamped to [0, 1], 3 per pixel, bottom-up
    std::vector<uint8_t> region; // 0: misses the sphere, 1: near the silhouette, 2: interior
};
// Interior: the surface faces the viewer within 60 degrees (n . -ray >= 0.5), away from where the
// tessellated silhouette and the true one differ.
ReferenceImage referenceSphere(const SphereScene& scene);

struct ImageError {
    double maxError = 0, meanError = 0; // |rendered - reference| per channel, in 8-bit steps (1/255)
    int pixels = 0;
};
// Over pixels both covered by the rendering and hitting the sphere (interiorOnly: region 2 only).
ImageError imageError(const std::vector<uint8_t>& rgba, const ReferenceImage& reference, bool interiorOnly);

} // namespace swgl::reference
