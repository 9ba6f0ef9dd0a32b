// Non-finite lighting inputs through the whole pipeline: whatever reaches a pixel is a valid colour.

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// One lit point at the centre of a 4x4 buffer cleared to grey; returns its RGBA.
std::vector<uint8_t> drawLitPoint(const float* ambient, const float* normal, bool normalizeNormals) {
    std::vector<uint8_t> buffer(4 * 4 * 4);
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, 4, 4);
    glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    if (normalizeNormals) glEnable(GL_NORMALIZE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glBegin(GL_POINTS);
    glNormal3fv(normal);
    glVertex3f(0.1f, 0.1f, 0);
    glEnd();
    std::vector<uint8_t> pixel(4);
    glReadPixels(2, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.data());
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context);
    return pixel;
}

TEST(PipelineFinite, NaNMaterialColourClampsToZero) {
    // A NaN ambient makes the raw lit red NaN (the fast path passes colours through); the pipeline's clamp
    // maps NaN to 0, so the pixel is a defined colour, here red 0 while the diffuse green stays.
    const float ambient[4] = {kNaN, 0.2f, 0.2f, 1};
    const float normal[3] = {0, 0, 1};
    const std::vector<uint8_t> pixel = drawLitPoint(ambient, normal, false);
    EXPECT_EQ(pixel[0], 0);
    EXPECT_GT(pixel[1], 200); // 0.04 + 0.8: the diffuse of the default light 0
}

TEST(PipelineFinite, ZeroNormalWithNormalizeGivesAmbient) {
    // glNormal3f(0, 0, 0) under GL_NORMALIZE stays zero (no NaN): only the ambient sum, 0.2 * 0.2 = 0.04.
    const float ambient[4] = {0.2f, 0.2f, 0.2f, 1};
    const float normal[3] = {0, 0, 0};
    for (bool normalizeNormals : {false, true}) {
        const std::vector<uint8_t> pixel = drawLitPoint(ambient, normal, normalizeNormals);
        EXPECT_NEAR(pixel[0], 0.04 * 255, 1) << "GL_NORMALIZE " << normalizeNormals;
        EXPECT_EQ(pixel[3], 255);
    }
}

} // namespace
