#pragma once
// The current context of the calling thread: the one global of the library (GL's model: each thread
// has at most one current context, GLX 1.4 section 3.3.7 / OSMesaMakeCurrent).

namespace swgl::context {

struct Context;

Context* currentContext();
void setCurrentContext(Context* ctx);

// Records a GL error on the current context; does nothing without one. For code that has no Context
// at hand, such as the generated stubs of unimplemented entry points.
void recordError(unsigned int glErrorCode);

} // namespace swgl::context
