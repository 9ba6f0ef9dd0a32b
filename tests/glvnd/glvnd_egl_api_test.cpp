// An EGL program of our own linked against the system's glvnd libEGL.so.1 and libGL.so.1, run with
// __EGL_VENDOR_LIBRARY_FILENAMES naming only our vendor file (CTest sets it): libEGL keeps each thread's
// client API (ES at first) and tells our vendor of eglBindAPI, so a context needs EGL_OPENGL_API first and
// binding ES is refused; EGL_EXT_platform_base's surface function reaches us through our dispatch
// function; bad handles give EGL errors.

// gtest before any X header: Xlib #defines None and Bool, names gtest uses.
#include <gtest/gtest.h>

#include "xvfb_server.h"

#define EGL_EGLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cstring>

namespace {

class GlvndEglApi : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_TRUE(server.running());
        native = XOpenDisplay(server.display().c_str());
        ASSERT_NE(native, nullptr);
        display = eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, native, nullptr);
        ASSERT_NE(display, EGL_NO_DISPLAY);
        ASSERT_TRUE(eglInitialize(display, nullptr, nullptr));
    }
    void TearDown() override {
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglTerminate(display);
        XCloseDisplay(native);
    }

    EGLConfig chooseConfig(EGLint surfaceType) {
        const EGLint attributes[] = {EGL_SURFACE_TYPE, surfaceType, EGL_RED_SIZE, 8, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        EXPECT_TRUE(eglChooseConfig(display, attributes, &config, 1, &count));
        EXPECT_EQ(count, 1);
        return config;
    }

    swgl::test::XvfbServer server;
    Display* native = nullptr;
    EGLDisplay display = EGL_NO_DISPLAY;
};

TEST_F(GlvndEglApi, ContextsNeedTheOpenGLApiAndDrawOnUs) {
    EXPECT_STREQ(eglQueryString(display, EGL_VENDOR), "swgl");
    const EGLConfig config = chooseConfig(EGL_PBUFFER_BIT);
    // libEGL starts each thread on EGL_OPENGL_ES_API (EGL 1.5 section 3.7), which we cannot create.
    EXPECT_EQ(eglQueryAPI(), static_cast<EGLenum>(EGL_OPENGL_ES_API));
    EXPECT_EQ(eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr), EGL_NO_CONTEXT);
    EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);
    ASSERT_TRUE(eglBindAPI(EGL_OPENGL_API));
    EXPECT_FALSE(eglBindAPI(EGL_OPENGL_ES_API)); // no vendor offers ES: the API stays OpenGL
    EXPECT_EQ(eglGetError(), EGL_BAD_PARAMETER);
    const EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
    ASSERT_NE(context, EGL_NO_CONTEXT);
    const EGLint size[] = {EGL_WIDTH, 8, EGL_HEIGHT, 8, EGL_NONE};
    const EGLSurface surface = eglCreatePbufferSurface(display, config, size);
    ASSERT_NE(surface, EGL_NO_SURFACE);
    ASSERT_TRUE(eglMakeCurrent(display, surface, surface, context));
    EXPECT_EQ(eglGetCurrentContext(), context);
    EXPECT_EQ(std::strncmp(reinterpret_cast<const char*>(glGetString(GL_RENDERER)), "swgl", 4), 0);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    unsigned char pixel[4] = {};
    glReadPixels(2, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    EXPECT_EQ(pixel[0], 0);
    EXPECT_EQ(pixel[1], 255);
}

TEST_F(GlvndEglApi, PlatformWindowSurfaceExtReachesUs) {
    const auto create = reinterpret_cast<PFNEGLCREATEPLATFORMWINDOWSURFACEEXTPROC>(
        eglGetProcAddress("eglCreatePlatformWindowSurfaceEXT"));
    ASSERT_NE(create, nullptr);
    const EGLConfig config = chooseConfig(EGL_WINDOW_BIT);
    Window window = XCreateSimpleWindow(native, DefaultRootWindow(native), 0, 0, 16, 16, 0, 0, 0);
    const EGLSurface surface = create(display, config, &window, nullptr);
    EXPECT_NE(surface, EGL_NO_SURFACE) << std::hex << eglGetError();
    EXPECT_TRUE(eglDestroySurface(display, surface));
    int notADisplay = 0;
    EXPECT_EQ(create(&notADisplay, config, &window, nullptr), EGL_NO_SURFACE);
    EXPECT_EQ(eglGetError(), EGL_BAD_DISPLAY);
    XDestroyWindow(native, window);
}

} // namespace
