#pragma once
// Out of memory (GL 1.5 section 2.5, GL_OUT_OF_MEMORY). The memory a program's request needs (texture
// images, buffer data, display lists, pixel rectangles, vertex batches, evaluator meshes, framebuffers)
// comes from operator new, which throws std::bad_alloc when the system refuses it (std::length_error
// past a container's limit, std::system_error when no thread can be started). The library lives in
// someone else's process, so nothing may escape an extern "C" function: every entry point runs its
// work through completesWithinMemory, whose false the GL entry points (submit.h) turn into
// GL_OUT_OF_MEMORY and the platform ones (OSMesa, GLX, EGL) into their failure value. Commands
// allocate what they need before they change any state, so a refused allocation leaves the state as
// it was and the context keeps working.

#include <exception>

namespace swgl::context {

// Runs `body`; false when it stopped on an exception (an allocation refused), true otherwise.
template <class Body> bool completesWithinMemory(Body&& body) noexcept {
    try {
        body();
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

} // namespace swgl::context
