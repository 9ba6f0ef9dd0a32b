// Per-pixel lighting (GL_PHONG_WIN) and Gouraud shading of a tessellated sphere, rendered through
// libswgl, against the true sphere lit per pixel in double. Phong's remaining error is the tessellation
// (flat facets carry the interpolated position, the interpolated normal only approximates the sphere's)
// plus 8-bit rounding; Gouraud adds the error of interpolating colours, which misses highlights.

#include "reference/lit_sphere.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace swgl::reference {
namespace {

void print(const char* name, const ImageError& all, const ImageError& interior) {
    std::printf("[%s] all %d px: max %.2f mean %.3f | interior %d px: max %.2f mean %.3f (8-bit steps)\n",
                name, all.pixels, all.maxError, all.meanError, interior.pixels, interior.maxError,
                interior.meanError);
}

struct ModeErrors {
    ImageError all, interior;
};

ModeErrors measure(const SphereScene& scene, ShadeMode mode, const ReferenceImage& reference,
                   const char* name) {
    const std::vector<uint8_t> image = renderSphere(scene, mode);
    ModeErrors errors{imageError(image, reference, false), imageError(image, reference, true)};
    print(name, errors.all, errors.interior);
    return errors;
}

TEST(SphereImage, PhongConvergesToThePerPixelReference) {
    // 96 x 64 facets: a facet lies within r (1 - cos(1.9 deg)) = 0.05% of the sphere and its normals
    // within ~1 degree, so what remains is the 8-bit rounding (0.5 step) plus well under a step of
    // tessellation. (At 24 x 16 the same scene measures max 10, mean 0.7: the error falls about 9x for 4x
    // finer facets, the quadratic rate of a tessellation error, so it is not the lighting.)
    SphereScene scene = defaultSphereScene();
    scene.slices = 96;
    scene.stacks = 64;
    const ReferenceImage reference = referenceSphere(scene);
    const ModeErrors phong = measure(scene, ShadeMode::Phong, reference, "phong 96x64");
    measure(scene, ShadeMode::Gouraud, reference, "gouraud 96x64");
    ASSERT_GT(phong.interior.pixels, 10000); // the sphere covers the middle of the image
    EXPECT_LT(phong.interior.maxError, 1.5);
    EXPECT_LT(phong.interior.meanError, 0.4);
}

TEST(SphereImage, PhongClosesGouraudsGapOnACoarseSphere) {
    // 24 x 16 facets: the shininess-40 highlight falls between vertices, which Gouraud interpolates
    // away; per-pixel lighting keeps it.
    const SphereScene scene = defaultSphereScene();
    const ReferenceImage reference = referenceSphere(scene);
    const ModeErrors phong = measure(scene, ShadeMode::Phong, reference, "phong 24x16");
    const ModeErrors gouraud = measure(scene, ShadeMode::Gouraud, reference, "gouraud 24x16");
    measure(scene, ShadeMode::Flat, reference, "flat 24x16");
    EXPECT_LT(phong.interior.meanError * 4, gouraud.interior.meanError);
    EXPECT_LT(phong.interior.maxError * 4, gouraud.interior.maxError);
}

} // namespace
} // namespace swgl::reference
