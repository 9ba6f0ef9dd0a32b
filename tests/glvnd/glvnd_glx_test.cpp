// Unmodified mesa-utils programs through the SYSTEM's glvnd libGL.so.1, told to use our GLX vendor
// library (__GLX_VENDOR_LIBRARY_NAME=swgl, LD_LIBRARY_PATH = the folder of libGLX_swgl.so.0 alone), each
// on its own Xvfb. LD_DEBUG=libs shows which libraries ran: glvnd's libGL.so.1 and libGLX.so.0 from the
// system, our vendor library and core from the build tree, and no Mesa vendor; GL_RENDERER says swgl.

// gtest before any X header: Xlib #defines None and Bool, names gtest uses.
#include <gtest/gtest.h>

#include "loaded_libraries.h"
#include "xvfb_server.h"

#include <X11/Xlib.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>

namespace {

using swgl::test::canonicalFolder;
using swgl::test::folderOf;
using swgl::test::XvfbServer;

std::vector<std::string> glvndEnvironment(const XvfbServer& server) {
    return {"DISPLAY=" + server.display(), "__GLX_VENDOR_LIBRARY_NAME=swgl",
            "LD_LIBRARY_PATH=" SWGL_GLVND_DIR, "LD_DEBUG=libs"};
}

// glvnd's dispatcher from the system, our vendor and core from the build tree, and no other GLX vendor.
void expectDrawnByOurVendor(const std::string& log) {
    const auto libraries = swgl::test::initialisedLibraries(log);
    const std::string systemLibGL = folderOf(libraries, "libGL.so.1");
    EXPECT_FALSE(systemLibGL.empty()) << log;
    EXPECT_NE(systemLibGL, canonicalFolder(SWGL_LIB_DIR)) << "our own libGL.so.1 ran, not glvnd's";
    EXPECT_EQ(folderOf(libraries, "libGLX.so.0"), systemLibGL) << "glvnd's libGLX.so.0 beside libGL.so.1";
    EXPECT_EQ(folderOf(libraries, "libGLX_swgl.so.0"), canonicalFolder(SWGL_GLVND_DIR));
    EXPECT_EQ(folderOf(libraries, "libswgl.so.0"), canonicalFolder(SWGL_LIB_DIR));
    EXPECT_EQ(folderOf(libraries, "libGLX_mesa.so.0"), "") << "Mesa's vendor library was loaded";
}

TEST(GlvndGlx, GlxinfoReportsSwglThroughTheSystemLibGL) {
    XvfbServer server;
    ASSERT_TRUE(server.running());
    int status = 0;
    const std::string output =
        swgl::test::runProgram({"glxinfo", "-B"}, glvndEnvironment(server), 10, &status);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
    EXPECT_NE(output.find("OpenGL vendor string: swgl"), std::string::npos) << output;
    EXPECT_NE(output.find("OpenGL renderer string: swgl"), std::string::npos) << output;
    EXPECT_NE(output.find("direct rendering: Yes"), std::string::npos) << output;
    expectDrawnByOurVendor(output);
}

// Pixels where one channel clearly leads: glxgears' red, green and blue gears under its light.
struct GearPixels {
    int red = 0, green = 0, blue = 0;
};

GearPixels countGears(const std::vector<uint32_t>& pixels) {
    GearPixels counts;
    for (uint32_t pixel : pixels) {
        const int r = (pixel >> 16) & 0xFF, g = (pixel >> 8) & 0xFF, b = pixel & 0xFF;
        counts.red += r > g + 30 && r > b + 30;
        counts.green += g > r + 30 && g > b + 30;
        counts.blue += b > r + 30 && b > g + 30;
    }
    return counts;
}

// glxgears (line-buffered: it ends by our SIGTERM) for about a second and a half, its window captured.
TEST(GlvndGlx, GlxgearsDrawsThroughTheSystemLibGL) {
    XvfbServer server;
    ASSERT_TRUE(server.running());
    swgl::test::BackgroundProgram gears({"stdbuf", "-oL", "glxgears", "-info"}, glvndEnvironment(server));
    Display* display = XOpenDisplay(server.display().c_str());
    ASSERT_NE(display, nullptr);
    Window window = None;
    for (int attempt = 0; attempt < 100 && window == None; ++attempt) {
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
        window = swgl::test::findWindowByName(display, "glxgears");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1500)); // several frames in
    int width = 0, height = 0;
    const GearPixels gearPixels =
        window != None ? countGears(swgl::test::captureWindow(display, window, &width, &height))
                       : GearPixels{};
    XCloseDisplay(display);
    const int status = gears.stop();
    const std::string log = gears.output();
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "status " << status;
    EXPECT_NE(log.find("GL_RENDERER   = swgl"), std::string::npos) << log;
    // Each gear covers thousands of pixels in the 300x300 window (tests/glx measures 17202/4733/3613).
    EXPECT_GT(gearPixels.red, 500);
    EXPECT_GT(gearPixels.green, 500);
    EXPECT_GT(gearPixels.blue, 500);
    expectDrawnByOurVendor(log);
}

} // namespace
