// The accumulation buffer (GL 1.5 section 4.2.4): glAccum and glClearAccum. The operations are
// context/accum_buffer.cpp's; both commands are compiled into display lists.

#include "context/accum_buffer.h"
#include "context/submit.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

using namespace swgl;
using namespace swgl::context;

namespace {

// Accumulation clear values are clamped to [-1, 1] (GL 1.5 section 4.2.3); NaN becomes 0.
float clampSigned(float value) {
    return std::isnan(value) ? 0.0f : std::clamp(value, -1.0f, 1.0f);
}

} // namespace

extern "C" {

// Errors in Mesa 22's order (measured): inside glBegin/glEnd, then an unknown op (GL_INVALID_ENUM
// even without an accumulation buffer), then no accumulation buffer (GL_INVALID_OPERATION).
void glAccum(GLenum op, GLfloat value) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!isAccumOperation(op)) return setError(ctx, GL_INVALID_ENUM);
        if (!ctx.drawSurface || !ctx.drawSurface->accum()) return setError(ctx, GL_INVALID_OPERATION);
        accumulate(ctx, op, value);
    });
}

void glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        ctx.accum.clearValue = {clampSigned(red), clampSigned(green), clampSigned(blue), clampSigned(alpha)};
    });
}

} // extern "C"
