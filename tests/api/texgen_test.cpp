// Texture coordinate generation through the exported API (GL 1.5 section 2.11.4): defaults, errors
// leaving state unchanged, the eye plane's transformation, queries, display lists, glPushAttrib, the
// raster position, and generated coordinates selecting texels. Expected values measured on Mesa 22.
#include "gl_context_fixture.h"

#include <GL/glext.h>

#include <array>

namespace {

using swgl::test::GlContextTest;

using Plane = std::array<GLfloat, 4>;

Plane texGenPlane(GLenum coord, GLenum pname) {
    Plane plane{};
    glGetTexGenfv(coord, pname, plane.data());
    return plane;
}

GLint texGenMode(GLenum coord) {
    GLint mode = 0;
    glGetTexGeniv(coord, GL_TEXTURE_GEN_MODE, &mode);
    return mode;
}

std::array<GLfloat, 4> rasterTexCoord() {
    std::array<GLfloat, 4> coords{};
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, coords.data());
    return coords;
}

void expectNear(const std::array<GLfloat, 4>& actual, const std::array<GLfloat, 4>& expected) {
    for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(actual[i], expected[i], 1e-5f) << "component " << i;
}

class TexGenTest : public GlContextTest {};

TEST_F(TexGenTest, DefaultsAreEyeLinearWithPlanesForSAndT) {
    for (GLenum coord : {GL_S, GL_T, GL_R, GL_Q}) {
        EXPECT_EQ(texGenMode(coord), GL_EYE_LINEAR);
        EXPECT_FALSE(glIsEnabled(GL_TEXTURE_GEN_S + (coord - GL_S)));
    }
    EXPECT_EQ(texGenPlane(GL_S, GL_OBJECT_PLANE), (Plane{1, 0, 0, 0}));
    EXPECT_EQ(texGenPlane(GL_S, GL_EYE_PLANE), (Plane{1, 0, 0, 0}));
    EXPECT_EQ(texGenPlane(GL_T, GL_OBJECT_PLANE), (Plane{0, 1, 0, 0}));
    EXPECT_EQ(texGenPlane(GL_R, GL_EYE_PLANE), (Plane{0, 0, 0, 0}));
    EXPECT_EQ(texGenPlane(GL_Q, GL_OBJECT_PLANE), (Plane{0, 0, 0, 0}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(TexGenTest, ModesAllowedPerCoordinateAsInMesa) {
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(texGenMode(GL_S), GL_SPHERE_MAP);
    EXPECT_EQ(texGenMode(GL_T), GL_NORMAL_MAP);
    EXPECT_EQ(texGenMode(GL_R), GL_REFLECTION_MAP);
    EXPECT_EQ(texGenMode(GL_Q), GL_OBJECT_LINEAR);
    // Sphere maps for S and T only, the cube-map modes not for Q.
    const std::array<std::pair<GLenum, GLint>, 4> rejected = {
        {{GL_R, GL_SPHERE_MAP}, {GL_Q, GL_SPHERE_MAP}, {GL_Q, GL_REFLECTION_MAP}, {GL_Q, GL_NORMAL_MAP}}};
    for (const auto& [coord, mode] : rejected) {
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, mode);
        EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM)) << coord << " " << mode;
    }
    EXPECT_EQ(texGenMode(GL_R), GL_REFLECTION_MAP);
    EXPECT_EQ(texGenMode(GL_Q), GL_OBJECT_LINEAR);
}

TEST_F(TexGenTest, BadArgumentsRaiseErrorsAndChangeNothing) {
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_LINEAR);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexGeni(GL_TEXTURE_2D, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexGeni(GL_S, GL_TEXTURE_2D, GL_OBJECT_LINEAR);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    const GLfloat plane[4] = {5, 6, 7, 8};
    glTexGenfv(GL_S, GL_TEXTURE_2D, plane);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(texGenMode(GL_T), GL_EYE_LINEAR);
    EXPECT_EQ(texGenMode(GL_S), GL_EYE_LINEAR);
    EXPECT_EQ(texGenPlane(GL_S, GL_OBJECT_PLANE), (Plane{1, 0, 0, 0}));

    GLint value = 1234;
    glGetTexGeniv(GL_TEXTURE_2D, GL_TEXTURE_GEN_MODE, &value);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glGetTexGeniv(GL_S, GL_TEXTURE_2D, &value);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(value, 1234);

    glBegin(GL_POINTS);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(texGenMode(GL_S), GL_EYE_LINEAR);
}

