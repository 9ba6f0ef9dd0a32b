// A GLFW program: GLFW dlopen()s libGL.so.1 at glfwInit, which LD_LIBRARY_PATH=<build>/lib (set by
// CTest) points at ours. GL functions come from glfwGetProcAddress, as a GLFW program's loader gets them.

// gtest before any X header: Xlib #defines None and Bool, names gtest uses.
#include <gtest/gtest.h>

#include "xvfb_server.h"

#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <string>

namespace {

template <typename Function> Function proc(const char* name) {
    return reinterpret_cast<Function>(glfwGetProcAddress(name));
}

TEST(GlfwSmoke, WindowDrawsThroughSwgl) {
    swgl::test::XvfbServer server;
    ASSERT_TRUE(server.running());
    setenv("DISPLAY", server.display().c_str(), 1);
    ASSERT_TRUE(glfwInit());
    glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(64, 64, "glfw_smoke", nullptr, nullptr);
    ASSERT_NE(window, nullptr);
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1); // accepted and ignored

    auto getString = proc<const GLubyte* (*)(GLenum)>("glGetString");
    auto clearColor = proc<void (*)(GLfloat, GLfloat, GLfloat, GLfloat)>("glClearColor");
    auto clear = proc<void (*)(GLbitfield)>("glClear");
    auto color3f = proc<void (*)(GLfloat, GLfloat, GLfloat)>("glColor3f");
    auto begin = proc<void (*)(GLenum)>("glBegin");
    auto vertex2f = proc<void (*)(GLfloat, GLfloat)>("glVertex2f");
    auto end = proc<void (*)()>("glEnd");
    auto readPixels = proc<void (*)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*)>("glReadPixels");
    ASSERT_TRUE(getString && clearColor && clear && color3f && begin && vertex2f && end && readPixels);
    EXPECT_EQ(glfwGetProcAddress("glCreateShader"), nullptr);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(getString(GL_VENDOR))), "swgl");
    EXPECT_EQ(glfwGetWindowAttrib(window, GLFW_CONTEXT_VERSION_MAJOR), 1);

    clearColor(0, 0, 1, 1);
    clear(GL_COLOR_BUFFER_BIT);
    color3f(1, 1, 0);
    begin(GL_QUADS);
    vertex2f(-0.5f, -0.5f);
    vertex2f(0.5f, -0.5f);
    vertex2f(0.5f, 0.5f);
    vertex2f(-0.5f, 0.5f);
    end();
    unsigned char centre[4] = {}, corner[4] = {};
    readPixels(32, 32, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, centre);
    readPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, corner);
    EXPECT_EQ(centre[0], 255);
    EXPECT_EQ(centre[1], 255);
    EXPECT_EQ(centre[2], 0);
    EXPECT_EQ(corner[2], 255);
    EXPECT_EQ(corner[0], 0);
    glfwSwapBuffers(window);
    glfwPollEvents();

    glfwDestroyWindow(window);
    glfwTerminate();
}

} // namespace
