// A freeglut program (libglut is linked with BIND_NOW: every glX*/gl* it imports must be exported by
// our libGL.so.1, set by CTest's LD_LIBRARY_PATH). It also makes its context current from an atexit
// handler, which our GLX must survive.

// gtest before any X header: Xlib #defines None and Bool, names gtest uses.
#include <gtest/gtest.h>

#include "xvfb_server.h"

#include <GL/freeglut.h>

#include <cstdlib>
#include <string>

namespace {

bool drawn = false;

void display() {
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(0, 0, 1);
    glutSolidCube(1.0);
    glutSwapBuffers();
    drawn = true;
}

TEST(GlutSmoke, WindowDrawsThroughSwgl) {
    swgl::test::XvfbServer server;
    ASSERT_TRUE(server.running());
    setenv("DISPLAY", server.display().c_str(), 1);
    int argc = 1;
    char name[] = "glut_smoke";
    char* argv[] = {name, nullptr};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(64, 64);
    glutCreateWindow("glut_smoke");
    glutDisplayFunc(display);
    for (int i = 0; i < 200 && !drawn; ++i)
        glutMainLoopEvent();
    ASSERT_TRUE(drawn);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(glGetString(GL_VENDOR))), "swgl");
    unsigned char centre[4] = {}, corner[4] = {};
    glReadBuffer(GL_BACK);
    glReadPixels(32, 32, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, centre);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, corner);
    EXPECT_EQ(corner[0], 255);
    EXPECT_EQ(centre[2], 255); // the cube (unlit, blue) covers the middle
    EXPECT_EQ(centre[0], 0);
    glutExit(); // while our Xvfb still runs (freeglut would otherwise close its display at exit)
}

} // namespace
