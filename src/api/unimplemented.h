#pragma once
// The landing point of every generated stub in generated/gl_stubs.cpp: an entry point that exists
// (so programs linked with BIND_NOW load) but that swgl does not implement.

namespace swgl::api {

// Records GL_INVALID_OPERATION on the current context (nothing without one). `name` is the GL
// command, e.g. "glBindBuffer"; it is kept for diagnostics.
void recordUnimplemented(const char* name);

} // namespace swgl::api
