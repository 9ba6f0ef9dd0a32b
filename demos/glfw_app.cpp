#include "glfw_app.h"

#include "png_image.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace demos {

namespace {

void printGlfwError(int code, const char* description) {
    std::fprintf(stderr, "GLFW error 0x%x: %s\n", code, description);
}

// The demos call gl* directly, and those calls resolve to libswgl. If GLFW loaded some other
// libGL.so.1, its context is not ours and nothing would draw: say so instead of showing black frames.
bool contextIsOurs() {
    const GLubyte* renderer = glGetString(GL_RENDERER);
    if (renderer) return true;
    std::fprintf(stderr, "The window's GL context is not swgl's: GLFW loaded another libGL.so.1.\n"
                         "Run with LD_LIBRARY_PATH=<build>/lib so that GLFW finds ours.\n");
    return false;
}

void refreshTitle(GLFWwindow* window, const FrameLoop& loop, double millisecondsPerFrame) {
    char timing[64];
    std::snprintf(timing, sizeof timing, " — %.1f ms/frame", millisecondsPerFrame);
    glfwSetWindowTitle(window, (loop.title() + timing).c_str());
}

} // namespace

std::optional<RunOptions> parseRunOptions(int argc, char** argv, const char* usageExtra) {
    RunOptions options;
    for (int i = 1; i < argc; ++i) {
        const bool hasValue = i + 1 < argc;
        if (std::strcmp(argv[i], "--frames") == 0 && hasValue) {
            options.frames = std::atoi(argv[++i]);
        } else if (std::strcmp(argv[i], "--screenshot") == 0 && hasValue) {
            options.screenshotPath = argv[++i];
        } else {
            std::fprintf(stderr, "usage: %s [--frames N] [--screenshot FILE.png]%s\n", argv[0], usageExtra);
            return std::nullopt;
        }
    }
    if (options.frames < 0) options.frames = 0;
    return options;
}

GLFWwindow* openWindow(const char* title, int width, int height) {
    glfwSetErrorCallback(printGlfwError);
    if (!glfwInit()) {
        std::fprintf(stderr, "glfwInit failed: no X display?\n");
        return nullptr;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 1);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    GLFWwindow* window = glfwCreateWindow(width, height, title, nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "glfwCreateWindow failed: no GLX context (is libGL.so.1 swgl's, with GLX?)\n");
        glfwTerminate();
        return nullptr;
    }
    glfwMakeContextCurrent(window);
    if (!contextIsOurs()) {
        glfwDestroyWindow(window);
        glfwTerminate();
        return nullptr;
    }
    glfwSwapInterval(0); // measure our frame time, not the display's refresh
    return window;
}

int runFrameLoop(GLFWwindow* window, const RunOptions& options, const FrameLoop& loop) {
    constexpr double kFixedStep = 1.0 / 60;
    double previous = glfwGetTime(), windowStart = previous;
    int framesInWindow = 0;
    int status = 0;
    for (int frame = 0; !glfwWindowShouldClose(window); ++frame) {
        int width = 0, height = 0;
        glfwGetFramebufferSize(window, &width, &height);
        const double now = glfwGetTime();
        const double step = options.frames > 0 ? kFixedStep : now - previous;
        previous = now;
        if (width > 0 && height > 0) loop.drawFrame(width, height, step);
        const bool last = options.frames > 0 && frame + 1 >= options.frames;
        if (last && !options.screenshotPath.empty()) {
            // Read before the swap: a double-buffered window reads GL_BACK by default, the frame just drawn.
            if (saveFramebufferPng(options.screenshotPath, width, height))
                std::printf("%s\n", options.screenshotPath.c_str());
            else
                status = 1;
        }
        glfwSwapBuffers(window);
        glfwPollEvents();
        ++framesInWindow;
        const double end = glfwGetTime();
        if (end - windowStart >= 0.5 || last) { // a half-second average is readable; one frame flickers
            refreshTitle(window, loop, 1000.0 * (end - windowStart) / framesInWindow);
            windowStart = end;
            framesInWindow = 0;
        }
        if (last) break;
    }
    return status;
}

void closeWindow(GLFWwindow* window) {
    glfwDestroyWindow(window);
    glfwTerminate();
}

} // namespace demos
