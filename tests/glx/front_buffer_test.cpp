// The front colour buffer of a double-buffered GLX window, apart from the back (GL 1.5 section 4.2.1,
// GLX 1.4 section 3.3.10): what each holds after glXSwapBuffers (a back-to-front copy that keeps the
// back, as Mesa does), drawing into GL_FRONT and GL_FRONT_AND_BACK, and glReadPixels, glCopyPixels and
// glCopyTexSubImage2D reading GL_FRONT. Runs with LD_LIBRARY_PATH=<build>/lib on a private Xvfb.

// gtest before any X header: Xlib #defines None and Bool, names gtest uses.
#include <gtest/gtest.h>

#include "xvfb_server.h"

#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xutil.h>

#include <cstdint>

namespace {

using swgl::test::XvfbServer;

constexpr int kWidth = 32, kHeight = 32;
constexpr uint32_t kRed = 0xFF0000, kGreen = 0x00FF00, kBlue = 0x0000FF, kYellow = 0xFFFF00;

class GlxFrontBuffer : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_TRUE(server.running());
        display = XOpenDisplay(server.display().c_str());
        ASSERT_NE(display, nullptr);
        int attributes[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_DEPTH_SIZE, 24, None};
        visual = glXChooseVisual(display, DefaultScreen(display), attributes);
        ASSERT_NE(visual, nullptr);
        window = createWindow();
        context = glXCreateContext(display, visual, nullptr, True);
        ASSERT_TRUE(glXMakeCurrent(display, window, context));
    }
    void TearDown() override {
        if (!display) return;
        glXMakeCurrent(display, None, nullptr);
        if (context) glXDestroyContext(display, context);
        if (visual) XFree(visual);
        XCloseDisplay(display);
    }

    Window createWindow() {
        XSetWindowAttributes attributes{};
        attributes.colormap = XCreateColormap(display, DefaultRootWindow(display), visual->visual, AllocNone);
        attributes.event_mask = StructureNotifyMask;
        Window created =
            XCreateWindow(display, DefaultRootWindow(display), 0, 0, kWidth, kHeight, 0, visual->depth,
                          InputOutput, visual->visual, CWColormap | CWEventMask, &attributes);
        XMapWindow(display, created);
        XEvent event;
        do
            XNextEvent(display, &event);
        while (event.type != MapNotify);
        return created;
    }

    // What the X server shows, at GL window coordinates (y up).
    uint32_t shown(int x, int y) {
        XImage* image = XGetImage(display, window, x, kHeight - 1 - y, 1, 1, AllPlanes, ZPixmap);
        if (!image) return 0xDEADBEEF;
        const uint32_t pixel = static_cast<uint32_t>(XGetPixel(image, 0, 0) & 0xFFFFFF);
        XDestroyImage(image);
        return pixel;
    }

    // One pixel of `buffer` through glReadPixels, as 0xRRGGBB.
    static uint32_t read(GLenum buffer, int x, int y) {
        glReadBuffer(buffer);
        unsigned char rgba[4] = {};
        glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        return uint32_t{rgba[0]} << 16 | uint32_t{rgba[1]} << 8 | rgba[2];
    }

    static void clearTo(GLenum buffer, float r, float g, float b) {
        glDrawBuffer(buffer);
        glClearColor(r, g, b, 1);
        glClear(GL_COLOR_BUFFER_BIT);
    }

    static void quad(float x0, float y0, float x1, float y1, float z) {
        glBegin(GL_QUADS);
        glVertex3f(x0, y0, z);
        glVertex3f(x1, y0, z);
        glVertex3f(x1, y1, z);
        glVertex3f(x0, y1, z);
        glEnd();
    }

    XvfbServer server;
    Display* display = nullptr;
    XVisualInfo* visual = nullptr;
    Window window = 0;
    GLXContext context = nullptr;
};

TEST_F(GlxFrontBuffer, SwapCopiesBackToFrontAndBackKeepsItsContent) {
    GLint drawBuffer = 0;
    glGetIntegerv(GL_DRAW_BUFFER, &drawBuffer);
    EXPECT_EQ(drawBuffer, GL_BACK);
    clearTo(GL_BACK, 1, 0, 0);
    EXPECT_EQ(read(GL_FRONT, 5, 5), 0u); // the front is still the fresh surface's
    glXSwapBuffers(display, window);
    EXPECT_EQ(shown(5, 5), kRed);
    EXPECT_EQ(read(GL_FRONT, 5, 5), kRed);
    EXPECT_EQ(read(GL_BACK, 5, 5), kRed); // kept after the swap, as Mesa's back-to-front copy

    clearTo(GL_BACK, 0, 1, 0); // the next frame: the front keeps the last one
    EXPECT_EQ(read(GL_FRONT, 5, 5), kRed);
    EXPECT_EQ(read(GL_BACK, 5, 5), kGreen);
    glFlush(); // nothing drawn into the front: the window keeps the swapped frame
    EXPECT_EQ(shown(5, 5), kRed);
    glXSwapBuffers(display, window);
    EXPECT_EQ(shown(5, 5), kGreen);
    EXPECT_EQ(read(GL_FRONT, 5, 5), kGreen);

    glXSwapBuffers(display, window); // nothing drawn in between: both stay green
    EXPECT_EQ(read(GL_FRONT, 5, 5), kGreen);
    EXPECT_EQ(read(GL_BACK, 5, 5), kGreen);
}

