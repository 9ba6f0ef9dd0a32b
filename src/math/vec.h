#pragma once
// Small value types for the pipeline. Float, like GL's own arithmetic; the test reference uses double.

#include <cmath>

namespace swgl {

struct Vec3 {
    float x = 0, y = 0, z = 0;
};

struct Vec4 {
    float x = 0, y = 0, z = 0, w = 0;
    constexpr float operator[](int i) const { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }
};

constexpr Vec4 operator+(Vec4 a, Vec4 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w};
}
constexpr Vec4 operator-(Vec4 a, Vec4 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w};
}
constexpr Vec4 operator*(Vec4 a, float s) {
    return {a.x * s, a.y * s, a.z * s, a.w * s};
}
// Summed left to right, x first: the order gallium's clipper uses for its plane distances.
constexpr float dot(Vec4 a, Vec4 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

constexpr Vec3 operator+(Vec3 a, Vec3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
constexpr Vec3 operator-(Vec3 a, Vec3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
constexpr Vec3 operator*(Vec3 a, float s) {
    return {a.x * s, a.y * s, a.z * s};
}
constexpr float dot(Vec3 a, Vec3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

constexpr Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float length(Vec3 v) {
    return std::sqrt(dot(v, v));
}
// A zero vector stays zero (GL leaves a zero normal unnormalised rather than producing NaN).
inline Vec3 normalize(Vec3 v) {
    const float len = length(v);
    return len > 0.0f ? v * (1.0f / len) : v;
}

constexpr Vec4 toVec4(Vec3 v, float w) {
    return {v.x, v.y, v.z, w};
}
constexpr Vec3 toVec3(Vec4 v) {
    return {v.x, v.y, v.z};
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
