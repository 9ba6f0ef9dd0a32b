#pragma once
// Small value types for the pipeline. Float, like GL's own arithmetic (Vec3, Vec4); the same templates
// in double serve the reference accuracy mode (SWGL_ACCURACY=reference), which runs the vertex stage's
// arithmetic through the same code in double precision.

#include <cmath>
#include <type_traits>

namespace swgl {

template <class Real> struct Vector3 { Real x = 0, y = 0, z = 0; };

template <class Real> struct Vector4 {
    Real x = 0, y = 0, z = 0, w = 0;
    constexpr Real operator[](int i) const { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }
};

using Vec3 = Vector3<float>;
using Vec4 = Vector4<float>;

// The scalar of a vector operation takes the vector's type (v * 2 is a float product for a Vec3).
template <class Real> using ScalarOf = std::type_identity_t<Real>;

template <class Real> constexpr Vector4<Real> operator+(Vector4<Real> a, Vector4<Real> b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w};
}
template <class Real> constexpr Vector4<Real> operator-(Vector4<Real> a, Vector4<Real> b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w};
}
template <class Real> constexpr Vector4<Real> operator*(Vector4<Real> a, ScalarOf<Real> s) {
    return {a.x * s, a.y * s, a.z * s, a.w * s};
}
// Summed left to right, x first: the order gallium's clipper uses for its plane distances.
template <class Real> constexpr Real dot(Vector4<Real> a, Vector4<Real> b) {
    return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

template <class Real> constexpr Vector3<Real> operator+(Vector3<Real> a, Vector3<Real> b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class Real> constexpr Vector3<Real> operator-(Vector3<Real> a, Vector3<Real> b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class Real> constexpr Vector3<Real> operator*(Vector3<Real> a, ScalarOf<Real> s) {
    return {a.x * s, a.y * s, a.z * s};
}
template <class Real> constexpr Real dot(Vector3<Real> a, Vector3<Real> b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <class Real> constexpr Vector3<Real> cross(Vector3<Real> a, Vector3<Real> b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class Real> Real length(Vector3<Real> v) {
    return std::sqrt(dot(v, v));
}
// A zero vector stays zero (GL leaves a zero normal unnormalised rather than producing NaN).
template <class Real> Vector3<Real> normalize(Vector3<Real> v) {
    const Real len = length(v);
    return len > Real(0) ? v * (Real(1) / len) : v;
}

template <class Real> constexpr Vector4<Real> toVec4(Vector3<Real> v, ScalarOf<Real> w) {
    return {v.x, v.y, v.z, w};
}
template <class Real> constexpr Vector3<Real> toVec3(Vector4<Real> v) {
    return {v.x, v.y, v.z};
}

// The same vector in another precision (float state into the double reference, and back).
template <class To, class From> constexpr Vector3<To> convertVector(Vector3<From> v) {
    return {To(v.x), To(v.y), To(v.z)};
}
template <class To, class From> constexpr Vector4<To> convertVector(Vector4<From> v) {
    return {To(v.x), To(v.y), To(v.z), To(v.w)};
}

// Linear interpolation from `from` toward `to`: from + t * (to - from), the form gallium's clipper uses
// (so t = 0 reproduces `from` exactly).
constexpr float lerp(float from, float to, float t) {
    return from + t * (to - from);
}
constexpr Vec4 lerp(Vec4 from, Vec4 to, float t) {
    return {lerp(from.x, to.x, t), lerp(from.y, to.y, t), lerp(from.z, to.z, t), lerp(from.w, to.w, t)};
}

} // namespace swgl
