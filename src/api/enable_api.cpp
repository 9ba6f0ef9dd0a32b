// glEnable, glDisable, glIsEnabled, glEnableClientState, glDisableClientState (GL 1.5 sections 2.8, 6.1.1).

#include "context/capabilities.h"
#include "context/submit.h"

#include <GL/gl.h>

using namespace swgl::context;

namespace {

void setCapability(GLenum name, bool enabled) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        const Capability* capability = findCapability(name);
        if (!capability) {
            // Mesa's compatibility contexts take the client arrays in glEnable too (piglit relies on it).
            bool* arrayFlag = findClientArrayFlag(ctx, name);
            if (!arrayFlag) return setError(ctx, GL_INVALID_ENUM);
            *arrayFlag = enabled;
            return;
        }
        bool& flag = capability->flag(ctx);
        if (flag == enabled) return;
        flag = enabled;
        ctx.dirty |= capability->dirtyBits;
        if (name == GL_COLOR_MATERIAL) trackColorMaterial(ctx); // takes the current colour at once
    });
}

// Client state is never compiled into display lists (GL 1.5 section 5.4).
void setClientArray(GLenum array, bool enabled) {
    runNowVoid([=](Context& ctx) {
        bool* flag = findClientArrayFlag(ctx, array);
        if (!flag) return setError(ctx, GL_INVALID_ENUM);
        *flag = enabled;
    });
}

} // namespace

extern "C" {

void glEnable(GLenum cap) {
    setCapability(cap, true);
}
void glDisable(GLenum cap) {
    setCapability(cap, false);
}

GLboolean glIsEnabled(GLenum cap) {
    return runNow(
        [=](Context& ctx) -> GLboolean {
            if (rejectInsideBeginEnd(ctx)) return GL_FALSE;
            if (const Capability* capability = findCapability(cap))
                return capability->flag(ctx) ? GL_TRUE : GL_FALSE;
            if (bool* flag = findClientArrayFlag(ctx, cap)) return *flag ? GL_TRUE : GL_FALSE;
            setError(ctx, GL_INVALID_ENUM);
            return GL_FALSE;
        },
        GLboolean(GL_FALSE));
}

void glEnableClientState(GLenum array) {
    setClientArray(array, true);
}
void glDisableClientState(GLenum array) {
    setClientArray(array, false);
}

} // extern "C"
