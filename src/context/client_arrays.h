#pragma once
// Client-side vertex array state (GL 1.5 section 2.8, table 6.7). Client state: never compiled into
// display lists and not part of the server's attribute groups.

#include "context/buffer_objects.h"

#include <GL/gl.h>

namespace swgl::context {

constexpr int kMaxTextureUnits = 1; // GL_MAX_TEXTURE_UNITS: one unit so far

struct ArrayBinding {
    bool enabled = false;
    GLint size = 4;
    GLenum type = GL_FLOAT;
    GLsizei stride = 0;            // as given; 0 means tightly packed
    const void* pointer = nullptr; // an offset into `buffer` when it names one (GL 1.5 section 2.9.1)
    BufferBinding buffer;          // GL_ARRAY_BUFFER when the pointer was given
};

struct ClientArrayState {
    ArrayBinding vertex{false, 4, GL_FLOAT, 0, nullptr, {}};
    ArrayBinding color{false, 4, GL_FLOAT, 0, nullptr, {}};
    ArrayBinding normal{false, 3, GL_FLOAT, 0, nullptr, {}};
    ArrayBinding texCoord{false, 4, GL_FLOAT, 0, nullptr, {}};
    ArrayBinding edgeFlag{false, 1, GL_BOOL, 0, nullptr, {}};
    ArrayBinding index{false, 1, GL_FLOAT, 0, nullptr, {}};
    ArrayBinding secondaryColor{false, 3, GL_FLOAT, 0, nullptr, {}}; // GL 1.4
    ArrayBinding fogCoord{false, 1, GL_FLOAT, 0, nullptr, {}};       // GL 1.4
    // glClientActiveTexture: the unit whose texture coordinate array the array commands address.
    GLenum clientActiveTexture = GL_TEXTURE0;
    // GL_ARRAY_BUFFER and GL_ELEMENT_ARRAY_BUFFER (table 6.8: in the vertex-array attribute group).
    BufferBinding arrayBuffer;
    BufferBinding elementArrayBuffer;
};

} // namespace swgl::context
