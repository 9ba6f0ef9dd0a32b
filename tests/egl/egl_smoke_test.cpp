// An EGL program as a user would build it: linked against the system's libEGL.so.1 and libGL.so.1,
// run on ours (LD_LIBRARY_PATH=<build>/lib), each test on its own Xvfb. It draws into an X window
// through EGL and reads the window back with XGetImage, renders into a pbuffer, and checks the
// answers EGL gives for what swgl does not offer.

// gtest before any X header: Xlib #defines None and Bool, names gtest uses.
#include <gtest/gtest.h>

#include "xvfb_server.h"

#define USE_X11 // EGLNativeWindowType is an X Window
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <cstring>
#include <string>
#include <thread>

namespace {

class EglSmoke : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_TRUE(server_.running());
        x_ = XOpenDisplay(server_.display().c_str());
        ASSERT_NE(x_, nullptr);
        egl_ = eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x_, nullptr);
        ASSERT_NE(egl_, EGL_NO_DISPLAY);
        ASSERT_TRUE(eglInitialize(egl_, &major_, &minor_));
        ASSERT_TRUE(eglBindAPI(EGL_OPENGL_API));
    }
    void TearDown() override {
        if (egl_ != EGL_NO_DISPLAY) {
            eglMakeCurrent(egl_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            eglTerminate(egl_);
        }
        for (Window window : windows_)
            XDestroyWindow(x_, window);
        if (x_) XCloseDisplay(x_);
    }

    EGLConfig chooseConfig(EGLint surfaceType, EGLint depth) {
        const EGLint attributes[] = {EGL_SURFACE_TYPE, surfaceType,  EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,   EGL_RED_SIZE, 8,
                                     EGL_DEPTH_SIZE,   depth,        EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        EXPECT_TRUE(eglChooseConfig(egl_, attributes, &config, 1, &count));
        EXPECT_EQ(count, 1);
        return config;
    }

    // A mapped window with the config's visual, as EGL programs make them.
    Window makeWindow(EGLConfig config, int width, int height) {
        EGLint visualId = 0;
        EXPECT_TRUE(eglGetConfigAttrib(egl_, config, EGL_NATIVE_VISUAL_ID, &visualId));
        XVisualInfo pattern{};
        pattern.visualid = static_cast<VisualID>(visualId);
        int count = 0;
        XVisualInfo* info = XGetVisualInfo(x_, VisualIDMask, &pattern, &count);
        EXPECT_NE(info, nullptr);
        if (!info) return 0;
        const Window root = RootWindow(x_, info->screen);
        XSetWindowAttributes attributes{};
        attributes.colormap = XCreateColormap(x_, root, info->visual, AllocNone);
        attributes.border_pixel = 0;
        const Window window = XCreateWindow(x_, root, 0, 0, width, height, 0, info->depth, InputOutput,
                                            info->visual, CWColormap | CWBorderPixel, &attributes);
        XFree(info);
        XMapWindow(x_, window);
        XSync(x_, False);
        windows_.push_back(window);
        return window;
    }

    EGLContext makeContext(EGLConfig config, EGLint major = 1, EGLint minor = 3) {
        const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, major, EGL_CONTEXT_MINOR_VERSION, minor,
                                     EGL_NONE};
        return eglCreateContext(egl_, config, EGL_NO_CONTEXT, attributes);
    }

    // The window pixel at (x, y) from the top, as 0xRRGGBB (24-bit TrueColor visual).
    uint32_t windowPixel(Window window, int x, int y) {
        XImage* image = XGetImage(x_, window, x, y, 1, 1, AllPlanes, ZPixmap);
        if (!image) return 0xDEADBEEF;
        const uint32_t pixel = static_cast<uint32_t>(XGetPixel(image, 0, 0)) & 0xFFFFFF;
        XDestroyImage(image);
        return pixel;
    }

    swgl::test::XvfbServer server_{320, 240};
    Display* x_ = nullptr;
    EGLDisplay egl_ = EGL_NO_DISPLAY;
    EGLint major_ = 0, minor_ = 0;
    std::vector<Window> windows_;
};

