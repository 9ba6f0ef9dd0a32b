#pragma once
// The GL 1.5 lighting equation (section 2.14.1), evaluated per vertex (Gouraud, flat) or per fragment
// (GL_WIN_phong_shading) by the same code. prepareLighting() runs once per state change (validate);
// it keeps per light only what the evaluation needs and records which terms a scene can skip.

#include "lighting/lighting_state.h"
#include "math/vec.h"

namespace swgl::lighting {

struct PreparedLight {
    bool positional = false;
    Vec3 position;      // eye space, divided by w (positional lights)
    Vec3 direction;     // unit vector towards the light (directional lights)
    Vec3 infiniteHalf;  // normalize(direction + (0, 0, 1)): directional light, infinite viewer
    bool spot = false;  // cutoff != 180
    Vec3 spotDirection; // unit vector
    float spotCosCutoff = -1;
    float spotExponent = 0;
    bool attenuated = false; // positional with attenuation other than (1, 0, 0)
    float constantAttenuation = 1, linearAttenuation = 0, quadraticAttenuation = 0;
    Vec3 ambient, diffuse, specular; // the light's colours
};

struct PreparedLighting {
    int lightCount = 0;
    PreparedLight lights[kMaxLights];
    Vec3 modelAmbient;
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

PreparedLighting prepareLighting(const Light* lights, const bool* lightEnabled, const LightModel& model,
                                 bool colorMaterialEnabled, const ColorMaterial& colorMaterial);

// The lit colours of one face: primary (emission, ambient, diffuse; with a single colour also the
// specular) and secondary (the specular term with GL_SEPARATE_SPECULAR_COLOR, else zero). Unclamped:
// the caller clamps to [0, 1] (section 2.14.6).
struct LitColor {
    Vec4 primary;
    Vec4 secondary;
};

// Evaluates the lighting equation at eyePos with the (already transformed, normalized as the state
// asks) eyeNormal and the face's material. For a back face pass the back material and the negated
// normal. Never returns NaN: degenerate inputs (zero normal, light at the vertex) give finite colours.
LitColor evaluateLighting(const PreparedLighting& lighting, const Material& material, const Vec3& eyePos,
                          const Vec3& eyeNormal);

// The effective material for one vertex: `material` with the colour-material properties replaced by
// the vertex colour when colour material applies to this face.
Material effectiveMaterial(const PreparedLighting& lighting, const Material& material, bool backFace,
                           const Vec4& vertexColor);

} // namespace swgl::lighting
