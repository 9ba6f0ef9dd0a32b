// An interactive look at swgl's fixed-function lighting: shading models (including GL_PHONG_WIN), eight
// lights, a movable spotlight, the classic material presets, and the light-model switches.
// Usage: lighting_explorer [--frames N] [--screenshot FILE.png]

#include "glfw_app.h"
#include "materials.h"
#include "scene_lighting.h"

#include <cstdio>
#include <memory>

namespace {

constexpr float kSpotStep = 0.25f;
constexpr float kSpinDegreesPerSecond = 30;

const char kHelp[] = "lighting explorer keys:\n"
                     "  S        cycle shading: flat / Gouraud / Phong (GL_PHONG_WIN)\n"
                     "  F1-F3    flat / Gouraud / Phong\n"
                     "  1-8      toggle lights 0-7 (1 is the spotlight)\n"
                     "  arrows   move the spotlight\n"
                     "  M / N    next / previous material preset\n"
                     "  L        local viewer      T  two-sided lighting\n"
                     "  F        fog               H  half-vector / reflection-vector specular\n"
                     "  Space    spin on/off       Esc quit\n";

struct ExplorerState {
    demos::LightingOptions scene;
    bool spinning = true;
};

demos::Shading nextShading(demos::Shading shading) {
    switch (shading) {
    case demos::Shading::Flat:
        return demos::Shading::Gouraud;
    case demos::Shading::Gouraud:
        return demos::Shading::Phong;
    default:
        return demos::Shading::Flat;
    }
}

void stepMaterial(demos::LightingOptions& scene, int step) {
    const int count = int(demos::materialPresets().size());
    scene.materialIndex = (scene.materialIndex + step + count) % count;
}

// Keys that change the lighting options; returns false for any other key.
bool applyKey(demos::LightingOptions& scene, int key) {
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_8) {
        bool& on = scene.lightOn[key - GLFW_KEY_1];
        on = !on;
        return true;
    }
    switch (key) {
    case GLFW_KEY_S:
        scene.shading = nextShading(scene.shading);
        break;
    case GLFW_KEY_F1:
        scene.shading = demos::Shading::Flat;
        break;
    case GLFW_KEY_F2:
        scene.shading = demos::Shading::Gouraud;
        break;
    case GLFW_KEY_F3:
        scene.shading = demos::Shading::Phong;
        break;
    case GLFW_KEY_LEFT:
        scene.spotX -= kSpotStep;
        break;
    case GLFW_KEY_RIGHT:
        scene.spotX += kSpotStep;
        break;
    case GLFW_KEY_UP:
        scene.spotZ -= kSpotStep;
        break;
    case GLFW_KEY_DOWN:
        scene.spotZ += kSpotStep;
        break;
    case GLFW_KEY_M:
        stepMaterial(scene, +1);
        break;
    case GLFW_KEY_N:
        stepMaterial(scene, -1);
        break;
    case GLFW_KEY_L:
        scene.localViewer = !scene.localViewer;
        break;
    case GLFW_KEY_T:
        scene.twoSided = !scene.twoSided;
        break;
    case GLFW_KEY_F:
        scene.fog = !scene.fog;
        break;
    case GLFW_KEY_H:
        scene.halfVectorSpecular = !scene.halfVectorSpecular;
        break;
    default:
        return false;
    }
    return true;
}

void onKey(GLFWwindow* window, int key, int, int action, int) {
    if (action == GLFW_RELEASE) return;
    auto& state = *static_cast<ExplorerState*>(glfwGetWindowUserPointer(window));
    if (applyKey(state.scene, key)) return;
    if (key == GLFW_KEY_SPACE) state.spinning = !state.spinning;
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, GLFW_TRUE);
}

} // namespace

int main(int argc, char** argv) {
    const auto options = demos::parseRunOptions(argc, argv);
    if (!options) return 2;
    GLFWwindow* window = demos::openWindow("swgl lighting explorer", 800, 600);
    if (!window) return demos::kExitNoWindow;
    std::fputs(kHelp, stdout);

    ExplorerState state;
    glfwSetWindowUserPointer(window, &state);
    glfwSetKeyCallback(window, onKey);
    auto scene = std::make_unique<demos::LightingScene>();
    const demos::FrameLoop loop{
        [&](int width, int height, double stepSeconds) {
            if (state.spinning) state.scene.spinDegrees += float(kSpinDegreesPerSecond * stepSeconds);
            scene->draw(state.scene, width, height);
        },
        [&] { return "swgl lighting explorer: " + demos::describe(state.scene); },
    };
    const int status = demos::runFrameLoop(window, *options, loop);
    scene.reset(); // its display lists belong to the window's context
    demos::closeWindow(window);
    return status;
}
