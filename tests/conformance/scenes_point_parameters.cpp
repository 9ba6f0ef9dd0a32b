// GL 1.4 point parameters (GL 1.5 section 3.3): sizes attenuated by eye distance, clamped to
// GL_POINT_SIZE_MIN/MAX, the fade threshold (which llvmpipe does not apply), through lists and the
// attribute stack. Points in a perspective view at several depths, each its own colour.
#include "scene_helpers.h"

#include <GL/glext.h>

namespace conformance {

namespace {

// A frustum from z = -1 to -100 in eye space and an identity modelview.
void usePerspective() {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.333, 1.333, -1, 1, 1, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

// Rows of points, each row farther away (eye z from -1.4 to about -60), spread to stay apart on screen.
void drawPointRows() {
    glBegin(GL_POINTS);
    float z = -1.4f;
    for (int row = 0; row < 7; ++row, z *= 1.83f) {
        for (int column = 0; column < 5; ++column) {
            // Colours whose 8-bit values are no ties (c * 255 far from n + 0.5).
            glColor3f(0.153f + 0.173f * float(column), 0.212f + 0.118f * float(row),
                      0.871f - 0.094f * float(row));
            const float x = (-0.8f + 0.4f * float(column)) * -z * 1.2f,
                        y = (-0.75f + 0.25f * float(row)) * -z;
            glVertex3f(x + 0.013f * float(row), y, z);
        }
    }
    glEnd();
}

void setAttenuation(float constant, float linear, float quadratic) {
    const float coefficients[3] = {constant, linear, quadratic};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, coefficients);
}

// size / sqrt(a + b d + c d^2): sizes from about 45 pixels near to 2 far.
void pointAttenuationDistances(const Canvas& canvas) {
    clearAll(0.05f, 0.05f, 0.1f);
    usePerspective();
    (void)canvas;
    glPointSize(18.0f);
    setAttenuation(0.0f, 0.1f, 0.01f);
    drawPointRows();
}

// The attenuated sizes clamped to [3.5, 11] (given with the integer and ARB forms), a quadratic-only
// attenuation and a constant term above 1.
void pointAttenuationClamped(const Canvas& canvas) {
    clearAll(0.05f, 0.05f, 0.1f);
    usePerspective();
    (void)canvas;
    glPointSize(25.0f);
    setAttenuation(0.3f, 0.0f, 0.02f);
    glPointParameterfARB(GL_POINT_SIZE_MIN, 3.5f);
    glPointParameteri(GL_POINT_SIZE_MAX, 11);
    drawPointRows();
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 255.0f);
    glPointSize(6.0f);
    setAttenuation(1.7f, 0.0f, 0.0f);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1);
    glVertex3f(0.1f, 0.05f, -1.5f);
    glEnd();
}

// A fade threshold above most sizes, with blending: llvmpipe draws each point at its size and alpha.
void pointFadeThreshold(const Canvas& canvas) {
    clearAll(0.2f, 0.2f, 0.2f);
    usePerspective();
    (void)canvas;
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glPointSize(14.0f);
    setAttenuation(0.0f, 0.2f, 0.0f);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 9.0f);
    drawPointRows();
}

// Without attenuation GL_POINT_SIZE_MIN/MAX still clamp glPointSize (as Mesa does); the parameters
// set in a display list, then pushed and popped with GL_POINT_BIT.
void pointSizeLimitsListAndAttrib(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPointParameterf(GL_POINT_SIZE_MAX, 7.0f);
    glPointParameterf(GL_POINT_SIZE_MIN, 4.0f);
    glEndList();
    glCallList(list);
    const float sizes[4] = {1.0f, 5.0f, 9.0f, 20.0f};
    for (int k = 0; k < 4; ++k) {
        glPointSize(sizes[k]);
        setPaletteColour(k);
        glBegin(GL_POINTS);
        glVertex2f(20.3f + 38.0f * float(k), 90.6f);
        glEnd();
    }
    glPushAttrib(GL_POINT_BIT);
    glPointParameterf(GL_POINT_SIZE_MAX, 30.0f);
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    glPopAttrib();
    for (int k = 0; k < 4; ++k) {
        glPointSize(sizes[k]);
        setPaletteColour(k + 4);
        glBegin(GL_POINTS);
        glVertex2f(20.7f + 38.0f * float(k), 40.2f);
        glEnd();
    }
    glDeleteLists(list, 1);
}

constexpr Scene kScenes[] = {
    {"point_attenuation_distances", pointAttenuationDistances},
    {"point_attenuation_clamped", pointAttenuationClamped},
    {"point_fade_threshold", pointFadeThreshold},
    {"point_size_limits_list_attrib", pointSizeLimitsListAndAttrib},
};

} // namespace

std::span<const Scene> pointParameterScenes() {
    return kScenes;
}

} // namespace conformance
