// A GLX program of our own, linked against the system's libGL.so.1 like any program and run with
// LD_LIBRARY_PATH=<build>/lib (set by CTest), so that it exercises the drop-in case. Each test starts
// its own Xvfb, draws through GLX and reads the window back with XGetImage.

// gtest before any X header: Xlib #defines None and Bool, names gtest uses.
#include <gtest/gtest.h>

#include "xvfb_server.h"

#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xutil.h>

#include <cstring>
#include <string>

namespace {

using swgl::test::XvfbServer;

class GlxSmoke : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_TRUE(server.running());
        display = XOpenDisplay(server.display().c_str());
        ASSERT_NE(display, nullptr);
    }
    void TearDown() override {
        if (display) {
            glXMakeCurrent(display, None, nullptr);
            XCloseDisplay(display);
        }
    }

    GLXFBConfig chooseConfig(bool doubleBuffer) {
        const int attributes[] = {GLX_RED_SIZE,
                                  8,
                                  GLX_GREEN_SIZE,
                                  8,
                                  GLX_BLUE_SIZE,
                                  8,
                                  GLX_DEPTH_SIZE,
                                  24,
                                  GLX_DOUBLEBUFFER,
                                  doubleBuffer,
                                  GLX_DRAWABLE_TYPE,
                                  GLX_WINDOW_BIT,
                                  None};
        int count = 0;
        GLXFBConfig* configs = glXChooseFBConfig(display, DefaultScreen(display), attributes, &count);
        EXPECT_GT(count, 0);
        GLXFBConfig config = count > 0 ? configs[0] : nullptr;
        XFree(configs);
        return config;
    }

    // A mapped window of the visual, waited for until the server shows it.
    Window createWindow(const XVisualInfo& visual, int width, int height, int x = 0) {
        XSetWindowAttributes attributes{};
        attributes.colormap = XCreateColormap(display, DefaultRootWindow(display), visual.visual, AllocNone);
        attributes.event_mask = StructureNotifyMask;
        Window window =
            XCreateWindow(display, DefaultRootWindow(display), x, 0, width, height, 0, visual.depth,
                          InputOutput, visual.visual, CWColormap | CWEventMask, &attributes);
        XMapWindow(display, window);
        XEvent event;
        do
            XNextEvent(display, &event);
        while (event.type != MapNotify);
        return window;
    }

    uint32_t windowPixel(Window window, int x, int y) {
        XImage* image = XGetImage(display, window, x, y, 1, 1, AllPlanes, ZPixmap);
        if (!image) return 0xDEADBEEF;
        const uint32_t pixel = static_cast<uint32_t>(XGetPixel(image, 0, 0) & 0xFFFFFF);
        XDestroyImage(image);
        return pixel;
    }

    void drawGreenTriangleOnRed() {
        glClearColor(1, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glColor3f(0, 1, 0);
        glBegin(GL_TRIANGLES);
        glVertex2f(-0.5f, -0.5f);
        glVertex2f(0.5f, -0.5f);
        glVertex2f(0.0f, 0.5f);
        glEnd();
    }

    XvfbServer server;
    Display* display = nullptr;
};

TEST_F(GlxSmoke, ProcAddressGivesImplementedFunctionsOnly) {
    auto lookup = [](const char* name) { return glXGetProcAddress(reinterpret_cast<const GLubyte*>(name)); };
    EXPECT_NE(lookup("glBegin"), nullptr);
    EXPECT_NE(lookup("glXCreateContextAttribsARB"), nullptr);
    EXPECT_NE(lookup("glXSwapIntervalMESA"), nullptr);
    EXPECT_EQ(lookup("glCreateShader"), nullptr); // GL 2.0: not ours
    EXPECT_EQ(lookup("glNoSuchFunction"), nullptr);
    EXPECT_EQ(lookup("glXCopySubBufferMESA"), nullptr); // exported, but only fails
    EXPECT_STREQ(glXGetClientString(display, GLX_VENDOR), "swgl");
    int major = 0, minor = 0;
    EXPECT_TRUE(glXQueryVersion(display, &major, &minor));
    EXPECT_EQ(major * 10 + minor, 14);
}

