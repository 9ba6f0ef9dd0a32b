// Three meshing gears, turning, in a GLFW window. Arrow keys tilt and turn the view; Space pauses.
// Usage: gears [--frames N] [--screenshot FILE.png]

#include "glfw_app.h"
#include "scene_gears.h"

#include <cstdio>
#include <memory>

namespace {

constexpr float kDegreesPerSecond = 70;

struct GearsView {
    float tiltDegrees = 20, turnDegrees = 30;
    float angleDegrees = 0;
    bool paused = false;
};

void onKey(GLFWwindow* window, int key, int, int action, int) {
    if (action == GLFW_RELEASE) return;
    auto& view = *static_cast<GearsView*>(glfwGetWindowUserPointer(window));
    switch (key) {
    case GLFW_KEY_ESCAPE:
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        break;
    case GLFW_KEY_UP:
        view.tiltDegrees += 5;
        break;
    case GLFW_KEY_DOWN:
        view.tiltDegrees -= 5;
        break;
    case GLFW_KEY_LEFT:
        view.turnDegrees += 5;
        break;
    case GLFW_KEY_RIGHT:
        view.turnDegrees -= 5;
        break;
    case GLFW_KEY_SPACE:
        view.paused = !view.paused;
        break;
    default:
        break;
    }
}

} // namespace

int main(int argc, char** argv) {
    const auto options = demos::parseRunOptions(argc, argv);
    if (!options) return 2;
    GLFWwindow* window = demos::openWindow("swgl gears", 640, 480);
    if (!window) return demos::kExitNoWindow;
    std::printf("gears: arrows tilt/turn the view, Space pauses, Esc quits\n");

    GearsView view;
    glfwSetWindowUserPointer(window, &view);
    glfwSetKeyCallback(window, onKey);
    auto scene = std::make_unique<demos::GearsScene>();
    const demos::FrameLoop loop{
        [&](int width, int height, double stepSeconds) {
            if (!view.paused) view.angleDegrees += float(kDegreesPerSecond * stepSeconds);
            scene->draw(view.angleDegrees, width, height, view.tiltDegrees, view.turnDegrees);
        },
        [] { return std::string("swgl gears"); },
    };
    const int status = demos::runFrameLoop(window, *options, loop);
    scene.reset(); // its display lists belong to the window's context
    demos::closeWindow(window);
    return status;
}
