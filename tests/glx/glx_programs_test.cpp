// Unmodified mesa-utils programs on our libGL.so.1 (LD_LIBRARY_PATH=<build>/lib), each on its own
// Xvfb: glxinfo must report swgl, glxgears must draw its gears into its window. glxgears animates
// by wall-clock time, so its frames are not comparable pixel for pixel with Mesa's; the test checks
// that the window holds the three gear colours in amounts close to what Mesa's glxgears shows.

// gtest before any X header: Xlib #defines None and Bool, names gtest uses.
#include <gtest/gtest.h>

#include "xvfb_server.h"

#include <X11/Xlib.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

namespace {

using swgl::test::XvfbServer;

const std::string kLibDir = SWGL_LIB_DIR;

std::vector<std::string> environmentFor(const XvfbServer& server, bool ours) {
    std::vector<std::string> environment = {"DISPLAY=" + server.display()};
    if (ours) environment.push_back("LD_LIBRARY_PATH=" + kLibDir);
    return environment;
}

// Pixels where one channel clearly leads: glxgears' red, green and blue gears under its light.
struct GearColours {
    int red = 0, green = 0, blue = 0, background = 0;
};

GearColours classify(const std::vector<uint32_t>& pixels) {
    GearColours counts;
    for (uint32_t pixel : pixels) {
        const int r = (pixel >> 16) & 0xFF, g = (pixel >> 8) & 0xFF, b = pixel & 0xFF;
        if (r + g + b < 24)
            ++counts.background;
        else if (r > g + 30 && r > b + 30)
            ++counts.red;
        else if (g > r + 30 && g > b + 30)
            ++counts.green;
        else if (b > r + 30 && b > g + 30)
            ++counts.blue;
    }
    return counts;
}

// Runs glxgears (line-buffered: it dies by SIGTERM, which would lose a full buffer) for about two seconds and
// captures its window while it runs.
GearColours gearsFrame(const XvfbServer& server, bool ours, std::string* log) {
    swgl::test::BackgroundProgram gears({"stdbuf", "-oL", "glxgears", "-info"}, environmentFor(server, ours));
    Display* display = XOpenDisplay(server.display().c_str());
    GearColours colours;
    if (!display) return colours;
    Window window = None;
    for (int attempt = 0; attempt < 100 && window == None; ++attempt) {
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
        window = swgl::test::findWindowByName(display, "glxgears");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1500)); // several frames in
    int width = 0, height = 0;
    if (window != None) colours = classify(swgl::test::captureWindow(display, window, &width, &height));
    XCloseDisplay(display);
    const int status = gears.stop();
    *log = gears.output();
    // glxgears only ends by a signal: ours (SIGTERM) is success, anything else is a crash.
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "status " << status << "\n" << *log;
    return colours;
}

TEST(GlxPrograms, GlxinfoReportsSwgl) {
    XvfbServer server;
    ASSERT_TRUE(server.running());
    int status = 0;
    const std::string output = swgl::test::runProgram({"glxinfo"}, environmentFor(server, true), 10, &status);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
    EXPECT_NE(output.find("OpenGL vendor string: swgl"), std::string::npos) << output;
    EXPECT_NE(output.find("OpenGL renderer string: swgl"), std::string::npos) << output;
    EXPECT_NE(output.find("client glx vendor string: swgl"), std::string::npos) << output;
    EXPECT_NE(output.find("GLX version: 1.4"), std::string::npos) << output;
    EXPECT_NE(output.find("GLXFBConfigs"), std::string::npos) << output;
}

TEST(GlxPrograms, GlxgearsDrawsGearsLikeMesa) {
    XvfbServer server;
    ASSERT_TRUE(server.running());
    std::string oursLog, mesaLog;
    const GearColours ours = gearsFrame(server, true, &oursLog);
    const GearColours mesa = gearsFrame(server, false, &mesaLog);
    EXPECT_NE(oursLog.find("GL_RENDERER   = swgl"), std::string::npos) << oursLog; // -info: it ran on ours
    EXPECT_EQ(mesaLog.find("GL_RENDERER   = swgl"), std::string::npos) << mesaLog;
    EXPECT_GT(ours.background, 0);
    std::printf("gear pixels red/green/blue: ours %d/%d/%d, Mesa %d/%d/%d\n", ours.red, ours.green, ours.blue,
                mesa.red, mesa.green, mesa.blue);
    // Each gear visible, in an area within 5% of Mesa's (the gears turn, their area barely changes: measured
    // 17202/4733/3613 red/green/blue pixels for ours against 17205/4735/3622 for Mesa 22).
    for (auto [name, our, theirs] :
         {std::tuple{"red", ours.red, mesa.red}, std::tuple{"green", ours.green, mesa.green},
          std::tuple{"blue", ours.blue, mesa.blue}}) {
        EXPECT_GT(our, 500) << name << " gear missing (Mesa: " << theirs << ")";
        if (theirs > 500) {
            EXPECT_NEAR(our, theirs, theirs / 20) << name << " gear area differs from Mesa's";
        }
    }
}

} // namespace
