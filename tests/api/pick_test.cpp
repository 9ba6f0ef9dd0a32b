// Picking as GLU programs do it (GL 1.5 section 5.2): gluPickMatrix narrows the projection to a few
// pixels around the cursor, glRenderMode(GL_SELECT) collects hit records of the named objects drawn
// there. The records (names, and min and max window depth scaled to 2^32 as Mesa scales them) were
// read from Mesa 22's OSMesa (llvmpipe) running this same source.
#include "gl_context_fixture.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <vector>

namespace {

// A current 64x64 RGBA context per test (gl_context_fixture.h).
constexpr int kSize = 64;
using PickTest = swgl::test::SquareGlContextTest<kSize>;

void square(float x, float y, float z, float half) {
    glBegin(GL_QUADS);
    glVertex3f(x - half, y - half, z);
    glVertex3f(x + half, y - half, z);
    glVertex3f(x + half, y + half, z);
    glVertex3f(x - half, y + half, z);
    glEnd();
}

// Names 1-3 side by side and in depth; 4, a line, is drawn with 2 still on the stack.
void drawScene() {
    glLoadName(1);
    square(-1, 0, 0, 0.5f);
    glLoadName(2);
    square(0, 0, -2, 1.5f);
    glPushName(4);
    glBegin(GL_LINES);
    glVertex3f(-2, -2, -1);
    glVertex3f(2, 2, 1);
    glEnd();
    glPopName();
    glLoadName(3);
    glBegin(GL_TRIANGLES);
    glVertex3f(0.2f, 0.2f, 1);
    glVertex3f(1.2f, 0.4f, 1.5f);
    glVertex3f(0.4f, 1.2f, 0.5f);
    glEnd();
}

// The hit records of a 5x5 pixel pick at window (x, y), y up as gluPickMatrix takes it.
std::vector<GLuint> pick(double x, double y) {
    GLuint buffer[64] = {};
    glSelectBuffer(64, buffer);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPickMatrix(x, y, 5, 5, viewport);
    gluPerspective(45, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
    drawScene();
    const GLint hits = glRenderMode(GL_RENDER);
    std::vector<GLuint> records;
    for (GLint hit = 0, at = 0; hit < hits; ++hit) {
        const GLuint names = buffer[at];
        records.insert(records.end(), buffer + at, buffer + at + 3 + names);
        at += 3 + int(names);
    }
    return records;
}

TEST_F(PickTest, CentreHitsTheBackSquareAndTheLineThroughIt) {
    EXPECT_EQ(pick(32, 32),
              (std::vector<GLuint>{1, 3875158528, 3875158528, 2, 2, 3602184192, 3631444736, 2, 4}));
}

TEST_F(PickTest, LeftHitsTheFrontSquare) {
    EXPECT_EQ(pick(20, 32),
              (std::vector<GLuint>{1, 3616814592, 3616814592, 1, 1, 3875158528, 3875158528, 2}));
}

TEST_F(PickTest, UpperRightHitsTheTriangleOverTheSquare) {
    EXPECT_EQ(pick(40, 40), (std::vector<GLuint>{1, 3875158528, 3875158528, 2, 2, 3555367424, 3584627968, 2,
                                                 4, 1, 3345044224, 3436483072, 3}));
}

TEST_F(PickTest, CornerHitsNothing) {
    EXPECT_EQ(pick(62, 2), (std::vector<GLuint>{}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

} // namespace
