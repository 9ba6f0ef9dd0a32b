#include "reference/lighting_reference.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numbers>

namespace swgl::reference {

DVec3 toDouble(const Vec3& v) {
    return {v.x, v.y, v.z};
}
DVec3 rgbOf(const Vec4& color) {
    return {color.x, color.y, color.z};
}
DVec4 toDouble(const Vec4& v) {
    return {v.x, v.y, v.z, v.w};
}

namespace {

DVec3 times(DVec3 a, DVec3 b) {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}
double largest(DVec3 v) {
    return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
}

// The unit vector along v; the zero vector stays zero.
DVec3 unit(DVec3 v) {
    const double len = length(v);
    return len > 0 ? v * (1.0 / len) : DVec3{};
}

// A value a float overflows to inf on. (Values below FLT_MIN flush to 0 in float too, but alone they only
// lose a contribution below any tolerance; they matter only when multiplied by an overflowing one.)
bool outsideFloatRange(double value) {
    return std::fabs(value) > FLT_MAX;
}

// x^s as Mesa evaluates it (exp2(s log2 x)): 0 for every x <= 0, 0^0 included.
double mesaPower(double x, double s) {
    return x > 0 ? std::pow(x, s) : 0.0;
}

// The material after colour material (section 2.14.3) for this face.
lighting::Material faceMaterial(const LightingScene& scene, Face face, const DVec4& vertexColor) {
    lighting::Material material = scene.material[face == Face::Back ? 1 : 0];
    const bool tracked = face == Face::Back ? scene.colorMaterialMode.back : scene.colorMaterialMode.front;
    if (scene.colorMaterial && tracked) {
        const Vec4 color{float(vertexColor.x), float(vertexColor.y), float(vertexColor.z),
                         float(vertexColor.w)};
        lighting::applyColorMaterial(scene.colorMaterialMode.property, color, material);
    }
    return material;
}

// The terms of one light i, as section 2.14.1 names them.
struct LightTerms {
    DVec3 ambient, diffuse, specular; // a_cm*a_cli, (n.VP) d_cm*d_cli, f (n.h)^s s_cm*s_cli, before att*spot
    double attenuationTimesSpot = 1;
    bool nearDiscontinuity = false;
    bool beyondFloatRange = false;
};

// VP_pli (unit, vertex to light) and att_i.
double attenuation(const lighting::Light& light, const DVec3& eyePos, DVec3& toLight) {
    const DVec4 position = toDouble(light.eyePosition);
    if (position.w == 0) { // directional: VP_pli is the light's direction, att_i = 1
        toLight = unit({position.x, position.y, position.z});
        return 1;
    }
    const DVec3 lightPos{position.x / position.w, position.y / position.w, position.z / position.w};
    const DVec3 offset = lightPos - eyePos;
    const double distance = length(offset);
    toLight = unit(offset);
    const double denominator = double(light.constantAttenuation) + light.linearAttenuation * distance +
                               light.quadraticAttenuation * distance * distance;
    // k0 = k1 = k2 = 0 (or d = 0 with k0 = 0) divides by zero; swgl promises a finite colour and gives 0.
    return denominator > 0 ? 1.0 / denominator : 0.0;
}

// spot_i: (PV . s)^e inside the cone (strictly), 0 outside, 1 for a cutoff of 180.
double spotFactor(const lighting::Light& light, const DVec3& toLight, double margin, bool& nearEdge) {
    if (light.spotCutoff == 180.0f) return 1;
    const DVec3 spotDirection = unit(toDouble(light.eyeSpotDirection));
    const double cosine = -dot(toLight, spotDirection); // PV is the negated VP
    const double cosCutoff = std::cos(double(light.spotCutoff) * std::numbers::pi / 180.0);
    nearEdge = nearEdge || std::fabs(cosine - cosCutoff) < margin;
    nearEdge = nearEdge || (light.spotExponent == 0 && std::fabs(cosine) < margin); // x^0 steps at x = 0
    return cosine > cosCutoff ? mesaPower(cosine, light.spotExponent) : 0.0;
}

// The cosine the specular exponent applies to: n . h (half vector) or r . v (reflection vector).
double specularCosine(const LightingScene& scene, const DVec3& normal, const DVec3& toLight,
                      const DVec3& eyePos) {
    const DVec3 toViewer = scene.model.localViewer ? unit(DVec3{} - eyePos) : DVec3{0, 0, 1};
    if (scene.model.specularModel == lighting::SpecularModel::ReflectionVector) {
        const DVec3 reflected = normal * (2 * dot(normal, toLight)) - toLight;
        return dot(reflected, toViewer);
    }
    return dot(normal, unit(toLight + toViewer));
}

LightTerms lightTerms(const LightingScene& scene, const lighting::Light& light,
                      const lighting::Material& material, const DVec3& eyePos, const DVec3& normal,
                      double margin) {
    LightTerms terms;
    DVec3 toLight;
    const double att = attenuation(light, eyePos, toLight);
    terms.attenuationTimesSpot = att * spotFactor(light, toLight, margin, terms.nearDiscontinuity);
    terms.beyondFloatRange = outsideFloatRange(terms.attenuationTimesSpot);
    terms.ambient = times(rgbOf(material.ambient), rgbOf(light.ambient));
    const double normalDotLight = dot(normal, toLight);
    terms.nearDiscontinuity = terms.nearDiscontinuity || std::fabs(normalDotLight) < margin;
    if (normalDotLight <= 0) return terms; // the diffuse max(n.l, 0) is 0, and f_i = 0
    terms.diffuse = times(rgbOf(material.diffuse), rgbOf(light.diffuse)) * normalDotLight;
    const double cosine = specularCosine(scene, normal, toLight, eyePos);
    terms.nearDiscontinuity =
        terms.nearDiscontinuity || (material.shininess == 0 && std::fabs(cosine) < margin);
    const double highlight = mesaPower(cosine, material.shininess);
    terms.beyondFloatRange = terms.beyondFloatRange || outsideFloatRange(highlight);
    terms.specular = times(rgbOf(material.specular), rgbOf(light.specular)) * highlight;
    return terms;
}

} // namespace

ReferenceColor referenceLighting(const LightingScene& scene, Face face, const DVec3& eyePos,
                                 const DVec3& eyeNormal, const DVec4& vertexColor, double margin) {
    const lighting::Material material = faceMaterial(scene, face, vertexColor);
    const DVec3 normal = face == Face::Back ? eyeNormal * -1.0 : eyeNormal;
    const DVec3 emission = rgbOf(material.emission);
    const DVec3 sceneAmbient = times(rgbOf(material.ambient), rgbOf(scene.model.ambient));
    DVec3 lit = emission + sceneAmbient;
    DVec3 specular;
    ReferenceColor result;
    result.termMagnitude = largest(emission) + largest(sceneAmbient);
    for (int i = 0; i < lighting::kMaxLights; ++i) {
        if (!scene.lightEnabled[i]) continue;
        const LightTerms terms = lightTerms(scene, scene.lights[i], material, eyePos, normal, margin);
        const double scale = terms.attenuationTimesSpot;
        lit = lit + (terms.ambient + terms.diffuse) * scale;
        specular = specular + terms.specular * scale;
        const double lightMagnitude =
            largest(terms.ambient) + largest(terms.diffuse) + largest(terms.specular);
        result.termMagnitude += lightMagnitude * scale;
        result.exponentSensitivity +=
            (largest(terms.specular) * material.shininess + lightMagnitude * scene.lights[i].spotExponent) *
            scale;
        result.nearDiscontinuity = result.nearDiscontinuity || terms.nearDiscontinuity;
        result.beyondFloatRange = result.beyondFloatRange || terms.beyondFloatRange;
    }
    const double alpha = material.diffuse.w;
    if (scene.model.separateSpecular) {
        result.primary = {lit.x, lit.y, lit.z, alpha};
        result.secondary = {specular.x, specular.y, specular.z, 0};
    } else {
        const DVec3 sum = lit + specular;
        result.primary = {sum.x, sum.y, sum.z, alpha};
    }
    return result;
}

namespace {

double entry(const double m[16], int row, int col) {
    return m[col * 4 + row];
}

// The inverse of the upper-left 3x3 of a column-major 4x4, by cofactors; false when singular.
bool inverse3x3(const double m[16], double inv[3][3]) {
    double cofactor[3][3];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
            cofactor[r][c] = entry(m, r1, c1) * entry(m, r2, c2) - entry(m, r1, c2) * entry(m, r2, c1);
        }
    const double determinant =
        entry(m, 0, 0) * cofactor[0][0] + entry(m, 0, 1) * cofactor[0][1] + entry(m, 0, 2) * cofactor[0][2];
    if (determinant == 0 || !std::isfinite(determinant)) return false;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            inv[r][c] = cofactor[c][r] / determinant; // the adjugate over det
    return true;
}

} // namespace

