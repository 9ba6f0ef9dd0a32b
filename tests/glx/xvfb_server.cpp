#include "xvfb_server.h"

#include <X11/Xutil.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace swgl::test {

namespace {

pid_t spawn(const std::vector<std::string>& argv, const std::vector<std::string>& environment, int outputFd,
            int keepFd) {
    const pid_t pid = fork();
    if (pid != 0) return pid;
    for (const std::string& assignment : environment)
        putenv(const_cast<char*>(assignment.c_str()));
    if (outputFd >= 0) {
        dup2(outputFd, STDOUT_FILENO);
        dup2(outputFd, STDERR_FILENO);
    }
    for (int fd = 3; fd < 256; ++fd)
        if (fd != keepFd) close(fd);
    std::vector<char*> args;
    for (const std::string& arg : argv)
        args.push_back(const_cast<char*>(arg.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
}

// Waits up to `seconds` for `pid`, then sends SIGTERM and reaps it.
int reap(pid_t pid, double seconds) {
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
        if (waitpid(pid, &status, WNOHANG) == pid) return status;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(pid, SIGTERM);
    waitpid(pid, &status, 0);
    return status;
}

} // namespace

XvfbServer::XvfbServer(int width, int height) {
    int pipeFds[2];
    if (pipe(pipeFds) != 0) return;
    const std::string screen = std::to_string(width) + "x" + std::to_string(height) + "x24";
    const int devNull = open("/dev/null", O_WRONLY);
    pid_ =
        spawn({"Xvfb", "-displayfd", std::to_string(pipeFds[1]), "-screen", "0", screen, "-nolisten", "tcp"},
              {}, devNull, pipeFds[1]);
    close(devNull);
    close(pipeFds[1]);
    // Xvfb writes the display number and a newline once it accepts connections.
    char buffer[32] = {};
    size_t length = 0;
    while (length < sizeof buffer - 1) {
        const ssize_t got = read(pipeFds[0], buffer + length, 1);
        if (got <= 0 || buffer[length] == '\n') break;
        ++length;
    }
    close(pipeFds[0]);
    buffer[length] = 0;
    if (length > 0) display_ = std::string(":") + buffer;
}

XvfbServer::~XvfbServer() {
    if (pid_ > 0) reap(pid_, 0);
}

BackgroundProgram::BackgroundProgram(const std::vector<std::string>& argv,
                                     const std::vector<std::string>& environment) {
    char path[] = "/tmp/swgl-glx-test-XXXXXX";
    const int fd = mkstemp(path);
    logPath_ = path;
    pid_ = spawn(argv, environment, fd, -1);
    close(fd);
}

BackgroundProgram::~BackgroundProgram() {
    stop();
    std::remove(logPath_.c_str());
}

int BackgroundProgram::stop(double seconds) {
    if (pid_ > 0) {
        status_ = reap(pid_, seconds);
        pid_ = -1;
    }
    return status_;
}

std::string BackgroundProgram::output() const {
    std::ifstream file(logPath_);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

std::string runProgram(const std::vector<std::string>& argv, const std::vector<std::string>& environment,
                       double seconds, int* status) {
    BackgroundProgram program(argv, environment);
    const int result = program.stop(seconds);
    if (status) *status = result;
    return program.output();
}

Window findWindowByName(Display* display, const std::string& name) {
    Window root, parent, *children = nullptr;
    unsigned int count = 0;
    Window found = None;
    if (!XQueryTree(display, DefaultRootWindow(display), &root, &parent, &children, &count)) return None;
    for (unsigned int i = 0; i < count && found == None; ++i) {
        char* windowName = nullptr;
        if (XFetchName(display, children[i], &windowName) && windowName) {
            if (name == windowName) found = children[i];
            XFree(windowName);
        }
    }
    if (children) XFree(children);
    return found;
}

std::vector<uint32_t> captureWindow(Display* display, Window window, int* width, int* height) {
    XWindowAttributes attributes;
    if (!XGetWindowAttributes(display, window, &attributes)) return {};
    XImage* image = XGetImage(display, window, 0, 0, attributes.width, attributes.height, AllPlanes, ZPixmap);
    if (!image) return {};
    *width = attributes.width;
    *height = attributes.height;
    std::vector<uint32_t> pixels(static_cast<size_t>(*width) * *height);
    for (int y = 0; y < *height; ++y)
        for (int x = 0; x < *width; ++x)
            pixels[static_cast<size_t>(y) * *width + x] =
                static_cast<uint32_t>(XGetPixel(image, x, y) & 0xFFFFFF);
    XDestroyImage(image);
    return pixels;
}

Window firstMappedWindow(Display* display) {
    Window root, parent, *children = nullptr;
    unsigned int count = 0;
    Window found = None;
    if (!XQueryTree(display, DefaultRootWindow(display), &root, &parent, &children, &count)) return None;
    for (unsigned int i = 0; i < count && found == None; ++i) {
        XWindowAttributes attributes;
        if (XGetWindowAttributes(display, children[i], &attributes) && attributes.map_state == IsViewable)
            found = children[i];
    }
    if (children) XFree(children);
    return found;
}

} // namespace swgl::test