TEST_F(GlxSmoke, FBConfigWindowShowsTriangleAfterSwap) {
    GLXFBConfig config = chooseConfig(true);
    ASSERT_NE(config, nullptr);
    XVisualInfo* visual = glXGetVisualFromFBConfig(display, config);
    ASSERT_NE(visual, nullptr);
    Window window = createWindow(*visual, 64, 48);
    GLXWindow glxWindow = glXCreateWindow(display, config, window, nullptr);
    GLXContext context = glXCreateNewContext(display, config, GLX_RGBA_TYPE, nullptr, True);
    ASSERT_NE(context, nullptr);
    ASSERT_TRUE(glXMakeContextCurrent(display, glxWindow, glxWindow, context));
    EXPECT_EQ(glXGetCurrentContext(), context);
    EXPECT_EQ(glXGetCurrentDrawable(), glxWindow);
    EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_VENDOR)), "swgl");
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(viewport[2], 64);
    EXPECT_EQ(viewport[3], 48);

    drawGreenTriangleOnRed();
    unsigned char center[4] = {};
    glReadPixels(32, 24, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, center);
    EXPECT_EQ(center[1], 255);
    EXPECT_NE(windowPixel(window, 1, 1), 0xFF0000u); // a back buffer: nothing shown before the swap
    glXSwapBuffers(display, glxWindow);
    EXPECT_EQ(windowPixel(window, 1, 1), 0xFF0000u);
    EXPECT_EQ(windowPixel(window, 32, 24), 0x00FF00u);
    EXPECT_EQ(windowPixel(window, 32, 40), 0xFF0000u); // below the triangle: X rows go top-down

    glXMakeContextCurrent(display, None, None, nullptr);
    glXDestroyContext(display, context);
    glXDestroyWindow(display, glxWindow);
    XFree(visual);
}

TEST_F(GlxSmoke, FramebufferFollowsWindowResize) {
    GLXFBConfig config = chooseConfig(true);
    XVisualInfo* visual = glXGetVisualFromFBConfig(display, config);
    Window window = createWindow(*visual, 64, 48);
    GLXContext context = glXCreateNewContext(display, config, GLX_RGBA_TYPE, nullptr, True);
    ASSERT_TRUE(glXMakeCurrent(display, window, context));
    unsigned int width = 0;
    glXQueryDrawable(display, window, GLX_WIDTH, &width);
    EXPECT_EQ(width, 64u);

    XResizeWindow(display, window, 200, 100);
    XSync(display, False);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(display, window); // shows the 64x48 frame, then takes the new size
    glXQueryDrawable(display, window, GLX_WIDTH, &width);
    EXPECT_EQ(width, 200u);
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(viewport[2], 64); // GL keeps the viewport; the program sets it on resize
    glViewport(0, 0, 200, 100);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(display, window);
    EXPECT_EQ(windowPixel(window, 190, 90), 0x00FF00u);
    EXPECT_EQ(windowPixel(window, 2, 2), 0x00FF00u);

    glXMakeCurrent(display, None, nullptr);
    glXDestroyContext(display, context);
    XFree(visual);
}

TEST_F(GlxSmoke, TwoWindowsTwoContexts) {
    GLXFBConfig config = chooseConfig(true);
    XVisualInfo* visual = glXGetVisualFromFBConfig(display, config);
    Window windows[2] = {createWindow(*visual, 40, 30), createWindow(*visual, 50, 20, 100)}; // side by side
    GLXContext contexts[2] = {glXCreateNewContext(display, config, GLX_RGBA_TYPE, nullptr, True),
                              glXCreateNewContext(display, config, GLX_RGBA_TYPE, nullptr, True)};
    const float colours[2][3] = {{1, 1, 0}, {0, 1, 1}};
    for (int round = 0; round < 2; ++round) {
        for (int i = 0; i < 2; ++i) {
            ASSERT_TRUE(glXMakeCurrent(display, windows[i], contexts[i]));
            if (round == 0) glClearColor(colours[i][0], colours[i][1], colours[i][2], 1); // state per context
            glClear(GL_COLOR_BUFFER_BIT);
            glXSwapBuffers(display, windows[i]);
        }
    }
    EXPECT_EQ(windowPixel(windows[0], 5, 5), 0xFFFF00u);
    EXPECT_EQ(windowPixel(windows[1], 45, 15), 0x00FFFFu);
    glXMakeCurrent(display, None, nullptr);
    for (GLXContext context : contexts)
        glXDestroyContext(display, context);
    XFree(visual);
}

