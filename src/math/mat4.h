#pragma once
// 4x4 matrices stored column-major, exactly as glLoadMatrixf takes them: m[col * 4 + row].

#include "math/vec.h"

namespace swgl {

struct Mat4 {
    float m[16];

    static Mat4 identity();
    static Mat4 fromColumnMajor(const float* values);
    static Mat4 fromColumnMajor(const double* values);

    // The matrices glRotate/glTranslate/glScale/glFrustum/glOrtho multiply onto the current matrix
    // (GL 1.5 section 2.11.2). Angles in degrees; the rotation axis need not be unit length.
    static Mat4 rotation(float angleDegrees, float x, float y, float z);
    static Mat4 translation(float x, float y, float z);
    static Mat4 scaling(float x, float y, float z);
    static Mat4 frustum(double left, double right, double bottom, double top, double zNear, double zFar);
    static Mat4 ortho(double left, double right, double bottom, double top, double zNear, double zFar);

    float at(int row, int col) const { return m[col * 4 + row]; }
    // M * v in Real (float for the pipeline, double for the reference accuracy mode), each row summed
    // left to right (column 0 first). Inline: the vertex stage's inner loop.
    template <class Real> Vector4<Real> transformIn(const Vector4<Real>& v) const {
        auto row = [&](int r) {
            return Real(at(r, 0)) * v.x + Real(at(r, 1)) * v.y + Real(at(r, 2)) * v.z + Real(at(r, 3)) * v.w;
        };
        return {row(0), row(1), row(2), row(3)};
    }
    Vec4 transform(const Vec4& v) const { return transformIn<float>(v); }
    // v^T * M: transforms a plane (or a normal, with w = 0) given the inverse of the point transform, as
    // glClipPlane (GL 1.5 section 2.12) and the normal transform (section 2.11.3) do. Each component
    // sums v.x*M(0,c) + v.y*M(1,c) + v.z*M(2,c) + v.w*M(3,c), Mesa's _mesa_transform_vector order.
    Vec4 transformRow(const Vec4& v) const;
    Mat4 transposed() const;
    // General inverse; returns false (and leaves *out unchanged) when the matrix is singular.
    bool inverse(Mat4* out) const;
    bool isIdentity() const;
};

Mat4 operator*(const Mat4& a, const Mat4& b);

} // namespace swgl