DVec3 referenceEyeNormal(const double modelview[16], const DVec3& objectNormal, bool normalize,
                         bool rescale) {
    double inv[3][3];
    if (!inverse3x3(modelview, inv)) return {};
    const double n[3] = {objectNormal.x, objectNormal.y, objectNormal.z};
    double out[3] = {0, 0, 0};
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            out[c] += n[r] * inv[r][c]; // the row vector n times M^-1
    const DVec3 eyeNormal{out[0], out[1], out[2]};
    if (normalize) return unit(eyeNormal);
    if (rescale) {
        const double rowLength =
            std::sqrt(inv[2][0] * inv[2][0] + inv[2][1] * inv[2][1] + inv[2][2] * inv[2][2]);
        return eyeNormal * (1.0 / rowLength);
    }
    return eyeNormal;
}

double referenceFogFactor(FogMode mode, double density, double start, double end, double z) {
    double factor = 1;
    switch (mode) {
    case FogMode::Linear:
        factor = end == start ? 1.0 : (end - z) / (end - start);
        break;
    case FogMode::Exp:
        factor = std::exp(-density * z);
        break;
    case FogMode::Exp2:
        factor = std::exp(-(density * z) * (density * z));
        break;
    }
    return std::clamp(factor, 0.0, 1.0);
}

} // namespace swgl::reference