TEST_F(GlxFrontBuffer, PartialDrawAfterSwapKeepsTheRestOfTheBack) {
    clearTo(GL_BACK, 1, 0, 0);
    glXSwapBuffers(display, window);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 8, 8);
    clearTo(GL_BACK, 0, 0, 1);
    glDisable(GL_SCISSOR_TEST);
    EXPECT_EQ(read(GL_BACK, 2, 2), kBlue);
    EXPECT_EQ(read(GL_BACK, 20, 20), kRed);
    EXPECT_EQ(read(GL_FRONT, 2, 2), kRed);

    glXSwapBuffers(display, window);
    glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE); // a masked full clear still keeps blue
    clearTo(GL_BACK, 0, 1, 0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    EXPECT_EQ(read(GL_BACK, 2, 2), 0x00FFFFu);
    EXPECT_EQ(read(GL_BACK, 20, 20), kGreen);
    EXPECT_EQ(read(GL_FRONT, 20, 20), kRed);
}

TEST_F(GlxFrontBuffer, DrawingIntoTheFrontShowsOnFlushAndLeavesTheBack) {
    clearTo(GL_BACK, 0, 0, 1);
    glXSwapBuffers(display, window);
    clearTo(GL_BACK, 1, 0, 0);
    glDrawBuffer(GL_FRONT);
    glColor3f(0, 1, 0);
    quad(-1, -1, 0, 0, 0);         // the lower left quarter
    EXPECT_EQ(shown(4, 4), kBlue); // not yet flushed
    glFlush();
    EXPECT_EQ(shown(4, 4), kGreen);
    EXPECT_EQ(shown(24, 24), kBlue);
    EXPECT_EQ(read(GL_FRONT, 4, 4), kGreen);
    EXPECT_EQ(read(GL_FRONT, 24, 24), kBlue);
    EXPECT_EQ(read(GL_BACK, 4, 4), kRed);

    glDrawBuffer(GL_BACK);
    glXSwapBuffers(display, window); // the back replaces the front drawing
    EXPECT_EQ(shown(4, 4), kRed);
    EXPECT_EQ(read(GL_FRONT, 4, 4), kRed);
}

// Both buffers get every fragment, each blended with its own colour; the one depth buffer tests
// each fragment once: a second quad at the same depth fails GL_LESS in both buffers.
TEST_F(GlxFrontBuffer, FrontAndBackBlendsIntoEachWithOneDepthTest) {
    clearTo(GL_FRONT, 1, 0, 0);
    clearTo(GL_BACK, 0, 0, 1);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDrawBuffer(GL_FRONT_AND_BACK);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor3f(0, 1, 0);
    quad(-1, -1, 1, 1, 0);
    quad(-1, -1, 1, 1, 0); // fails the depth test: nothing changes
    glColor3f(0, 0, 1);
    quad(-1, -1, 0, 0, -0.5f); // nearer: passes in both
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    EXPECT_EQ(read(GL_FRONT, 20, 20), kYellow);
    EXPECT_EQ(read(GL_BACK, 20, 20), 0x00FFFFu);
    EXPECT_EQ(read(GL_FRONT, 4, 4), 0xFFFFFFu);
    EXPECT_EQ(read(GL_BACK, 4, 4), 0x00FFFFu); // blue was there already

    clearTo(GL_FRONT_AND_BACK, 0, 0, 0);
    EXPECT_EQ(read(GL_FRONT, 4, 4), 0u);
    EXPECT_EQ(read(GL_BACK, 4, 4), 0u);
}

TEST_F(GlxFrontBuffer, CopiesReadTheReadBuffer) {
    clearTo(GL_FRONT, 0, 1, 0);
    clearTo(GL_BACK, 1, 0, 0);
    // glCopyPixels from the front's lower left corner to the back's upper right.
    glReadBuffer(GL_FRONT);
    glDrawBuffer(GL_BACK);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, kWidth, 0, kHeight, -1, 1);
    glRasterPos2i(16, 16);
    glCopyPixels(0, 0, 8, 8, GL_COLOR);
    EXPECT_EQ(read(GL_BACK, 20, 20), kGreen);
    EXPECT_EQ(read(GL_BACK, 10, 10), kRed);
    EXPECT_EQ(read(GL_FRONT, 20, 20), kGreen);

    // glCopyTexSubImage2D from either buffer.
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glReadBuffer(GL_FRONT);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 10, 10, 1, 1);
    glReadBuffer(GL_BACK);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 10, 10, 1, 1);
    unsigned char texels[8] = {};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    EXPECT_EQ(texels[0], 0);
    EXPECT_EQ(texels[1], 255); // front: green
    EXPECT_EQ(texels[4], 255); // back: red
    EXPECT_EQ(texels[5], 0);
    glDeleteTextures(1, &texture);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

} // namespace
