// GLFW 3.3's EGL backend (GLFW_CONTEXT_CREATION_API = GLFW_EGL_CONTEXT_API) on our libEGL.so.1 and
// libGL.so.1, which GLFW dlopens itself (LD_LIBRARY_PATH=<build>/lib), on a private Xvfb.

// gtest before any X header: Xlib #defines None and Bool, names gtest uses.
#include <gtest/gtest.h>

#include "xvfb_server.h"

#include <GLFW/glfw3.h>

#include <cstdlib>
#include <string>

TEST(GlfwEgl, WindowContextRendersThroughSwgl) {
    swgl::test::XvfbServer server(320, 240);
    ASSERT_TRUE(server.running());
    setenv("DISPLAY", server.display().c_str(), 1);
    ASSERT_TRUE(glfwInit());
    glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_EGL_CONTEXT_API);
    GLFWwindow* window = glfwCreateWindow(64, 48, "glfw egl", nullptr, nullptr);
    ASSERT_NE(window, nullptr);
    glfwMakeContextCurrent(window);
    glfwSwapInterval(0);
    EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_VENDOR)), "swgl");
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    unsigned char pixel[4] = {};
    glReadPixels(5, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    EXPECT_EQ(std::string(pixel, pixel + 4), std::string("\x00\xff\x00\xff", 4));
    glfwSwapBuffers(window);
    glfwDestroyWindow(window);
    glfwTerminate();
}
