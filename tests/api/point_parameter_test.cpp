// GL 1.4 point parameters through the exported API (GL 1.5 section 3.3): defaults, errors, the
// integer and ARB/EXT forms, glGet, display lists, glPushAttrib(GL_POINT_BIT), the extension names
// and the sizes drawn. Every expectation was measured on Mesa 22's OSMesa (llvmpipe); this file also
// builds and passes against Mesa's libOSMesa.so.8.

#include "gl_context_fixture.h"

#include <GL/glext.h>

#include <array>
#include <cstring>

namespace {

using swgl::test::GlContextTest;

class PointParameterTest : public GlContextTest {
  protected:
    float value(GLenum pname) {
        float v = -9;
        glGetFloatv(pname, &v);
        return v;
    }
    std::array<float, 3> attenuation() {
        std::array<float, 3> v{-9, -9, -9};
        glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, v.data());
        return v;
    }
    // Pixels lit by one white point at eye z in a frustum from 1 to 100.
    int litPixels(float eyeZ) {
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1, 1, -1, 1, 1, 100);
        glBegin(GL_POINTS);
        glColor3f(1, 1, 1);
        glVertex3f(0.0f, 0.0f, eyeZ);
        glEnd();
        std::array<uint8_t, kWidth * kHeight * 4> pixels{};
        glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        int lit = 0;
        for (int i = 0; i < kWidth * kHeight; ++i)
            lit += pixels[i * 4] != 0;
        return lit;
    }
};

TEST_F(PointParameterTest, DefaultsAsMesaReportsThem) {
    EXPECT_EQ(value(GL_POINT_SIZE_MIN), 0.0f);
    EXPECT_EQ(value(GL_POINT_SIZE_MAX), 255.0f);
    EXPECT_EQ(value(GL_POINT_FADE_THRESHOLD_SIZE), 1.0f);
    EXPECT_EQ(attenuation(), (std::array<float, 3>{1, 0, 0}));
    const char* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    EXPECT_NE(std::strstr(extensions, "GL_ARB_point_parameters "), nullptr);
    EXPECT_NE(std::strstr(extensions, "GL_EXT_point_parameters "), nullptr);
}

TEST_F(PointParameterTest, ErrorsAndTheFormsThatSetThem) {
    glPointParameterf(GL_POINT_SIZE_MIN, -1.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, -0.5f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glPointParameterf(GL_POINT_SIZE, 1.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glBegin(GL_POINTS);
    glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(value(GL_POINT_SIZE_MIN), 0.0f);
    glPointParameteri(GL_POINT_SIZE_MAX, 7);
    EXPECT_EQ(value(GL_POINT_SIZE_MAX), 7.0f);
    glPointParameterfARB(GL_POINT_SIZE_MIN, 300.0f); // above the maximum and the range: kept as given
    EXPECT_EQ(value(GL_POINT_SIZE_MIN), 300.0f);
    const GLint fade[1] = {3};
    glPointParameteriv(GL_POINT_FADE_THRESHOLD_SIZE, fade);
    EXPECT_EQ(value(GL_POINT_FADE_THRESHOLD_SIZE), 3.0f);
    const float negative[3] = {-1.0f, 0.5f, 0.25f}; // coefficients may be negative
    glPointParameterfvEXT(GL_POINT_DISTANCE_ATTENUATION, negative);
    EXPECT_EQ(attenuation(), (std::array<float, 3>{-1.0f, 0.5f, 0.25f}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(PointParameterTest, ListsAndAttribStackKeepThem) {
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glPointParameterf(GL_POINT_SIZE_MAX, 9.0f);
    glEndList();
    EXPECT_EQ(value(GL_POINT_SIZE_MAX), 255.0f);
    glCallList(list);
    EXPECT_EQ(value(GL_POINT_SIZE_MAX), 9.0f);
    glPushAttrib(GL_POINT_BIT);
    const float coefficients[3] = {0, 1, 0};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, coefficients);
    glPointParameterf(GL_POINT_SIZE_MAX, 20.0f);
    glPopAttrib();
    EXPECT_EQ(value(GL_POINT_SIZE_MAX), 9.0f);
    EXPECT_EQ(attenuation(), (std::array<float, 3>{1, 0, 0}));
    glDeleteLists(list, 1);
}

// size / sqrt(a + b |z| + c z^2): 6 / sqrt(0.1 * 4 + 0.01 * 16) = 8.02 at z = -4, 6 / sqrt(2) =
// 4.24 at z = -10 (a 4-pixel square); the min and max clamp with or without attenuation.
TEST_F(PointParameterTest, SizesFollowDistanceAndLimits) {
    glPointSize(6.0f);
    EXPECT_EQ(litPixels(-4.0f), 36); // no attenuation yet
    const float coefficients[3] = {0.0f, 0.1f, 0.01f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, coefficients);
    EXPECT_EQ(litPixels(-4.0f), 64);
    EXPECT_EQ(litPixels(-10.0f), 16);
    glPointParameterf(GL_POINT_SIZE_MAX, 7.0f);
    EXPECT_EQ(litPixels(-4.0f), 49);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 12.0f); // llvmpipe does not fade
    EXPECT_EQ(litPixels(-4.0f), 49);
    const float none[3] = {1, 0, 0};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, none);
    glPointParameterf(GL_POINT_SIZE_MIN, 3.0f);
    glPointSize(1.0f);
    EXPECT_EQ(litPixels(-4.0f), 9);
}

} // namespace
