// The accuracy modes GL's hints choose (src/context/validate.cpp): GL_FASTEST on
// GL_PERSPECTIVE_CORRECTION_HINT interpolates screen-linearly, on GL_PHONG_HINT_WIN lights per vertex,
// on GL_FOG_HINT fogs per vertex. Each must give the default's pixels where the two agree in exact
// arithmetic, and differ where they do not. Last, the reference mode of SWGL_ACCURACY.

#include "gl_context_fixture.h"

#include <GL/glext.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <utility>
#include <vector>

namespace swgl::test {
namespace {

constexpr int kSize = 64;

class AccuracyHintsTest : public SquareGlContextTest<kSize> {
  protected:
    // The image `draw` gives with `hint` at GL_DONT_CARE and at GL_FASTEST.
    template <class Draw>
    std::pair<std::vector<uint8_t>, std::vector<uint8_t>> drawBothWays(GLenum hint, Draw draw) {
        glHint(hint, GL_DONT_CARE);
        draw();
        const std::vector<uint8_t> usual = readImage();
        glHint(hint, GL_FASTEST);
        draw();
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        return {usual, readImage()};
    }
};

void clearAll() {
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

// A quad from red to blue, seen square on (orthographic) or receding in perspective.
void drawGradientQuad(bool perspective) {
    clearAll();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (perspective)
        glFrustum(-1, 1, -1, 1, 1, 10);
    else
        glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const float nearZ = perspective ? -1.2f : 0.0f, farZ = perspective ? -8.0f : 0.0f;
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex3f(-1, -1, nearZ);
    glVertex3f(1, -1, nearZ);
    glColor3f(0, 0, 1);
    glVertex3f(1, 1, farZ);
    glVertex3f(-1, 1, farZ);
    glEnd();
}

TEST_F(AccuracyHintsTest, FastestPerspectiveIsLinearInScreenSpace) {
    const auto [orthoUsual, orthoFastest] =
        drawBothWays(GL_PERSPECTIVE_CORRECTION_HINT, [] { drawGradientQuad(false); });
    EXPECT_EQ(orthoUsual, orthoFastest); // w = 1: the same arithmetic
    const auto [usual, fastest] =
        drawBothWays(GL_PERSPECTIVE_CORRECTION_HINT, [] { drawGradientQuad(true); });
    EXPECT_NE(usual, fastest);
    // Halfway up the quad's image, linear interpolation is halfway between red and blue, where the
    // perspective-correct colour is still mostly red (the far half is squeezed into few rows).
    int lowest = kSize, highest = -1;
    for (int y = 0; y < kSize; ++y)
        if (fastest[(size_t(y) * kSize + kSize / 2) * 4 + 3] != 0) lowest = std::min(lowest, y), highest = y;
    ASSERT_LT(lowest, highest);
    const size_t middle = (size_t((lowest + highest) / 2) * kSize + kSize / 2) * 4;
    EXPECT_NEAR(fastest[middle + 0], 128, 6);
    EXPECT_NEAR(fastest[middle + 2], 128, 6);
    EXPECT_GT(usual[middle + 0], 160);
}

void drawLitQuad() {
    clearAll();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const float position[4] = {0, 0, -1.5f, 1}, white[4] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, position); // close to the quad: a small highlight
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 60);
    glNormal3f(0, 0, 1);
    glBegin(GL_QUADS);
    glVertex3f(-2, -2, -2);
    glVertex3f(2, -2, -2);
    glVertex3f(2, 2, -2);
    glVertex3f(-2, 2, -2);
    glEnd();
}

TEST_F(AccuracyHintsTest, FastestPhongIsGouraud) {
    glShadeModel(GL_SMOOTH);
    drawLitQuad();
    const std::vector<uint8_t> gouraud = readImage();
    glShadeModel(GL_PHONG_WIN);
    const auto [phong, fastest] = drawBothWays(GL_PHONG_HINT_WIN, drawLitQuad);
    EXPECT_EQ(fastest, gouraud);
    EXPECT_NE(phong, gouraud); // the highlight between the vertices exists only per pixel
}

// A quad with GL_EXP2 fog, at one depth or receding (orthographic: w = 1, so interpolating a constant
// distance is exact).
void drawFoggedQuad(bool receding) {
    clearAll();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4, 4, -4, 4, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.2f);
    const float fogColor[4] = {0, 1, 0, 1};
    glFogfv(GL_FOG_COLOR, fogColor);
    const float nearZ = receding ? -1.5f : -4.0f, farZ = receding ? -15.0f : -4.0f;
    glColor3f(0.8f, 0.2f, 0.6f);
    glBegin(GL_QUADS);
    glVertex3f(-4, -4, nearZ);
    glVertex3f(4, -4, nearZ);
    glVertex3f(4, 4, farZ);
    glVertex3f(-4, 4, farZ);
    glEnd();
}

TEST_F(AccuracyHintsTest, FastestFogIsPerVertex) {
    const auto [flatUsual, flatFastest] = drawBothWays(GL_FOG_HINT, [] { drawFoggedQuad(false); });
    EXPECT_EQ(flatUsual, flatFastest); // one depth: one fog factor either way
    const auto [usual, fastest] = drawBothWays(GL_FOG_HINT, [] { drawFoggedQuad(true); });
    EXPECT_NE(usual, fastest); // exp2 is not linear between the vertices
}

} // namespace
} // namespace swgl::test

// SWGL_ACCURACY=reference (read when the context is made) applies modelview and projection in double.
// Points at object x = 10^7 + k seen through a translation by -10^7 and a projection whose scale is not a
// power of two: exactly, point k lands at window x = k + 0.5, the middle of pixel column k. The float
// product matrix rounds its entries near 10^7 / 30 and its sums near 3 * 10^5, half a pixel or more;
// the reference rounds only the final position, so every point lights its own column.
std::vector<int> columnsLitByFarPoints(const char* accuracy) {
    if (accuracy) setenv("SWGL_ACCURACY", accuracy, 1);
    constexpr int kColumns = 60;
    std::vector<uint8_t> pixels(kColumns * 4 * 4);
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(context, pixels.data(), GL_UNSIGNED_BYTE, kColumns, 4));
    unsetenv("SWGL_ACCURACY");
    glMatrixMode(GL_PROJECTION);
    glOrtho(-0.5, kColumns - 0.5, 0, 4, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(-1.0e7f, 0, 0);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    std::vector<int> litColumns;
    for (int k = 0; k < kColumns; ++k) {
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_POINTS);
        glVertex2f(1.0e7f + float(k), 2.5f);
        glEnd();
        std::vector<uint8_t> row(kColumns * 4);
        glReadPixels(0, 2, kColumns, 1, GL_RGBA, GL_UNSIGNED_BYTE, row.data());
        int lit = -1;
        for (int x = 0; x < kColumns; ++x)
            if (row[x * 4] != 0) lit = x;
        litColumns.push_back(lit);
    }
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context);
    return litColumns;
}

TEST(ReferenceAccuracy, FarPointsLandOnTheirExactPixelsOnlyInTheReferenceMode) {
    const std::vector<int> reference = columnsLitByFarPoints("reference");
    const std::vector<int> usual = columnsLitByFarPoints(nullptr);
    int usualMisplaced = 0;
    for (int k = 0; k < int(reference.size()); ++k) {
        EXPECT_EQ(reference[k], k) << "point " << k;
        usualMisplaced += usual[k] != k;
    }
    std::printf("[far points] the float path misplaces %d of %zu\n", usualMisplaced, usual.size());
    EXPECT_GT(usualMisplaced, 0); // the float path's error is what the reference mode removes
}