TEST_F(TexGenTest, ScalarFormsSetModesAndPlanesLikeMesa) {
    glTexGenf(GL_S, GL_TEXTURE_GEN_MODE, 9217.5f); // truncated to GL_OBJECT_LINEAR (0x2401)
    glTexGend(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGenf(GL_R, GL_OBJECT_PLANE, 2.0f); // Mesa takes (2, 0, 0, 0), no error
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(texGenMode(GL_S), GL_OBJECT_LINEAR);
    EXPECT_EQ(texGenMode(GL_T), GL_SPHERE_MAP);
    EXPECT_EQ(texGenPlane(GL_R, GL_OBJECT_PLANE), (Plane{2, 0, 0, 0}));
}

TEST_F(TexGenTest, QueriesConvertPlanes) {
    const GLfloat plane[4] = {1.6f, -1.6f, 2.5f, -0.4f};
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
    GLint ints[4] = {};
    glGetTexGeniv(GL_S, GL_OBJECT_PLANE, ints);
    EXPECT_EQ(ints[0], 1); // truncated toward zero, as Mesa 22
    EXPECT_EQ(ints[1], -1);
    EXPECT_EQ(ints[2], 2);
    EXPECT_EQ(ints[3], 0);
    GLdouble doubles[4] = {};
    glGetTexGendv(GL_S, GL_OBJECT_PLANE, doubles);
    EXPECT_EQ(doubles[0], double(1.6f));
    const GLint intPlane[4] = {3, 4, 5, 6};
    glTexGeniv(GL_Q, GL_EYE_PLANE, intPlane);
    EXPECT_EQ(texGenPlane(GL_Q, GL_EYE_PLANE), (Plane{3, 4, 5, 6}));
    const GLdouble doublePlane[4] = {0.5, 0.25, 0.125, 1};
    glTexGendv(GL_R, GL_OBJECT_PLANE, doublePlane);
    EXPECT_EQ(texGenPlane(GL_R, GL_OBJECT_PLANE), (Plane{0.5f, 0.25f, 0.125f, 1}));
}

TEST_F(TexGenTest, EyePlaneIsTakenThroughTheInverseModelview) {
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1, 2, 3);
    glScalef(2, 2, 2);
    const GLfloat plane[4] = {1.6f, -1.6f, 2.5f, -0.4f};
    glTexGenfv(GL_T, GL_EYE_PLANE, plane);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, plane);
    expectNear(texGenPlane(GL_T, GL_EYE_PLANE), {0.8f, -0.8f, 1.25f, -3.35f}); // Mesa 22's values
    expectNear(texGenPlane(GL_T, GL_OBJECT_PLANE), {1.6f, -1.6f, 2.5f, -0.4f});
}

