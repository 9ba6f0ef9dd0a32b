// Mat4: the GL 1.5 section 2.11.2 matrices, computed in float with the operation order Mesa 22 uses
// (src/mesa/math/m_matrix.c) so that the products glRotate/glFrustum/... leave on the stack match its bits.

#include "math/mat4.h"

#include <cmath>
#include <numbers>
#include <utility>

namespace swgl {

namespace {

float& element(Mat4& matrix, int row, int col) {
    return matrix.m[col * 4 + row];
}

// Mesa rotates about a coordinate axis without normalising the axis, so glRotate(a, 0, 0, 5) gives the
// exact cos/sin entries; the sign of the axis component only flips the sine.
bool axisAlignedRotation(Mat4& out, float x, float y, float z, float sine, float cosine) {
    const bool onX = x != 0.0f && y == 0.0f && z == 0.0f;
    const bool onY = x == 0.0f && y != 0.0f && z == 0.0f;
    const bool onZ = x == 0.0f && y == 0.0f && z != 0.0f;
    if (!onX && !onY && !onZ) return false;
    const int a = onX ? 1 : onY ? 2 : 0; // the two rows/columns the rotation mixes, in right-handed order
    const int b = onX ? 2 : onY ? 0 : 1;
    const float axisSign = onX ? x : onY ? y : z;
    const float s = axisSign < 0.0f ? -sine : sine;
    element(out, a, a) = cosine;
    element(out, b, b) = cosine;
    element(out, a, b) = -s;
    element(out, b, a) = s;
    return true;
}

} // namespace

Mat4 Mat4::identity() {
    Mat4 result{};
    for (int i = 0; i < 4; ++i)
        result.m[i * 5] = 1.0f;
    return result;
}

Mat4 Mat4::fromColumnMajor(const float* values) {
    Mat4 result{};
    for (int i = 0; i < 16; ++i)
        result.m[i] = values[i];
    return result;
}

// glLoadMatrixd: Mesa converts each element to float on entry.
Mat4 Mat4::fromColumnMajor(const double* values) {
    Mat4 result{};
    for (int i = 0; i < 16; ++i)
        result.m[i] = static_cast<float>(values[i]);
    return result;
}

// GL 1.5 section 2.11.2. Mesa evaluates sin/cos in float of the angle converted to radians in double,
// normalises the axis in float, and treats an axis shorter than 1e-4 as "no rotation" (identity).
Mat4 Mat4::rotation(float angleDegrees, float x, float y, float z) {
    const float radians = static_cast<float>(angleDegrees * std::numbers::pi / 180.0);
    const float s = std::sin(radians);
    const float c = std::cos(radians);
    Mat4 result = identity();
    if (axisAlignedRotation(result, x, y, z, s, c)) return result;

    const float magnitude = std::sqrt(x * x + y * y + z * z);
    if (magnitude <= 1.0e-4f) return result;
    x /= magnitude;
    y /= magnitude;
    z /= magnitude;
    const float oneMinusC = 1.0f - c;
    element(result, 0, 0) = oneMinusC * (x * x) + c;
    element(result, 0, 1) = oneMinusC * (x * y) - z * s;
    element(result, 0, 2) = oneMinusC * (z * x) + y * s;
    element(result, 1, 0) = oneMinusC * (x * y) + z * s;
    element(result, 1, 1) = oneMinusC * (y * y) + c;
    element(result, 1, 2) = oneMinusC * (y * z) - x * s;
    element(result, 2, 0) = oneMinusC * (z * x) - y * s;
    element(result, 2, 1) = oneMinusC * (y * z) + x * s;
    element(result, 2, 2) = oneMinusC * (z * z) + c;
    return result;
}

Mat4 Mat4::translation(float x, float y, float z) {
    Mat4 result = identity();
    result.m[12] = x;
    result.m[13] = y;
    result.m[14] = z;
    return result;
}

Mat4 Mat4::scaling(float x, float y, float z) {
    Mat4 result = identity();
    result.m[0] = x;
    result.m[5] = y;
    result.m[10] = z;
    return result;
}

// Mesa casts glFrustum's doubles to float first and evaluates every entry in float.
Mat4 Mat4::frustum(double left, double right, double bottom, double top, double zNear, double zFar) {
    const float l = static_cast<float>(left), r = static_cast<float>(right);
    const float b = static_cast<float>(bottom), t = static_cast<float>(top);
    const float n = static_cast<float>(zNear), f = static_cast<float>(zFar);
    Mat4 result{};
    element(result, 0, 0) = (2.0f * n) / (r - l);
    element(result, 0, 2) = (r + l) / (r - l);
    element(result, 1, 1) = (2.0f * n) / (t - b);
    element(result, 1, 2) = (t + b) / (t - b);
    element(result, 2, 2) = -(f + n) / (f - n);
    element(result, 2, 3) = -(2.0f * f * n) / (f - n);
    element(result, 3, 2) = -1.0f;
    return result;
}

Mat4 Mat4::ortho(double left, double right, double bottom, double top, double zNear, double zFar) {
    const float l = static_cast<float>(left), r = static_cast<float>(right);
    const float b = static_cast<float>(bottom), t = static_cast<float>(top);
    const float n = static_cast<float>(zNear), f = static_cast<float>(zFar);
    Mat4 result = identity();
    element(result, 0, 0) = 2.0f / (r - l);
    element(result, 0, 3) = -(r + l) / (r - l);
    element(result, 1, 1) = 2.0f / (t - b);
    element(result, 1, 3) = -(t + b) / (t - b);
    element(result, 2, 2) = -2.0f / (f - n);
    element(result, 2, 3) = -(f + n) / (f - n);
    return result;
}

Vec4 Mat4::transformRow(const Vec4& v) const {
    auto column = [&](int c) { return v.x * at(0, c) + v.y * at(1, c) + v.z * at(2, c) + v.w * at(3, c); };
    return {column(0), column(1), column(2), column(3)};
}

Mat4 Mat4::transposed() const {
    Mat4 result{};
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col)
            element(result, col, row) = at(row, col);
    return result;
}

