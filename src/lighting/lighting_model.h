#pragma once
// The GL 1.5 lighting equation (section 2.14.1), evaluated per vertex (Gouraud, flat) or per fragment
// (GL_WIN_phong_shading) by the same code. prepareLighting() runs once per state change (validate);
// it keeps per light only what the evaluation needs and records which terms a scene can skip.

#include "lighting/lighting_state.h"
#include "math/vec.h"

namespace swgl::lighting {

// Real is float for the pipeline and double for the reference accuracy mode (SWGL_ACCURACY=reference):
// one implementation, so the reference measures exactly what float rounding costs.
template <class Real> struct BasicPreparedLight {
    bool positional = false;
    Vector3<Real> position;      // eye space, divided by w (positional lights)
    Vector3<Real> direction;     // unit vector towards the light (directional lights)
    Vector3<Real> infiniteHalf;  // normalize(direction + (0, 0, 1)): directional light, infinite viewer
    bool spot = false;           // cutoff != 180
    Vector3<Real> spotDirection; // unit vector
    Real spotCosCutoff = -1;
    Real spotExponent = 0;
    bool attenuated = false; // positional with attenuation other than (1, 0, 0)
    Real constantAttenuation = 1, linearAttenuation = 0, quadraticAttenuation = 0;
    Vector3<Real> ambient, diffuse, specular; // the light's colours
    bool hasSpecular = false;                 // specular not black: the highlight can add something
};

template <class Real> struct BasicPreparedLighting {
    int lightCount = 0;
    BasicPreparedLight<Real> lights[kMaxLights];
    Vector3<Real> modelAmbient;
    bool localViewer = false;
    bool twoSide = false;
    bool separateSpecular = false;
    SpecularModel specularModel = SpecularModel::HalfVector;
    bool colorMaterial = false;
    ColorMaterial colorMaterialMode;
    // The fast accuracy mode (SWGL_ACCURACY=fast): x^n for a whole n up to 128 (shininess, spot
    // exponent) by repeated squaring instead of pow, a few float ulps apart.
    bool powersBySquaring = false;
};

using PreparedLight = BasicPreparedLight<float>;
using PreparedLighting = BasicPreparedLighting<float>;
using ReferenceLighting = BasicPreparedLighting<double>;

// Instantiated for float and double.
template <class Real = float>
BasicPreparedLighting<Real> prepareLighting(const Light* lights, const bool* lightEnabled,
                                            const LightModel& model, bool colorMaterialEnabled,
                                            const ColorMaterial& colorMaterial);

// The lit colours of one face: primary (emission, ambient, diffuse; with a single colour also the
// specular) and secondary (the specular term with GL_SEPARATE_SPECULAR_COLOR, else zero). Unclamped:
// the caller clamps to [0, 1] (section 2.14.6).
template <class Real> struct BasicLitColor {
    Vector4<Real> primary;
    Vector4<Real> secondary;
};
using LitColor = BasicLitColor<float>;

// Evaluates the lighting equation at eyePos with the (already transformed, normalized as the state
// asks) eyeNormal and the face's material. For a back face pass the back material and the negated
// normal. Never returns NaN: degenerate inputs (zero normal, light at the vertex) give finite colours.
// Instantiated for float and double.
template <class Real>
BasicLitColor<Real> evaluateLighting(const BasicPreparedLighting<Real>& lighting, const Material& material,
                                     const Vector3<Real>& eyePos, const Vector3<Real>& eyeNormal);

// x^n as evaluateLighting raises the highlight and spot cosines (exp2(n log2 x) as llvmpipe evaluates
// it, in double: power_kernel.h; or the fast mode's repeated squaring), for code that evaluates the
// equation in other ways.
float powerOf(const PreparedLighting& lighting, float base, float exponent);

// The effective material for one vertex: `material` with the colour-material properties replaced by
// the vertex colour when colour material applies to this face.
template <class Real>
Material effectiveMaterial(const BasicPreparedLighting<Real>& lighting, const Material& material,
                           bool backFace, const Vec4& vertexColor) {
    Material result = material;
    const bool tracksFace = backFace ? lighting.colorMaterialMode.back : lighting.colorMaterialMode.front;
    if (lighting.colorMaterial && tracksFace)
        applyColorMaterial(lighting.colorMaterialMode.property, vertexColor, result);
    return result;
}

} // namespace swgl::lighting
