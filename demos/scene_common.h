// Small helpers every demo scene shares.
#pragma once

#include <GL/gl.h>

#include <cmath>
#include <numbers>

namespace demos {

// gluPerspective without GLU: the frustum whose vertical field of view is fovyDegrees.
inline void setPerspective(double fovyDegrees, double aspect, double zNear, double zFar) {
    const double top = zNear * std::tan(fovyDegrees * std::numbers::pi / 360.0);
    glFrustum(-top * aspect, top * aspect, -top, top, zNear, zFar);
}

} // namespace demos
