#pragma once
// Enum-valued parameters given as floats (glFogf(GL_FOG_MODE, ...), glTexGenf, glTexParameterf).
// Converting a float outside an integer type's range is undefined in C++ (found by tests/fuzz: a
// NaN or -1.8e9 fog mode); on x86 4294969344.0f came out as GL_EXP. Every GL enum is below 65536, so
// anything else (NaN included) is GL_NONE, which no enum parameter accepts: GL_INVALID_ENUM.

#include <GL/gl.h>

namespace swgl::api {

inline GLenum enumParameter(float value) {
    const bool inEnumRange = value >= 0.0f && value < 65536.0f; // false for NaN
    return inEnumRange ? static_cast<GLenum>(value) : GL_NONE;
}

} // namespace swgl::api
