// A GLX program of our own linked against the system's glvnd libGL.so.1 and run with
// __GLX_VENDOR_LIBRARY_NAME=swgl (CTest sets it, and LD_LIBRARY_PATH to the vendor's folder alone): the
// GLX extension functions reach our vendor through its dispatch functions (GLX_SGIX_fbconfig, the swap
// controls, GLX_SGI_make_current_read), and bad handles give GLX errors, not crashes.

// gtest before any X header: Xlib #defines None and Bool, names gtest uses.
#include <gtest/gtest.h>

#include "xvfb_server.h"

#define GLX_GLXEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xutil.h>

#include <cstring>
#include <string>

namespace {

template <typename Function> Function* lookUp(const char* name) {
    return reinterpret_cast<Function*>(glXGetProcAddressARB(reinterpret_cast<const GLubyte*>(name)));
}

class GlvndGlxApi : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_TRUE(server.running());
        display = XOpenDisplay(server.display().c_str());
        ASSERT_NE(display, nullptr);
    }
    void TearDown() override {
        if (!display) return;
        glXMakeCurrent(display, None, nullptr);
        if (context) glXDestroyContext(display, context);
        XCloseDisplay(display);
    }

    // A mapped 32x32 window of the config's visual, waited for until the server shows it.
    Window createWindow(XVisualInfo* visual) {
        XSetWindowAttributes attributes{};
        attributes.colormap = XCreateColormap(display, DefaultRootWindow(display), visual->visual, AllocNone);
        attributes.event_mask = StructureNotifyMask;
        Window window = XCreateWindow(display, DefaultRootWindow(display), 0, 0, 32, 32, 0, visual->depth,
                                      InputOutput, visual->visual, CWColormap | CWEventMask, &attributes);
        XMapWindow(display, window);
        XEvent event;
        do
            XNextEvent(display, &event);
        while (event.type != MapNotify);
        return window;
    }

    swgl::test::XvfbServer server;
    Display* display = nullptr;
    GLXContext context = nullptr;
};

TEST_F(GlvndGlxApi, SgixFbconfigCreatesAContextThatDrawsOnUs) {
    auto* choose = lookUp<decltype(glXChooseFBConfigSGIX)>("glXChooseFBConfigSGIX");
    auto* attribute = lookUp<decltype(glXGetFBConfigAttribSGIX)>("glXGetFBConfigAttribSGIX");
    auto* visualOf = lookUp<decltype(glXGetVisualFromFBConfigSGIX)>("glXGetVisualFromFBConfigSGIX");
    auto* create = lookUp<decltype(glXCreateContextWithConfigSGIX)>("glXCreateContextWithConfigSGIX");
    ASSERT_TRUE(choose && attribute && visualOf && create);
    int attributes[] = {GLX_RENDER_TYPE_SGIX, GLX_RGBA_BIT_SGIX, GLX_DOUBLEBUFFER, True, None};
    int count = 0;
    GLXFBConfigSGIX* configs = choose(display, DefaultScreen(display), attributes, &count);
    ASSERT_GT(count, 0);
    int doubleBuffered = 0;
    EXPECT_EQ(attribute(display, configs[0], GLX_DOUBLEBUFFER, &doubleBuffered), Success);
    EXPECT_EQ(doubleBuffered, True);
    XVisualInfo* visual = visualOf(display, configs[0]);
    ASSERT_NE(visual, nullptr);
    context = create(display, configs[0], GLX_RGBA_TYPE_SGIX, nullptr, True);
    XFree(configs);
    ASSERT_NE(context, nullptr);
    const Window window = createWindow(visual);
    XFree(visual);
    ASSERT_TRUE(glXMakeCurrent(display, window, context)); // libGLX knows the context: it was recorded
    EXPECT_EQ(glXGetCurrentContext(), context);
    EXPECT_EQ(std::strncmp(reinterpret_cast<const char*>(glGetString(GL_RENDERER)), "swgl", 4), 0);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    unsigned char pixel[4] = {};
    glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    EXPECT_EQ(pixel[0], 255);
    EXPECT_EQ(pixel[1], 0);
}

TEST_F(GlvndGlxApi, SwapControlsAndMakeCurrentReadFollowTheCurrentContext) {
    auto* swapIntervalSGI = lookUp<decltype(glXSwapIntervalSGI)>("glXSwapIntervalSGI");
    auto* swapIntervalMESA = lookUp<decltype(glXSwapIntervalMESA)>("glXSwapIntervalMESA");
    auto* getSwapIntervalMESA = lookUp<decltype(glXGetSwapIntervalMESA)>("glXGetSwapIntervalMESA");
    auto* makeCurrentRead = lookUp<decltype(glXMakeCurrentReadSGI)>("glXMakeCurrentReadSGI");
    auto* currentRead = lookUp<decltype(glXGetCurrentReadDrawableSGI)>("glXGetCurrentReadDrawableSGI");
    ASSERT_TRUE(swapIntervalSGI && swapIntervalMESA && getSwapIntervalMESA && makeCurrentRead && currentRead);
    EXPECT_EQ(swapIntervalSGI(1), GLX_BAD_CONTEXT); // nothing current yet
    int attributes[] = {GLX_RGBA, GLX_DOUBLEBUFFER, None};
    XVisualInfo* visual = glXChooseVisual(display, DefaultScreen(display), attributes);
    ASSERT_NE(visual, nullptr);
    context = glXCreateContext(display, visual, nullptr, True);
    const Window window = createWindow(visual);
    XFree(visual);
    ASSERT_TRUE(makeCurrentRead(display, window, window, context));
    EXPECT_EQ(glXGetCurrentContext(), context); // libGLX saw it: the SGI call went through it
    EXPECT_EQ(currentRead(), window);
    EXPECT_EQ(swapIntervalMESA(2), 0);
    EXPECT_EQ(getSwapIntervalMESA(), 2);
    EXPECT_EQ(swapIntervalSGI(1), 0);
}

TEST_F(GlvndGlxApi, UnknownConfigsGiveGlxErrors) {
    auto* attribute = lookUp<decltype(glXGetFBConfigAttribSGIX)>("glXGetFBConfigAttribSGIX");
    auto* visualOf = lookUp<decltype(glXGetVisualFromFBConfigSGIX)>("glXGetVisualFromFBConfigSGIX");
    ASSERT_TRUE(attribute && visualOf);
    int bogusObject = 0;
    auto* bogus = reinterpret_cast<GLXFBConfigSGIX>(&bogusObject);
    int value = 0;
    EXPECT_EQ(attribute(display, bogus, GLX_DOUBLEBUFFER, &value), GLX_BAD_VISUAL);
    EXPECT_EQ(visualOf(display, bogus), nullptr);
}

} // namespace
