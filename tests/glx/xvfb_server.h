#pragma once
// A private Xvfb for one test: started on a free display number (Xvfb -displayfd picks it and tells
// us), stopped, and only that one, when the object goes. Also runs programs against it.

#include <X11/Xlib.h>

#include <cstdint>
#include <string>
#include <sys/types.h>
#include <vector>

namespace swgl::test {

class XvfbServer {
  public:
    XvfbServer(int width = 640, int height = 480);
    ~XvfbServer();
    XvfbServer(const XvfbServer&) = delete;
    XvfbServer& operator=(const XvfbServer&) = delete;

    bool running() const { return pid_ > 0 && !display_.empty(); }
    const std::string& display() const { return display_; } // ":N"

  private:
    pid_t pid_ = -1;
    std::string display_;
};

// A program started in the background with extra environment variables; its stdout and stderr go to
// a temporary file, read by output(). Killed with SIGTERM by stop() or when the object goes.
class BackgroundProgram {
  public:
    BackgroundProgram(const std::vector<std::string>& argv, const std::vector<std::string>& environment);
    ~BackgroundProgram();
    // Waits for the program to end (up to `seconds`, then SIGTERM); returns its wait status.
    int stop(double seconds = 0);
    std::string output() const;

  private:
    pid_t pid_ = -1;
    std::string logPath_;
    int status_ = -1;
};

// Runs a program to its end (killed after `seconds`) and returns its output; `status` gets the wait status.
std::string runProgram(const std::vector<std::string>& argv, const std::vector<std::string>& environment,
                       double seconds, int* status);

// The top-level window called `name` (WM_NAME) under the root, or None.
Window findWindowByName(Display* display, const std::string& name);

// The first mapped (viewable) top-level window under the root, or None: a program's own window where
// the server is the test's alone.
Window firstMappedWindow(Display* display);

// The window's pixels as 0xRRGGBB, row by row from the top.
std::vector<uint32_t> captureWindow(Display* display, Window window, int* width, int* height);

} // namespace swgl::test
