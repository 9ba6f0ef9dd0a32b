// glPushAttrib, glPopAttrib, glPushClientAttrib, glPopClientAttrib (GL 1.5 section 6.1.14).
// The server pair is compiled into display lists; the client pair is client state and runs at once.

#include "context/submit.h"

#include <GL/gl.h>

using namespace swgl::context;

extern "C" {

void glPushAttrib(GLbitfield mask) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!ctx.attribStack.push(ctx, mask)) setError(ctx, GL_STACK_OVERFLOW);
    });
}

void glPopAttrib(void) {
    submit([](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!ctx.attribStack.pop(ctx)) setError(ctx, GL_STACK_UNDERFLOW);
    });
}

void glPushClientAttrib(GLbitfield mask) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!ctx.attribStack.pushClient(ctx, mask)) setError(ctx, GL_STACK_OVERFLOW);
    });
}

void glPopClientAttrib(void) {
    runNowVoid([](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!ctx.attribStack.popClient(ctx)) setError(ctx, GL_STACK_UNDERFLOW);
    });
}

} // extern "C"
