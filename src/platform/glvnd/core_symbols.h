#pragma once
// The core library (libswgl.so.0) seen from a glvnd vendor library. glvnd dlopens the vendor with
// RTLD_LOCAL, so a plain reference from the vendor to glXChooseVisual or eglInitialize would bind to the
// first definition in the global scope: glvnd's own libGL.so.1 / libEGL.so.1 dispatch functions, which
// would call the vendor again, forever. dlsym on the core's own handle searches only the core and its
// dependencies, so it finds the real implementation.

namespace swgl::platform::glvnd {

// The named function as the core exports it (gl*, glX*, egl*, including those that only fail), or nullptr.
void* coreSymbol(const char* name);

// What the core's glXGetProcAddressARB answers: implemented GL commands only (nullptr for stubs).
void* coreGlFunction(const char* name);

// Whether `name` is one of the `count` names in `names`.
bool isListed(const char* name, const char* const* names, int count);

} // namespace swgl::platform::glvnd