TEST_F(EglSmoke, InitializeGivesVersionStringsAndOpenGLOnly) {
    EXPECT_EQ(major_, 1);
    EXPECT_EQ(minor_, 5);
    EXPECT_STREQ(eglQueryString(egl_, EGL_VENDOR), "swgl");
    EXPECT_STREQ(eglQueryString(egl_, EGL_VERSION), "1.5 swgl");
    EXPECT_STREQ(eglQueryString(egl_, EGL_CLIENT_APIS), "OpenGL");
    const std::string client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    EXPECT_NE(client.find("EGL_EXT_platform_x11"), std::string::npos) << client;
    EXPECT_EQ(eglQueryAPI(), static_cast<EGLenum>(EGL_OPENGL_API));
    EXPECT_FALSE(eglBindAPI(EGL_OPENGL_ES_API));
    EXPECT_EQ(eglGetError(), EGL_BAD_PARAMETER);
    EXPECT_EQ(eglQueryAPI(), static_cast<EGLenum>(EGL_OPENGL_API));
    // The same native display gives the same EGLDisplay.
    EXPECT_EQ(eglGetDisplay(reinterpret_cast<EGLNativeDisplayType>(x_)), egl_);
}

TEST_F(EglSmoke, ConfigsAreRgba8WithRealTrueColorVisuals) {
    EGLint total = 0;
    ASSERT_TRUE(eglGetConfigs(egl_, nullptr, 0, &total));
    ASSERT_GE(total, 2);
    const EGLConfig withDepth = chooseConfig(EGL_WINDOW_BIT | EGL_PBUFFER_BIT, 24);
    const EGLConfig noDepth = chooseConfig(EGL_WINDOW_BIT, 0);
    EGLint value = 0;
    for (auto [attribute, expected] : {std::pair{EGL_RED_SIZE, 8},
                                       {EGL_GREEN_SIZE, 8},
                                       {EGL_BLUE_SIZE, 8},
                                       {EGL_ALPHA_SIZE, 8},
                                       {EGL_DEPTH_SIZE, 24},
                                       {EGL_STENCIL_SIZE, 8},
                                       {EGL_CONFORMANT, EGL_OPENGL_BIT},
                                       {EGL_SAMPLES, 0},
                                       {EGL_NATIVE_VISUAL_TYPE, TrueColor}}) {
        EXPECT_TRUE(eglGetConfigAttrib(egl_, withDepth, attribute, &value));
        EXPECT_EQ(value, expected) << std::hex << "attribute 0x" << attribute;
    }
    EXPECT_TRUE(eglGetConfigAttrib(egl_, withDepth, EGL_SURFACE_TYPE, &value));
    EXPECT_EQ(value & (EGL_WINDOW_BIT | EGL_PBUFFER_BIT), EGL_WINDOW_BIT | EGL_PBUFFER_BIT);
    // Table 3.5: smaller depth first, so a request for no depth buffer gets the config without one.
    EXPECT_TRUE(eglGetConfigAttrib(egl_, noDepth, EGL_DEPTH_SIZE, &value));
    EXPECT_EQ(value, 0);
    EXPECT_TRUE(eglGetConfigAttrib(egl_, noDepth, EGL_STENCIL_SIZE, &value));
    EXPECT_EQ(value, 0);
    EGLint visualId = 0;
    EXPECT_TRUE(eglGetConfigAttrib(egl_, withDepth, EGL_NATIVE_VISUAL_ID, &visualId));
    XVisualInfo pattern{};
    pattern.visualid = static_cast<VisualID>(visualId);
    int count = 0;
    XVisualInfo* info = XGetVisualInfo(x_, VisualIDMask, &pattern, &count);
    ASSERT_NE(info, nullptr) << "EGL_NATIVE_VISUAL_ID 0x" << std::hex << visualId << " is no X visual";
    EXPECT_EQ(info->c_class, TrueColor);
    EXPECT_EQ(info->depth, 24);
    XFree(info);
    // Pixmaps and multisampling are not offered.
    const EGLint pixmap[] = {EGL_SURFACE_TYPE, EGL_PIXMAP_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EXPECT_TRUE(eglChooseConfig(egl_, pixmap, nullptr, 0, &count));
    EXPECT_EQ(count, 0);
    const EGLint bogus[] = {0x7777, 1, EGL_NONE};
    EXPECT_FALSE(eglChooseConfig(egl_, bogus, nullptr, 0, &count));
    EXPECT_EQ(eglGetError(), EGL_BAD_ATTRIBUTE);
}

TEST_F(EglSmoke, WindowSurfaceShowsTriangleAfterSwap) {
    const EGLConfig config = chooseConfig(EGL_WINDOW_BIT, 24);
    const Window window = makeWindow(config, 64, 48);
    const EGLSurface surface = eglCreateWindowSurface(egl_, config, window, nullptr);
    ASSERT_NE(surface, EGL_NO_SURFACE) << std::hex << eglGetError();
    const EGLContext context = makeContext(config);
    ASSERT_NE(context, EGL_NO_CONTEXT) << std::hex << eglGetError();
    ASSERT_TRUE(eglMakeCurrent(egl_, surface, surface, context));
    EXPECT_EQ(eglGetCurrentContext(), context);
    EXPECT_EQ(eglGetCurrentSurface(EGL_DRAW), surface);
    EXPECT_EQ(eglGetCurrentDisplay(), egl_);
    EXPECT_TRUE(eglSwapInterval(egl_, 0));

    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.9f, -0.9f);
    glVertex2f(0.9f, -0.9f);
    glVertex2f(0.0f, 0.9f);
    glEnd();
    ASSERT_TRUE(eglSwapBuffers(egl_, surface));
    EXPECT_EQ(windowPixel(window, 32, 30), 0xFF0000u); // inside the triangle
    EXPECT_EQ(windowPixel(window, 2, 2), 0x0000FFu);   // top-left corner: clear colour
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

    EXPECT_TRUE(eglDestroyContext(egl_, context)); // current: goes at release
    EXPECT_TRUE(eglMakeCurrent(egl_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
    EXPECT_FALSE(eglDestroyContext(egl_, context));
    EXPECT_EQ(eglGetError(), EGL_BAD_CONTEXT);
}

// A back-buffered window has a front of its own: eglSwapBuffers copies back to front and keeps the
// back; drawing into GL_FRONT shows on glFlush and leaves the back.
TEST_F(EglSmoke, WindowSurfaceHasASeparateFrontBuffer) {
    const EGLConfig config = chooseConfig(EGL_WINDOW_BIT, 24);
    const Window window = makeWindow(config, 32, 32);
    const EGLSurface surface = eglCreateWindowSurface(egl_, config, window, nullptr);
    const EGLContext context = makeContext(config);
    ASSERT_TRUE(eglMakeCurrent(egl_, surface, surface, context));
    auto read = [](GLenum buffer) {
        glReadBuffer(buffer);
        unsigned char rgba[4] = {};
        glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        return uint32_t{rgba[0]} << 16 | uint32_t{rgba[1]} << 8 | rgba[2];
    };
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ASSERT_TRUE(eglSwapBuffers(egl_, surface));
    EXPECT_EQ(read(GL_FRONT), 0xFF0000u);
    EXPECT_EQ(read(GL_BACK), 0xFF0000u);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT); // the back only
    glDrawBuffer(GL_FRONT);
    glColor3f(0, 1, 0);
    glRectf(-1, -1, 0, 0);
    glFlush();
    EXPECT_EQ(windowPixel(window, 4, 28), 0x00FF00u); // from the top: the lower left quarter
    EXPECT_EQ(windowPixel(window, 28, 4), 0xFF0000u);
    EXPECT_EQ(read(GL_FRONT), 0x00FF00u);
    EXPECT_EQ(read(GL_BACK), 0x0000FFu);
    ASSERT_TRUE(eglSwapBuffers(egl_, surface));
    EXPECT_EQ(windowPixel(window, 4, 28), 0x0000FFu);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(EglSmoke, PlatformWindowSurfaceSizeFollowsTheWindow) {
    const EGLConfig config = chooseConfig(EGL_WINDOW_BIT, 24);
    Window window = makeWindow(config, 40, 30);
    const EGLSurface surface = eglCreatePlatformWindowSurface(egl_, config, &window, nullptr);
    ASSERT_NE(surface, EGL_NO_SURFACE) << std::hex << eglGetError();
    EGLint width = 0, height = 0;
    EXPECT_TRUE(eglQuerySurface(egl_, surface, EGL_WIDTH, &width));
    EXPECT_TRUE(eglQuerySurface(egl_, surface, EGL_HEIGHT, &height));
    EXPECT_EQ(width, 40);
    EXPECT_EQ(height, 30);
    XResizeWindow(x_, window, 70, 50);
    XSync(x_, False);
    EXPECT_TRUE(eglQuerySurface(egl_, surface, EGL_WIDTH, &width));
    EXPECT_TRUE(eglQuerySurface(egl_, surface, EGL_HEIGHT, &height));
    EXPECT_EQ(width, 70);
    EXPECT_EQ(height, 50);
    // The framebuffer follows at MakeCurrent: a clear fills the whole new window.
    const EGLContext context = makeContext(config);
    ASSERT_TRUE(eglMakeCurrent(egl_, surface, surface, context));
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ASSERT_TRUE(eglSwapBuffers(egl_, surface));
    EXPECT_EQ(windowPixel(window, 68, 48), 0x00FF00u);
    // A second surface on the same window is refused (EGL 1.5 section 3.5.1).
    EXPECT_EQ(eglCreateWindowSurface(egl_, config, window, nullptr), EGL_NO_SURFACE);
    EXPECT_EQ(eglGetError(), EGL_BAD_ALLOC);
    EXPECT_EQ(eglCreateWindowSurface(egl_, config, 0x7654321, nullptr), EGL_NO_SURFACE);
    EXPECT_EQ(eglGetError(), EGL_BAD_NATIVE_WINDOW);
}

TEST_F(EglSmoke, PbufferRendersOffscreen) {
    const EGLConfig config = chooseConfig(EGL_PBUFFER_BIT, 24);
    const EGLint size[] = {EGL_WIDTH, 32, EGL_HEIGHT, 16, EGL_NONE};
    const EGLSurface pbuffer = eglCreatePbufferSurface(egl_, config, size);
    ASSERT_NE(pbuffer, EGL_NO_SURFACE) << std::hex << eglGetError();
    EGLint width = 0;
    EXPECT_TRUE(eglQuerySurface(egl_, pbuffer, EGL_WIDTH, &width));
    EXPECT_EQ(width, 32);
    const EGLContext context = makeContext(config, 1, 5);
    ASSERT_NE(context, EGL_NO_CONTEXT);
    ASSERT_TRUE(eglMakeCurrent(egl_, pbuffer, pbuffer, context));
    glClearColor(1, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 0, 1);
    glRectf(-1, -1, 0, 1); // left half
    unsigned char pixels[16 * 32 * 4] = {};
    glReadPixels(0, 0, 32, 16, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    const unsigned char* left = pixels + (8 * 32 + 4) * 4;
    const unsigned char* right = pixels + (8 * 32 + 28) * 4;
    EXPECT_EQ(std::vector<int>(left, left + 4), (std::vector<int>{0, 0, 255, 255}));
    EXPECT_EQ(std::vector<int>(right, right + 4), (std::vector<int>{255, 255, 0, 255}));
    EXPECT_TRUE(eglSwapBuffers(egl_, pbuffer)); // no back buffer to show: no effect
    const EGLint huge[] = {EGL_WIDTH, 100000, EGL_HEIGHT, 4, EGL_NONE};
    EXPECT_EQ(eglCreatePbufferSurface(egl_, config, huge), EGL_NO_SURFACE);
    EXPECT_EQ(eglGetError(), EGL_BAD_ALLOC);
}

TEST_F(EglSmoke, ProcAddressGivesImplementedFunctionsOnly) {
    EXPECT_EQ(eglGetProcAddress("glCreateShader"), nullptr); // GL 2.0: a stub here
    EXPECT_EQ(eglGetProcAddress("glNoSuchFunction"), nullptr);
    EXPECT_NE(eglGetProcAddress("glClear"), nullptr);
    EXPECT_NE(eglGetProcAddress("glBegin"), nullptr);
    EXPECT_NE(eglGetProcAddress("eglSwapBuffers"), nullptr);
    EXPECT_NE(eglGetProcAddress("eglCreatePlatformWindowSurfaceEXT"), nullptr);
    EXPECT_EQ(eglGetProcAddress("eglCreateImage"), nullptr); // exported, but only fails
}

TEST_F(EglSmoke, ContextsAreOpenGLUpTo15) {
    const EGLConfig config = chooseConfig(EGL_WINDOW_BIT, 24);
    const EGLContext newest = makeContext(config, 1, 5);
    EXPECT_NE(newest, EGL_NO_CONTEXT);
    EGLint value = 0;
    EXPECT_TRUE(eglQueryContext(egl_, newest, EGL_CONTEXT_CLIENT_TYPE, &value));
    EXPECT_EQ(value, EGL_OPENGL_API);
    EXPECT_TRUE(eglQueryContext(egl_, newest, EGL_RENDER_BUFFER, &value));
    EXPECT_EQ(value, EGL_NONE); // bound to nothing yet
    for (auto [major, minor] : {std::pair{1, 6}, {2, 0}, {3, 3}, {0, 9}}) {
        EXPECT_EQ(makeContext(config, major, minor), EGL_NO_CONTEXT) << major << "." << minor;
        EXPECT_EQ(eglGetError(), EGL_BAD_MATCH) << major << "." << minor;
    }
    // A thread that has bound no API cannot make a context: OpenGL ES, the default, is not offered.
    std::thread([&] {
        EXPECT_EQ(eglQueryAPI(), static_cast<EGLenum>(EGL_NONE));
        EXPECT_EQ(makeContext(config), EGL_NO_CONTEXT);
        EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);
    }).join();
}

TEST_F(EglSmoke, ErrorsAndCurrentContextsArePerThread) {
    EXPECT_FALSE(eglInitialize(reinterpret_cast<EGLDisplay>(0x1234), nullptr, nullptr));
    std::thread([] { EXPECT_EQ(eglGetError(), EGL_SUCCESS); }).join();
    EXPECT_EQ(eglGetError(), EGL_BAD_DISPLAY);
    EXPECT_EQ(eglGetError(), EGL_SUCCESS); // read once

    const EGLConfig config = chooseConfig(EGL_PBUFFER_BIT, 24);
    const EGLint size[] = {EGL_WIDTH, 8, EGL_HEIGHT, 8, EGL_NONE};
    const EGLSurface pbuffer = eglCreatePbufferSurface(egl_, config, size);
    const EGLContext context = makeContext(config);
    ASSERT_TRUE(eglMakeCurrent(egl_, pbuffer, pbuffer, context));
    std::thread([&] {
        EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
        EXPECT_FALSE(eglMakeCurrent(egl_, pbuffer, pbuffer, context)); // current to the main thread
        EXPECT_EQ(eglGetError(), EGL_BAD_ACCESS);
        EXPECT_FALSE(eglSwapBuffers(egl_, pbuffer)); // not current here
        EXPECT_EQ(eglGetError(), EGL_BAD_SURFACE);
    }).join();
    EXPECT_TRUE(eglReleaseThread());
    EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
    EXPECT_EQ(eglQueryAPI(), static_cast<EGLenum>(EGL_NONE));
}

} // namespace