TEST_F(GlxSmoke, SingleBufferedVisualShowsOnFlush) {
    int attributes[] = {GLX_RGBA, GLX_RED_SIZE, 1, GLX_GREEN_SIZE, 1, GLX_BLUE_SIZE, 1, None};
    XVisualInfo* visual = glXChooseVisual(display, DefaultScreen(display), attributes);
    ASSERT_NE(visual, nullptr);
    int doubleBuffered = -1, depth = -1;
    glXGetConfig(display, visual, GLX_DOUBLEBUFFER, &doubleBuffered);
    glXGetConfig(display, visual, GLX_DEPTH_SIZE, &depth);
    EXPECT_EQ(doubleBuffered, 0);
    EXPECT_EQ(depth, 0); // glXChooseVisual prefers no depth buffer when none is asked for
    Window window = createWindow(*visual, 32, 32);
    GLXContext context = glXCreateContext(display, visual, nullptr, True);
    ASSERT_TRUE(glXMakeCurrent(display, window, context));
    EXPECT_TRUE(glXIsDirect(display, context));
    drawGreenTriangleOnRed();
    glFlush();
    EXPECT_EQ(windowPixel(window, 1, 1), 0xFF0000u);
    EXPECT_EQ(windowPixel(window, 16, 16), 0x00FF00u);
    glXMakeCurrent(display, None, nullptr);
    glXDestroyContext(display, context);
    XFree(visual);
}

