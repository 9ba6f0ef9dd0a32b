// Unmodified xscreensaver-gl hacks (Debian's 6.06 uses EGL, not GLX) on our libEGL.so.1, libGL.so.1
// and libOpenGL.so.0 through LD_LIBRARY_PATH, each on its own Xvfb: the hack must load our library
// (LD_DEBUG=libs shows which libswgl.so.0 it initialised), keep running for about three seconds
// without crashing, and leave a window that is not one flat colour.

// gtest before any X header: Xlib #defines None and Bool, names gtest uses.
#include <gtest/gtest.h>

#include "xvfb_server.h"

#include <X11/Xlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <set>
#include <string>
#include <thread>

namespace {

const std::string kLibDir = SWGL_LIB_DIR;
const std::string kHackDir = "/usr/libexec/xscreensaver/";

struct HackRun {
    int status = -1;
    std::string log;
    size_t distinctColours = 0;
    int width = 0, height = 0;
};

// Starts the hack in a window smaller than the screen (XGetImage needs it all on screen), captures
// its window after `seconds`, then stops it. A capture of fewer than kDrawnColours colours is taken
// again a second later, up to two more times: under a loaded test run (piglit beside it, LD_DEBUG
// output) a hack has been seen to show its first frame later than three seconds in.
constexpr size_t kDrawnColours = 9;
HackRun runHack(const std::string& hack, double seconds) {
    swgl::test::XvfbServer server(640, 480);
    HackRun run;
    if (!server.running()) return run;
    swgl::test::BackgroundProgram program(
        {kHackDir + hack, "-window", "-geometry", "320x240+0+0"},
        {"DISPLAY=" + server.display(), "LD_LIBRARY_PATH=" + kLibDir, "LD_DEBUG=libs"});
    Display* display = XOpenDisplay(server.display().c_str());
    if (display) {
        std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
        for (int capture = 0; capture < 3 && run.distinctColours < kDrawnColours; ++capture) {
            if (capture > 0) std::this_thread::sleep_for(std::chrono::seconds(1));
            if (Window window = swgl::test::firstMappedWindow(display); window != None) {
                const std::vector<uint32_t> pixels =
                    swgl::test::captureWindow(display, window, &run.width, &run.height);
                run.distinctColours = std::set<uint32_t>(pixels.begin(), pixels.end()).size();
            }
        }
        XCloseDisplay(display);
    }
    run.status = program.stop();
    run.log = program.output();
    return run;
}

class XscreensaverHack : public ::testing::TestWithParam<const char*> {};

TEST_P(XscreensaverHack, RunsOnOursAndDraws) {
    const std::string hack = GetParam();
    if (access((kHackDir + hack).c_str(), X_OK) != 0)
        GTEST_SKIP() << hack << " not installed (xscreensaver-gl)";
    const HackRun run = runHack(hack, 3.0);
    // LD_DEBUG=libs names every library it initialises: ours must be the one.
    EXPECT_NE(run.log.find("calling init: " + kLibDir + "/libswgl.so.0"), std::string::npos)
        << hack << " did not load our library";
    // Still running after three seconds: stopped by our SIGTERM, not by a crash or an exit.
    EXPECT_TRUE(WIFSIGNALED(run.status) && WTERMSIG(run.status) == SIGTERM)
        << hack << " status " << run.status << "\n"
        << run.log.substr(run.log.size() > 4000 ? run.log.size() - 4000 : 0);
    EXPECT_EQ(run.width, 320);
    EXPECT_GE(run.distinctColours, kDrawnColours) << hack << " window is blank";
    std::printf("%s: %zu distinct colours in its %dx%d window\n", hack.c_str(), run.distinctColours,
                run.width, run.height);
}

// Fixed-function hacks of different kinds: lit display lists, textures, GLU quadrics.
INSTANTIATE_TEST_SUITE_P(Hacks, XscreensaverHack,
                         ::testing::Values("gears", "pipes", "superquadrics", "morph3d"));

} // namespace
