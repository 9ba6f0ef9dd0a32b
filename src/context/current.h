#pragma once
// The current context of the calling thread: the one global of the library (GL's model: each thread
// has at most one current context, GLX 1.4 section 3.3.7 / OSMesaMakeCurrent).

namespace swgl::context {

struct Context;

namespace current_detail {
// Read by every GL call, so inline and in the initial-exec TLS model: one %fs-relative load, where the
// general-dynamic model a shared library gets by default calls __tls_get_addr on every call (1.3 % of
// begin_spheres' profile, besides the call to an out-of-line currentContext). The one pointer fits the
// static TLS space glibc keeps for libraries loaded with dlopen, as other GL libraries' dispatch does.
// constinit: no dynamic initialiser, so no per-access call of a TLS wrapper either.
extern constinit thread_local Context* tCurrentContext __attribute__((tls_model("initial-exec")));
} // namespace current_detail

inline Context* currentContext() {
    return current_detail::tCurrentContext;
}
void setCurrentContext(Context* ctx);

// Records a GL error on the current context; does nothing without one. For code that has no Context
// at hand, such as the generated stubs of unimplemented entry points.
void recordError(unsigned int glErrorCode);

} // namespace swgl::context