TEST_F(GlxSmoke, PbufferRendersOffscreen) {
    const int configAttributes[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_DEPTH_SIZE, 24, None};
    int count = 0;
    GLXFBConfig* configs = glXChooseFBConfig(display, DefaultScreen(display), configAttributes, &count);
    ASSERT_GT(count, 0);
    const int pbufferAttributes[] = {GLX_PBUFFER_WIDTH, 16, GLX_PBUFFER_HEIGHT, 8, None};
    GLXPbuffer pbuffer = glXCreatePbuffer(display, configs[0], pbufferAttributes);
    GLXContext context = glXCreateNewContext(display, configs[0], GLX_RGBA_TYPE, nullptr, True);
    ASSERT_TRUE(glXMakeContextCurrent(display, pbuffer, pbuffer, context));
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    unsigned char pixel[4] = {};
    glReadPixels(15, 7, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    EXPECT_EQ(pixel[2], 255);
    unsigned int height = 0;
    glXQueryDrawable(display, pbuffer, GLX_HEIGHT, &height);
    EXPECT_EQ(height, 8u);
    glXMakeContextCurrent(display, None, None, nullptr);
    glXDestroyContext(display, context);
    glXDestroyPbuffer(display, pbuffer);
    XFree(configs);
}

// As Mesa's llvmpipe offers them on Xvfb (glxinfo): configs with an accumulation buffer have 16 bits a
// channel and GLX_SLOW_CONFIG, so only a request for one gets one; a pbuffer of such a config draws
// through glAccum. Passes on Mesa's libGL too (run without LD_LIBRARY_PATH).
TEST_F(GlxSmoke, AccumConfigsAreSlowSixteenBitsAndAccumulate) {
    const int plain[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_DEPTH_SIZE, 24, None};
    const int accum[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_ACCUM_RED_SIZE, 1, None};
    int plainCount = 0, accumCount = 0, value = -1;
    GLXFBConfig* plainConfigs = glXChooseFBConfig(display, DefaultScreen(display), plain, &plainCount);
    GLXFBConfig* accumConfigs = glXChooseFBConfig(display, DefaultScreen(display), accum, &accumCount);
    ASSERT_GT(plainCount, 0);
    ASSERT_GT(accumCount, 0);
    glXGetFBConfigAttrib(display, plainConfigs[0], GLX_ACCUM_RED_SIZE, &value);
    EXPECT_EQ(value, 0);
    for (int attribute :
         {GLX_ACCUM_RED_SIZE, GLX_ACCUM_GREEN_SIZE, GLX_ACCUM_BLUE_SIZE, GLX_ACCUM_ALPHA_SIZE}) {
        glXGetFBConfigAttrib(display, accumConfigs[0], attribute, &value);
        EXPECT_EQ(value, 16);
    }
    glXGetFBConfigAttrib(display, accumConfigs[0], GLX_CONFIG_CAVEAT, &value);
    EXPECT_EQ(value, GLX_SLOW_CONFIG);
    const int pbufferAttributes[] = {GLX_PBUFFER_WIDTH, 8, GLX_PBUFFER_HEIGHT, 8, None};
    GLXPbuffer pbuffer = glXCreatePbuffer(display, accumConfigs[0], pbufferAttributes);
    GLXContext context = glXCreateNewContext(display, accumConfigs[0], GLX_RGBA_TYPE, nullptr, True);
    ASSERT_TRUE(glXMakeContextCurrent(display, pbuffer, pbuffer, context));
    GLint accumBits = -1;
    glGetIntegerv(GL_ACCUM_RED_BITS, &accumBits);
    EXPECT_EQ(accumBits, 16);
    glClearColor(0.6f, 0.2f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_LOAD, 1.0f);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    unsigned char pixel[4] = {};
    glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(pixel[0], 153); // the colour loaded, the buffer cleared to black, the colour returned
    EXPECT_EQ(pixel[1], 51);
    EXPECT_EQ(pixel[2], 255);
    glXMakeContextCurrent(display, None, None, nullptr);
    glXDestroyContext(display, context);
    glXDestroyPbuffer(display, pbuffer);
    XFree(plainConfigs);
    XFree(accumConfigs);
}

// glXChooseVisual with GLX_ACCUM_RED_SIZE gives a visual whose config has the accumulation buffer.
TEST_F(GlxSmoke, ChooseVisualAsksForAnAccumulationBuffer) {
    int attributes[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 16, GLX_ACCUM_RED_SIZE, 8, None};
    XVisualInfo* visual = glXChooseVisual(display, DefaultScreen(display), attributes);
    ASSERT_NE(visual, nullptr);
    int value = -1;
    EXPECT_EQ(glXGetConfig(display, visual, GLX_ACCUM_RED_SIZE, &value), 0);
    EXPECT_EQ(value, 16);
    int plainAttributes[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 16, None};
    XVisualInfo* plainVisual = glXChooseVisual(display, DefaultScreen(display), plainAttributes);
    ASSERT_NE(plainVisual, nullptr);
    EXPECT_EQ(glXGetConfig(display, plainVisual, GLX_ACCUM_RED_SIZE, &value), 0);
    EXPECT_EQ(value, 0);
    XFree(visual);
    XFree(plainVisual);
}

TEST_F(GlxSmoke, CreateContextAttribsGivesOnlyCompatibilityUpTo15) {
    GLXFBConfig config = chooseConfig(true);
    using CreateContextAttribs = GLXContext (*)(Display*, GLXFBConfig, GLXContext, Bool, const int*);
    auto create = reinterpret_cast<CreateContextAttribs>(
        glXGetProcAddress(reinterpret_cast<const GLubyte*>("glXCreateContextAttribsARB")));
    ASSERT_NE(create, nullptr);
    const int ok[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 5, None};
    GLXContext context = create(display, config, nullptr, True, ok);
    EXPECT_NE(context, nullptr);
    glXDestroyContext(display, context);
    // Version 3.3 must fail with BadMatch; a handler of ours catches it instead of Xlib's, which exits.
    static int lastError;
    lastError = 0;
    XErrorHandler previous = XSetErrorHandler([](Display*, XErrorEvent* event) {
        lastError = event->error_code;
        return 0;
    });
    const int tooNew[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 3, None};
    EXPECT_EQ(create(display, config, nullptr, True, tooNew), nullptr);
    XSync(display, False);
    XSetErrorHandler(previous);
    EXPECT_EQ(lastError, BadMatch);
}

} // namespace
