// glDrawBuffer and glReadBuffer through the exported API on OSMesa (GL 1.5 sections 4.2.1, 4.3.2):
// Mesa 22's OSMesa surface reports single buffering, starts on GL_FRONT, and takes GL_BACK for its one
// buffer (all measured); errors, queries, display lists, push/pop, and GL_NONE masking colour.
#include "gl_context_fixture.h"

#include <GL/glext.h>

namespace {

using swgl::test::GlContextTest;

GLint drawBuffer() {
    GLint value = 0;
    glGetIntegerv(GL_DRAW_BUFFER, &value);
    return value;
}

GLint readBuffer() {
    GLint value = 0;
    glGetIntegerv(GL_READ_BUFFER, &value);
    return value;
}

class ColorBufferSelectTest : public GlContextTest {
  protected:
    const uint8_t* pixel(int x, int y) const { return &buffer_[(y * kWidth + x) * 4]; }
};

TEST_F(ColorBufferSelectTest, OsmesaStartsOnTheFrontOfASingleBufferedSurface) {
    EXPECT_EQ(drawBuffer(), GL_FRONT);
    EXPECT_EQ(readBuffer(), GL_FRONT);
    GLboolean doubleBuffered = GL_TRUE;
    glGetBooleanv(GL_DOUBLEBUFFER, &doubleBuffered);
    EXPECT_FALSE(doubleBuffered);
}

TEST_F(ColorBufferSelectTest, AcceptsTheNamesMesaAccepts) {
    for (GLenum buffer :
         {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_LEFT, GL_NONE, GL_FRONT_LEFT, GL_BACK_LEFT}) {
        glDrawBuffer(buffer);
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << buffer;
        EXPECT_EQ(drawBuffer(), GLint(buffer));
    }
    for (GLenum buffer : {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_NONE, GL_LEFT, GL_BACK_LEFT}) {
        glReadBuffer(buffer);
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << buffer;
        EXPECT_EQ(readBuffer(), GLint(buffer));
    }
}

TEST_F(ColorBufferSelectTest, MissingBuffersAndUnknownNamesChangeNothing) {
    glDrawBuffer(GL_BACK);
    glReadBuffer(GL_BACK);
    for (GLenum buffer : {GL_RIGHT, GL_FRONT_RIGHT, GL_BACK_RIGHT, GL_AUX0, GL_AUX3}) {
        glDrawBuffer(buffer);
        EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION)) << buffer;
        glReadBuffer(buffer);
        EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION)) << buffer;
    }
    glDrawBuffer(GL_TEXTURE_2D);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glReadBuffer(GL_TEXTURE_2D);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glBegin(GL_POINTS);
    glDrawBuffer(GL_FRONT);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(drawBuffer(), GL_BACK);
    EXPECT_EQ(readBuffer(), GL_BACK);
}

TEST_F(ColorBufferSelectTest, PushAttribRestoresTheRightGroup) {
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_BACK);
    glReadBuffer(GL_BACK);
    glPopAttrib();
    EXPECT_EQ(drawBuffer(), GL_FRONT);
    EXPECT_EQ(readBuffer(), GL_BACK); // the read buffer is GL_PIXEL_MODE_BIT state
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glReadBuffer(GL_FRONT);
    glDrawBuffer(GL_BACK);
    glPopAttrib();
    EXPECT_EQ(readBuffer(), GL_BACK);
    EXPECT_EQ(drawBuffer(), GL_BACK);
}

TEST_F(ColorBufferSelectTest, DisplayListsRecordBothCommands) {
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawBuffer(GL_BACK);
    glReadBuffer(GL_BACK);
    glEndList();
    EXPECT_EQ(drawBuffer(), GL_FRONT);
    glCallList(list);
    EXPECT_EQ(drawBuffer(), GL_BACK);
    EXPECT_EQ(readBuffer(), GL_BACK);
    glDeleteLists(list, 1);
}

// Front and back are the one user buffer on OSMesa; GL_NONE writes no colour, clears included.
TEST_F(ColorBufferSelectTest, DrawingGoesToTheUserBufferAndNoneWritesNothing) {
    glDrawBuffer(GL_BACK);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    EXPECT_EQ(pixel(3, 3)[1], 255);
    glDrawBuffer(GL_NONE);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 0, 1);
    glRectf(-1, -1, 1, 1);
    glFinish();
    EXPECT_EQ(pixel(3, 3)[0], 0);
    EXPECT_EQ(pixel(3, 3)[1], 255);
    EXPECT_EQ(pixel(3, 3)[2], 0);
    glDrawBuffer(GL_FRONT_AND_BACK);
    glRectf(-1, -1, 1, 1);
    glFinish();
    EXPECT_EQ(pixel(3, 3)[2], 255);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

} // namespace
