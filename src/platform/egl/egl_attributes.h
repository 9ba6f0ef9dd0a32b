#pragma once
// Attribute lists come as EGLint pairs (EGL 1.4 calls, *EXT calls) or EGLAttrib pairs (EGL 1.5
// platform calls); both are read into one form so that each list is parsed by one function.

#include "platform/egl/egl_headers.h"

#include <utility>
#include <vector>

namespace swgl::platform::egl {

using AttributeList = std::vector<std::pair<EGLint, EGLAttrib>>;

template <typename Value> AttributeList readAttributes(const Value* list) {
    AttributeList attributes;
    for (const Value* pair = list; pair && pair[0] != EGL_NONE; pair += 2)
        attributes.emplace_back(static_cast<EGLint>(pair[0]), static_cast<EGLAttrib>(pair[1]));
    return attributes;
}

} // namespace swgl::platform::egl