TEST_F(TexGenTest, EnablesAndPushAttrib) {
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_Q);
    GLboolean enabled = GL_FALSE;
    glGetBooleanv(GL_TEXTURE_GEN_Q, &enabled);
    EXPECT_TRUE(enabled);
    EXPECT_FALSE(glIsEnabled(GL_TEXTURE_GEN_T));

    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_R);
    glPopAttrib();
    EXPECT_TRUE(glIsEnabled(GL_TEXTURE_GEN_S));
    EXPECT_FALSE(glIsEnabled(GL_TEXTURE_GEN_R));

    glPushAttrib(GL_TEXTURE_BIT);
    glDisable(GL_TEXTURE_GEN_Q);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    const GLfloat plane[4] = {9, 9, 9, 9};
    glTexGenfv(GL_T, GL_EYE_PLANE, plane);
    glPopAttrib();
    EXPECT_TRUE(glIsEnabled(GL_TEXTURE_GEN_Q));
    EXPECT_EQ(texGenMode(GL_S), GL_EYE_LINEAR);
    EXPECT_EQ(texGenPlane(GL_T, GL_EYE_PLANE), (Plane{0, 1, 0, 0}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(TexGenTest, DisplayListsRecordTexGen) {
    const GLfloat plane[4] = {4, 3, 2, 1};
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_R, GL_OBJECT_PLANE, plane);
    glEnable(GL_TEXTURE_GEN_R);
    glEndList();
    EXPECT_EQ(texGenMode(GL_R), GL_EYE_LINEAR);
    EXPECT_FALSE(glIsEnabled(GL_TEXTURE_GEN_R));
    glCallList(list);
    EXPECT_EQ(texGenMode(GL_R), GL_OBJECT_LINEAR);
    EXPECT_EQ(texGenPlane(GL_R, GL_OBJECT_PLANE), (Plane{4, 3, 2, 1}));
    EXPECT_TRUE(glIsEnabled(GL_TEXTURE_GEN_R));
    glDeleteLists(list, 1);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// Mesa 22's raster position feeds the maps the object normal as given (see raster_pos_api.cpp); the
// numbers are Mesa's for this modelview, normal and position.
TEST_F(TexGenTest, RasterPositionGetsGeneratedCoordinates) {
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.1f, 0.2f, -0.5f);
    glRotatef(30, 0, 1, 0);
    glNormal3f(0.3f, 0.4f, 0.8f);
    glTexCoord4f(0.1f, 0.2f, 0.3f, 0.4f);
    for (GLenum cap : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q})
        glEnable(cap);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    const GLfloat qPlane[4] = {0.5f, 0.25f, -1.0f, 2.0f};
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_Q, GL_EYE_PLANE, qPlane);
    glRasterPos3f(0.2f, -0.1f, 0.1f);
    expectNear(rasterTexCoord(), {0.8069731f, 0.7008908f, -0.122611f, 1.975f});

    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_Q, GL_OBJECT_PLANE, qPlane);
    glRasterPos3f(0.2f, -0.1f, 0.1f);
    expectNear(rasterTexCoord(), {0.3f, 0.5188355f, 0.8f, 1.975f});

    // Coordinates not generated keep the current ones; the texture matrix applies afterwards.
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glMatrixMode(GL_TEXTURE);
    glScalef(2, 2, 2);
    glRasterPos3f(0.2f, -0.1f, 0.1f);
    expectNear(rasterTexCoord(), {0.6f, 0.4f, 0.6f, 1.975f});
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// A 2x1 texture, red then green, on a quad whose S comes from x: object-linear S = 0.5 x + 0.5 puts
// red on the left half and green on the right; the eye-linear plane under a mirroring modelview
// swaps them.
TEST_F(TexGenTest, GeneratedCoordinatesSelectTexels) {
    const GLubyte texels[8] = {255, 0, 0, 255, 0, 255, 0, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    const GLfloat sPlane[4] = {0.5f, 0, 0, 0.5f};
    const GLfloat tPlane[4] = {0, 0, 0, 0.5f};
    auto drawQuad = [] {
        glTexCoord2f(0.75f, 0.5f); // would be green everywhere without texgen
        glBegin(GL_QUADS);
        glVertex2f(-1, -1), glVertex2f(1, -1), glVertex2f(1, 1), glVertex2f(-1, 1);
        glEnd();
        glFinish();
    };
    auto pixel = [this](int x, int y) {
        const uint8_t* p = &buffer_[(y * kWidth + x) * 4];
        return std::array<int, 3>{p[0], p[1], p[2]};
    };
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, sPlane);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, tPlane);
    drawQuad();
    EXPECT_EQ(pixel(2, 8), (std::array<int, 3>{255, 0, 0}));
    EXPECT_EQ(pixel(13, 8), (std::array<int, 3>{0, 255, 0}));

    // Eye planes given under the identity; the quad drawn mirrored in x, so eye x = -object x.
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, sPlane);
    glTexGenfv(GL_T, GL_EYE_PLANE, tPlane);
    glMatrixMode(GL_MODELVIEW);
    glScalef(-1, 1, 1);
    drawQuad();
    EXPECT_EQ(pixel(2, 8), (std::array<int, 3>{255, 0, 0}));
    EXPECT_EQ(pixel(13, 8), (std::array<int, 3>{0, 255, 0}));

    // Disabled again: the current coordinate (0.75, green) applies everywhere.
    glDisable(GL_TEXTURE_GEN_S);
    drawQuad();
    EXPECT_EQ(pixel(2, 8), (std::array<int, 3>{0, 255, 0}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

} // namespace
