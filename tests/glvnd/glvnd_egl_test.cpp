// Unmodified EGL programs through the SYSTEM's glvnd libEGL.so.1, told to use only our vendor file
// (__EGL_VENDOR_LIBRARY_FILENAMES = the build tree's JSON, no LD_LIBRARY_PATH at all), each on its own
// Xvfb: eglinfo and the xscreensaver-gl hack gears (Debian's 6.06 hacks use EGL). LD_DEBUG=libs shows
// glvnd's libEGL.so.1 from the system, our vendor library and core from the build tree, no Mesa vendor.

// gtest before any X header: Xlib #defines None and Bool, names gtest uses.
#include <gtest/gtest.h>

#include "loaded_libraries.h"
#include "xvfb_server.h"

#include <X11/Xlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <set>
#include <thread>

namespace {

using swgl::test::canonicalFolder;
using swgl::test::folderOf;
using swgl::test::XvfbServer;

std::vector<std::string> glvndEnvironment(const XvfbServer& server) {
    return {"DISPLAY=" + server.display(), "__EGL_VENDOR_LIBRARY_FILENAMES=" SWGL_EGL_VENDOR_JSON,
            "LD_LIBRARY_PATH=", "LD_DEBUG=libs"};
}

void expectDrawnByOurVendor(const std::string& log) {
    const auto libraries = swgl::test::initialisedLibraries(log);
    const std::string systemLibEGL = folderOf(libraries, "libEGL.so.1");
    EXPECT_FALSE(systemLibEGL.empty()) << log;
    EXPECT_NE(systemLibEGL, canonicalFolder(SWGL_LIB_DIR)) << "our own libEGL.so.1 ran, not glvnd's";
    EXPECT_EQ(folderOf(libraries, "libEGL_swgl.so.0"), canonicalFolder(SWGL_GLVND_DIR));
    EXPECT_EQ(folderOf(libraries, "libswgl.so.0"), canonicalFolder(SWGL_LIB_DIR));
    EXPECT_EQ(folderOf(libraries, "libEGL_mesa.so.0"), "") << "Mesa's vendor library was loaded";
}

TEST(GlvndEgl, EglinfoReportsSwglThroughTheSystemLibEGL) {
    XvfbServer server;
    ASSERT_TRUE(server.running());
    int status = 0;
    const std::string output = swgl::test::runProgram({"eglinfo"}, glvndEnvironment(server), 10, &status);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
    const size_t x11 = output.find("X11 platform:");
    ASSERT_NE(x11, std::string::npos) << output;
    EXPECT_NE(output.find("EGL vendor string: swgl", x11), std::string::npos) << output;
    EXPECT_NE(output.find("EGL client APIs: OpenGL", x11), std::string::npos) << output;
    expectDrawnByOurVendor(output);
}

// The colours in the hack's window, captured up to three times a second apart until it shows a drawn frame
// (tests/egl saw first frames later than three seconds in under load).
size_t distinctColoursOfHack(Display* display) {
    constexpr size_t kDrawnColours = 9;
    size_t colours = 0;
    for (int capture = 0; capture < 4 && colours < kDrawnColours; ++capture) {
        std::this_thread::sleep_for(std::chrono::seconds(1));
        if (Window window = swgl::test::firstMappedWindow(display); window != None) {
            int width = 0, height = 0;
            const std::vector<uint32_t> pixels = swgl::test::captureWindow(display, window, &width, &height);
            colours = std::set<uint32_t>(pixels.begin(), pixels.end()).size();
        }
    }
    return colours;
}

TEST(GlvndEgl, XscreensaverGearsDrawsThroughTheSystemLibEGL) {
    const std::string hack = "/usr/libexec/xscreensaver/gears";
    if (access(hack.c_str(), X_OK) != 0) GTEST_SKIP() << hack << " not installed (xscreensaver-gl)";
    XvfbServer server;
    ASSERT_TRUE(server.running());
    swgl::test::BackgroundProgram program({hack, "-window", "-geometry", "320x240+0+0"},
                                          glvndEnvironment(server));
    Display* display = XOpenDisplay(server.display().c_str());
    ASSERT_NE(display, nullptr);
    const size_t colours = distinctColoursOfHack(display);
    XCloseDisplay(display);
    const int status = program.stop();
    const std::string log = program.output();
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "status " << status;
    EXPECT_GE(colours, 9u) << "the hack's window is blank";
    expectDrawnByOurVendor(log);
}

} // namespace
