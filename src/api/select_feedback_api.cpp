// Selection and feedback (GL 1.5 sections 5.2-5.3): glRenderMode, the buffers, the name stack and
// glPassThrough. The buffers and the mode are not compiled into display lists (section 5.4); the name
// stack commands and glPassThrough are. context/select_feedback.h holds the behaviour.

#include "context/submit.h"

#include <GL/gl.h>

using namespace swgl::context;

extern "C" {

GLint glRenderMode(GLenum mode) {
    return runNow([=](Context& ctx) -> GLint {
        if (rejectInsideBeginEnd(ctx)) return 0;
        if (!isRenderMode(mode)) {
            setError(ctx, GL_INVALID_ENUM);
            return 0;
        }
        return switchRenderMode(ctx, mode);
    });
}

void glSelectBuffer(GLsizei size, GLuint* buffer) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (size < 0) return setError(ctx, GL_INVALID_VALUE);
        if (ctx.renderMode.mode == GL_SELECT) return setError(ctx, GL_INVALID_OPERATION);
        setSelectBuffer(ctx, size, buffer);
    });
}

// Mesa's order of checks: the mode, the size, a null buffer with room, then the type.
void glFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (ctx.renderMode.mode == GL_FEEDBACK) return setError(ctx, GL_INVALID_OPERATION);
        if (size < 0 || (!buffer && size > 0)) return setError(ctx, GL_INVALID_VALUE);
        if (!isFeedbackType(type)) return setError(ctx, GL_INVALID_ENUM);
        setFeedbackBuffer(ctx, size, type, buffer);
    });
}

void glInitNames() {
    submit([](Context& ctx) {
        if (!rejectInsideBeginEnd(ctx)) initNames(ctx);
    });
}

void glPushName(GLuint name) {
    submit([=](Context& ctx) {
        if (!rejectInsideBeginEnd(ctx)) pushName(ctx, name);
    });
}

void glPopName() {
    submit([](Context& ctx) {
        if (!rejectInsideBeginEnd(ctx)) popName(ctx);
    });
}

void glLoadName(GLuint name) {
    submit([=](Context& ctx) {
        if (!rejectInsideBeginEnd(ctx)) loadName(ctx, name);
    });
}

void glPassThrough(GLfloat token) {
    submit([=](Context& ctx) {
        if (!rejectInsideBeginEnd(ctx)) passThrough(ctx, token);
    });
}

} // extern "C"
