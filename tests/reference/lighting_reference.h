#pragma once
// A plain, double-precision reference for the GL 1.5 lighting equation (section 2.14.1), the normal
// transform (section 2.11.3) and the fog factor (section 3.10). Written from the spec text, term by term,
// not from src/lighting: tests compare the float fast path against it (ARCHITECTURE.md rule 10).
//
// Where GL leaves room, these follow Mesa 22 (as src/lighting/lighting_model.cpp states them):
//  - the specular term is 0 when n.l <= 0, and x^s is 0 for x <= 0 (also 0^0): Mesa's pow is
//    exp2(s * log2(x));
//  - an infinite viewer's half vector is normalize(l + (0, 0, 1));
//  - the spot cone is strict (on the edge is outside) and applies to directional lights as well,
//    unless the cutoff is exactly 180;
//  - distance attenuation is skipped for directional lights; it scales the light's ambient term too;
//  - the lit alpha is the material's diffuse alpha;
//  - swgl's own option GL_SWGL_reflection_specular uses (r . v)^s with r = 2 (n . l) n - l.

#include "lighting/lighting_state.h"

#include <cmath>

namespace swgl::reference {

struct DVec3 {
    double x = 0, y = 0, z = 0;
};
struct DVec4 {
    double x = 0, y = 0, z = 0, w = 0;
};

inline DVec3 operator+(DVec3 a, DVec3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline DVec3 operator-(DVec3 a, DVec3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline DVec3 operator*(DVec3 a, double s) {
    return {a.x * s, a.y * s, a.z * s};
}
inline double dot(DVec3 a, DVec3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline double length(DVec3 v) {
    return std::sqrt(dot(v, v));
}

DVec3 toDouble(const Vec3& v);
DVec3 rgbOf(const Vec4& color); // the RGB of a float colour, in double
DVec4 toDouble(const Vec4& v);

// The GL state the lighting equation reads, in the same plain structs the API fills (float, as GL stores
// it); the reference reads every value in double.
struct LightingScene {
    lighting::Light lights[lighting::kMaxLights];
    bool lightEnabled[lighting::kMaxLights] = {};
    lighting::LightModel model;
    lighting::Material material[2]; // front, back
    bool colorMaterial = false;
    lighting::ColorMaterial colorMaterialMode;
};

enum class Face { Front, Back };

struct ReferenceColor {
    DVec4 primary;   // emission + ambient + diffuse (+ specular with a single colour), unclamped
    DVec4 secondary; // the specular sum with GL_SEPARATE_SPECULAR_COLOR, else zero
    // The sum of |every product added into a colour channel| (largest channel): a float evaluation of the
    // same sum rounds with an error proportional to this, not to the result (which may cancel to 0).
    double termMagnitude = 0;
    // x^s turns a relative error e in x into s * e: the sum over lights of the specular products times
    // the shininess plus each light's products times its spot exponent. The float error of the
    // highlight and the spot falloff scales with this.
    double exponentSensitivity = 0;
    // True when an input lies within `margin` of a step in the equation (n.l = 0 switching the specular
    // on, the spot cone's edge, x^0 at x = 0): there float and double may rightly land on different
    // sides.
    bool nearDiscontinuity = false;
    // True when a light's attenuation * spot or highlight x^s exceeds FLT_MAX (possible with |n| > 1, i.e.
    // no GL_NORMALIZE): a float evaluation overflows there, and may also lose to underflow the small
    // factor that would have cancelled it.
    bool beyondFloatRange = false;
};

// The lit colour of one face at eyePos. eyeNormal is the front normal as the normal transform produced
// it; for Face::Back the back material and the negated normal are used (section 2.14.1, two-sided).
// vertexColor is the current colour, taken by colour material when enabled for that face.
ReferenceColor referenceLighting(const LightingScene& scene, Face face, const DVec3& eyePos,
                                 const DVec3& eyeNormal, const DVec4& vertexColor, double margin = 1e-5);

// Section 2.11.3: n' = n M^-1 with M the upper-left 3x3 of the modelview (column-major 4x4 here), then
// GL_NORMALIZE (n' / |n'|; a zero normal stays zero, GL leaves it undefined) or else GL_RESCALE_NORMAL
// (n' * f, f = 1 / sqrt(m31^2 + m32^2 + m33^2) over the third row of M^-1). A singular M gives zero.
DVec3 referenceEyeNormal(const double modelview[16], const DVec3& objectNormal, bool normalize, bool rescale);

enum class FogMode { Linear, Exp, Exp2 };

// Section 3.10, equations 3.24-3.26, clamped to [0, 1]; z is the eye-space distance. Linear fog with
// end == start divides by zero in the spec; this returns 1 (no fog), as swgl does.
double referenceFogFactor(FogMode mode, double density, double start, double end, double z);

} // namespace swgl::reference
