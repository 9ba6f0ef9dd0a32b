// Matrices, the viewport and the depth range (GL 1.5 sections 2.11.1-2.11.2).

#include "context/submit.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

using namespace swgl;
using namespace swgl::context;

namespace {

void multiplyCurrent(const Mat4& matrix) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        ctx.currentMatrixStack().multiply(matrix);
        ctx.dirty |= kDirtyTransform;
    });
}

void loadCurrent(const Mat4& matrix) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        ctx.currentMatrixStack().load(matrix);
        ctx.dirty |= kDirtyTransform;
    });
}

void frustumOrOrtho(bool perspective, double l, double r, double b, double t, double n, double f) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        // GL 1.5 section 2.11.2: l = r, b = t or n = f are errors; glFrustum also needs 0 < n, 0 < f.
        bool invalid = l == r || b == t || n == f;
        if (perspective) invalid = invalid || n <= 0 || f <= 0;
        if (invalid) return setError(ctx, GL_INVALID_VALUE);
        Mat4 matrix = perspective ? Mat4::frustum(l, r, b, t, n, f) : Mat4::ortho(l, r, b, t, n, f);
        ctx.currentMatrixStack().multiply(matrix);
        ctx.dirty |= kDirtyTransform;
    });
}

Mat4 transposedFrom(const float* values) {
    return Mat4::fromColumnMajor(values).transposed();
}
Mat4 transposedFrom(const double* values) {
    return Mat4::fromColumnMajor(values).transposed();
}

} // namespace

extern "C" {

void glMatrixMode(GLenum mode) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE)
            return setError(ctx, GL_INVALID_ENUM);
        ctx.transform.matrixMode = mode;
    });
}

void glLoadIdentity() {
    loadCurrent(Mat4::identity());
}
void glLoadMatrixf(const GLfloat* m) {
    if (m) loadCurrent(Mat4::fromColumnMajor(m));
}
void glLoadMatrixd(const GLdouble* m) {
    if (m) loadCurrent(Mat4::fromColumnMajor(m));
}
void glMultMatrixf(const GLfloat* m) {
    if (m) multiplyCurrent(Mat4::fromColumnMajor(m));
}
void glMultMatrixd(const GLdouble* m) {
    if (m) multiplyCurrent(Mat4::fromColumnMajor(m));
}
void glLoadTransposeMatrixf(const GLfloat* m) {
    if (m) loadCurrent(transposedFrom(m));
}
void glLoadTransposeMatrixd(const GLdouble* m) {
    if (m) loadCurrent(transposedFrom(m));
}
void glMultTransposeMatrixf(const GLfloat* m) {
    if (m) multiplyCurrent(transposedFrom(m));
}
void glMultTransposeMatrixd(const GLdouble* m) {
    if (m) multiplyCurrent(transposedFrom(m));
}

// GL_ARB_transpose_matrix's names, exported by Mesa.
void glLoadTransposeMatrixfARB(const GLfloat* m) {
    glLoadTransposeMatrixf(m);
}
void glLoadTransposeMatrixdARB(const GLdouble* m) {
    glLoadTransposeMatrixd(m);
}
void glMultTransposeMatrixfARB(const GLfloat* m) {
    glMultTransposeMatrixf(m);
}
void glMultTransposeMatrixdARB(const GLdouble* m) {
    glMultTransposeMatrixd(m);
}

void glRotatef(GLfloat angle, GLfloat x, GLfloat y, GLfloat z) {
    multiplyCurrent(Mat4::rotation(angle, x, y, z));
}
void glRotated(GLdouble angle, GLdouble x, GLdouble y, GLdouble z) {
    multiplyCurrent(Mat4::rotation(static_cast<float>(angle), static_cast<float>(x), static_cast<float>(y),
                                   static_cast<float>(z)));
}
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
    multiplyCurrent(Mat4::translation(x, y, z));
}
void glTranslated(GLdouble x, GLdouble y, GLdouble z) {
    multiplyCurrent(Mat4::translation(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)));
}
void glScalef(GLfloat x, GLfloat y, GLfloat z) {
    multiplyCurrent(Mat4::scaling(x, y, z));
}
void glScaled(GLdouble x, GLdouble y, GLdouble z) {
    multiplyCurrent(Mat4::scaling(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)));
}

void glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
    frustumOrOrtho(true, l, r, b, t, n, f);
}
void glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
    frustumOrOrtho(false, l, r, b, t, n, f);
}

void glPushMatrix() {
    submit([](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!ctx.currentMatrixStack().push()) setError(ctx, GL_STACK_OVERFLOW);
    });
}

void glPopMatrix() {
    submit([](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!ctx.currentMatrixStack().pop()) return setError(ctx, GL_STACK_UNDERFLOW);
        ctx.dirty |= kDirtyTransform;
    });
}

void glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (width < 0 || height < 0) return setError(ctx, GL_INVALID_VALUE);
        // Sizes are clamped to GL_MAX_VIEWPORT_DIMS (GL 1.5 section 2.11.1).
        ctx.viewport.x = x;
        ctx.viewport.y = y;
        ctx.viewport.width = std::min<GLsizei>(width, kMaxViewportSize);
        ctx.viewport.height = std::min<GLsizei>(height, kMaxViewportSize);
        ctx.viewportInitialized = true;
        ctx.dirty |= kDirtyViewport;
    });
}

void glDepthRange(GLdouble zNear, GLdouble zFar) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        // Both values are clamped to [0, 1]; NaN becomes 0 like Mesa's CLAMP.
        auto clamp01 = [](double value) { return std::isnan(value) ? 0.0 : std::clamp(value, 0.0, 1.0); };
        ctx.viewport.zNear = clamp01(zNear);
        ctx.viewport.zFar = clamp01(zFar);
        ctx.dirty |= kDirtyViewport;
    });
}

} // extern "C"
