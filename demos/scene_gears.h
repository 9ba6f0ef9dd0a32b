// Three meshing gears, lit and flat-shaded, each compiled once into a display list.
#pragma once

#include <GL/gl.h>

namespace demos {

class GearsScene {
  public:
    GearsScene(); // needs a current GL context
    ~GearsScene();
    GearsScene(const GearsScene&) = delete;
    GearsScene& operator=(const GearsScene&) = delete;

    // Clears and draws the gears with the driving gear turned by angleDegrees, seen tilted by
    // viewTiltDegrees about x and viewTurnDegrees about y.
    void draw(float angleDegrees, int width, int height, float viewTiltDegrees = 20,
              float viewTurnDegrees = 30) const;

  private:
    GLuint lists_[3] = {};
};

} // namespace demos
