// What the GLFW demos share: the command line (--frames, --screenshot), opening the window, the frame
// loop with the frame time in the title, and the screenshot of the last frame.
#pragma once

#include <GLFW/glfw3.h>

#include <functional>
#include <optional>
#include <string>

namespace demos {

// The exit status when no window could be opened (no display, or no usable GLX): CTest's SKIP code.
constexpr int kExitNoWindow = 77;

struct RunOptions {
    int frames = 0; // 0: run until the window is closed
    std::string screenshotPath;
};

// Parses --frames N and --screenshot FILE; prints usage and returns nothing on a bad command line.
std::optional<RunOptions> parseRunOptions(int argc, char** argv, const char* usageExtra = "");

struct FrameLoop {
    // Draws one frame into the framebuffer size given; stepSeconds is the time since the previous frame
    // (a fixed 1/60 s in --frames runs, so that their screenshots do not depend on the machine's speed).
    std::function<void(int width, int height, double stepSeconds)> drawFrame;
    // The window title before the frame time, asked for each time the title is refreshed.
    std::function<std::string()> title;
};

// Opens a window with a depth buffer (prints why and returns nullptr when it cannot).
GLFWwindow* openWindow(const char* title, int width, int height);

// Runs the loop until the window closes or options.frames have been drawn, then writes the screenshot of
// the last frame if asked. Returns the process exit status. The window and its context stay open.
int runFrameLoop(GLFWwindow* window, const RunOptions& options, const FrameLoop& loop);

// Destroys the window (and its GL context) and ends GLFW.
void closeWindow(GLFWwindow* window);

} // namespace demos