// Gauss-Jordan elimination with partial pivoting, carried out in double and rounded to float once at the
// end: the most accurate float inverse, which equals Mesa's special-case inverses for the common exact
// cases (pure scale gives 1/s, pure translation gives -t). A zero pivot means the matrix is singular.
bool Mat4::inverse(Mat4* out) const {
    double work[4][8];
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) {
            work[row][col] = at(row, col);
            work[row][col + 4] = row == col ? 1.0 : 0.0;
        }
    for (int col = 0; col < 4; ++col) {
        int pivot = col;
        for (int row = col + 1; row < 4; ++row)
            if (std::fabs(work[row][col]) > std::fabs(work[pivot][col])) pivot = row;
        if (!(std::fabs(work[pivot][col]) > 0.0)) return false; // zero or NaN pivot
        std::swap(work[pivot], work[col]);
        const double scale = 1.0 / work[col][col];
        for (double& value : work[col])
            value *= scale;
        for (int row = 0; row < 4; ++row) {
            if (row == col || work[row][col] == 0.0) continue;
            const double factor = work[row][col];
            for (int k = 0; k < 8; ++k)
                work[row][k] -= factor * work[col][k];
        }
    }
    Mat4 result{};
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) {
            const float value = static_cast<float>(work[row][col + 4]);
            if (!std::isfinite(value)) return false;
            element(result, row, col) = value;
        }
    *out = result;
    return true;
}

bool Mat4::isIdentity() const {
    for (int i = 0; i < 16; ++i)
        if (m[i] != (i % 5 == 0 ? 1.0f : 0.0f)) return false;
    return true;
}

// Mesa's matmul4: P(i,j) = A(i,0)*B(0,j) + A(i,1)*B(1,j) + A(i,2)*B(2,j) + A(i,3)*B(3,j), left to right.
Mat4 operator*(const Mat4& a, const Mat4& b) {
    Mat4 result{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            result.m[j * 4 + i] = a.at(i, 0) * b.at(0, j) + a.at(i, 1) * b.at(1, j) +
                                  a.at(i, 2) * b.at(2, j) + a.at(i, 3) * b.at(3, j);
    return result;
}

} // namespace swgl
