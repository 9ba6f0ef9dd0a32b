// The lighting explorer's scene: a floor, two spheres, a torus and an open tube under up to eight lights,
// drawn the same way in the GLFW explorer and in the headless renders.
#pragma once

#include <GL/gl.h>

#include <array>
#include <string>

namespace demos {

enum class Shading { Flat, Gouraud, Phong };

const char* shadingName(Shading shading);

constexpr int kLightCount = 8;

// Everything the explorer's keys change. The defaults are the explorer's start-up state.
struct LightingOptions {
    Shading shading = Shading::Phong;
    std::array<bool, kLightCount> lightOn = {true, true, true, false, false, false, false, false};
    float spotX = 0.0f, spotZ = 0.6f; // where light 0, the spotlight above the floor, hangs
    int materialIndex = 0;            // into materialPresets()
    bool localViewer = false;
    bool twoSided = true;
    bool fog = false;
    bool halfVectorSpecular = true; // false: the reflection-vector (Phong) specular term
    float spinDegrees = 0.0f;       // turns the torus and the tube
};

// A one-line summary for a window title.
std::string describe(const LightingOptions& options);

// Owns the display lists of the scene's shapes; needs a current GL context for its lifetime.
class LightingScene {
  public:
    LightingScene();
    ~LightingScene();
    LightingScene(const LightingScene&) = delete;
    LightingScene& operator=(const LightingScene&) = delete;

    // Clears and draws one frame into a width x height viewport.
    void draw(const LightingOptions& options, int width, int height) const;

  private:
    GLuint floorList_ = 0, sphereList_ = 0, torusList_ = 0, tubeList_ = 0;
};

} // namespace demos
