#include "lighting/lighting_model.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace swgl::lighting {

namespace {

Vec3 rgb(const Vec4& color) {
    return {color.x, color.y, color.z};
}
Vec3 multiply(const Vec3& a, const Vec3& b) {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}

// pow as llvmpipe evaluates it for the fixed-function program: exp2(y * log2(x)), so any x <= 0
// (including pow(0, 0)) gives 0.
// The result is capped at FLT_MAX: a non-unit normal (no GL_NORMALIZE) can make x^s overflow, and inf
// times a zero specular colour would be NaN where the highlight should add nothing.
float powerAsMesa(float base, float exponent) {
    return base > 0.0f ? std::min(std::pow(base, exponent), FLT_MAX) : 0.0f;
}

// x^n by repeated squaring, for the fast accuracy mode: the same as powerAsMesa up to a few ulps
// (each squaring rounds) when n is whole and at most 128; otherwise powerAsMesa itself.
float power(const PreparedLighting& lighting, float base, float exponent) {
    const int whole = int(exponent);
    if (!lighting.powersBySquaring || float(whole) != exponent || whole < 0 || whole > 128 || !(base > 0.0f))
        return powerAsMesa(base, exponent);
    float result = 1.0f, square = base;
    for (int n = whole; n != 0; n >>= 1) {
        if (n & 1) result *= square;
        square *= square;
    }
    return std::min(result, FLT_MAX);
}

// Whether |v|^2 is a normal float: components beyond ~1.8e19 overflow the square, below ~1e-19
// underflow it (GL does not bound positions). The usual case, where no rescaling is needed.
bool isNormalSquare(float lengthSquared) {
    return lengthSquared >= FLT_MIN && lengthSquared <= FLT_MAX;
}

// v divided by its largest |component| when |v|^2 would leave float's normal range. The direction is
// unchanged; in range (the usual case) v is returned as it is.
Vec3 withinSquareRange(const Vec3& v) {
    const float lengthSquared = dot(v, v);
    if (isNormalSquare(lengthSquared)) return v;
    const float largest = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    if (!(largest > 0.0f) || !std::isfinite(largest)) return v;
    return {v.x / largest, v.y / largest, v.z / largest};
}

// |v|, also where |v|^2 leaves float's range.
float lengthOf(const Vec3& v) {
    const float lengthSquared = dot(v, v);
    if (isNormalSquare(lengthSquared)) return std::sqrt(lengthSquared); // the usual case
    const Vec3 scaled = withinSquareRange(v);
    if (scaled.x == v.x && scaled.y == v.y && scaled.z == v.z) return std::sqrt(lengthSquared); // 0 or inf
    const float largest = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    return largest * std::sqrt(dot(scaled, scaled));
}

// Unit vector, or zero for a zero (or non-finite) vector.
Vec3 safeNormalize(const Vec3& original) {
    const float originalLengthSquared = dot(original, original);
    // The usual case, decided on the one dot product: what the general path below computes there.
    if (isNormalSquare(originalLengthSquared)) return original * (1.0f / std::sqrt(originalLengthSquared));
    const Vec3 v = withinSquareRange(original);
    const float lengthSquared = dot(v, v);
    if (!(lengthSquared > 0.0f) || !std::isfinite(lengthSquared)) return {0, 0, 0};
    return v * (1.0f / std::sqrt(lengthSquared));
}

PreparedLight prepareLight(const Light& light) {
    PreparedLight prepared;
    prepared.positional = light.eyePosition.w != 0.0f;
    const Vec3 position = {light.eyePosition.x, light.eyePosition.y, light.eyePosition.z};
    if (prepared.positional) {
        prepared.position = position * (1.0f / light.eyePosition.w);
    } else {
        prepared.direction = safeNormalize(position);
        prepared.infiniteHalf = safeNormalize(prepared.direction + Vec3{0, 0, 1});
    }
    // Mesa applies the spot cone to directional lights too; only a cutoff of exactly 180 turns it off.
    prepared.spot = light.spotCutoff != 180.0f;
    prepared.spotDirection = safeNormalize(light.eyeSpotDirection);
    prepared.spotCosCutoff = std::cos(light.spotCutoff * float(M_PI / 180.0));
    prepared.spotExponent = light.spotExponent;
    // Distance attenuation is skipped for directional lights (section 2.14.1).
    prepared.attenuated =
        prepared.positional && (light.constantAttenuation != 1.0f || light.linearAttenuation != 0.0f ||
                                light.quadraticAttenuation != 0.0f);
    prepared.constantAttenuation = light.constantAttenuation;
    prepared.linearAttenuation = light.linearAttenuation;
    prepared.quadraticAttenuation = light.quadraticAttenuation;
    prepared.ambient = rgb(light.ambient);
    prepared.diffuse = rgb(light.diffuse);
    prepared.specular = rgb(light.specular);
    return prepared;
}

// The product of distance attenuation and spot factor for one light, and the unit vector to it.
struct LightIncidence {
    Vec3 toLight;
    float factor;
};

LightIncidence incidence(const PreparedLighting& lighting, const PreparedLight& light, const Vec3& eyePos) {
    LightIncidence result{light.direction, 1.0f};
    if (light.positional) {
        const Vec3 offset = light.position - eyePos;
        const float lengthSquared = dot(offset, offset);
        // In float's normal range (the usual case) the length serves both the direction and the
        // attenuation; these are the very operations safeNormalize and lengthOf would do.
        const bool usualRange = isNormalSquare(lengthSquared);
        const float usualDistance = usualRange ? std::sqrt(lengthSquared) : 0.0f;
        result.toLight = usualRange ? offset * (1.0f / usualDistance) : safeNormalize(offset);
        if (light.attenuated) {
            const float distance = usualRange ? usualDistance : lengthOf(offset);
            const float denominator = light.constantAttenuation + light.linearAttenuation * distance +
                                      light.quadraticAttenuation * distance * distance;
            // All-zero attenuation at d = 0 would divide by zero; GL leaves it undefined, we keep it finite.
            result.factor = denominator > 0.0f ? 1.0f / denominator : 0.0f;
        }
    }
    if (light.spot) {
        const float spotCos = -dot(result.toLight, light.spotDirection);
        // Strict, as Mesa tests it: a vertex exactly on the cone's edge is outside.
        result.factor *= spotCos > light.spotCosCutoff ? power(lighting, spotCos, light.spotExponent) : 0.0f;
    }
    return result;
}

// (n . h) for GL's half-vector model, or (r . v) for the classic reflection-vector model.
float specularCosine(const PreparedLighting& lighting, const PreparedLight& light, const Vec3& toLight,
                     const Vec3& eyePos, const Vec3& normal, float normalDotLight) {
    const Vec3 toViewer = lighting.localViewer ? safeNormalize(Vec3{0, 0, 0} - eyePos) : Vec3{0, 0, 1};
    if (lighting.specularModel == SpecularModel::ReflectionVector) {
        const Vec3 reflected = normal * (2.0f * normalDotLight) - toLight;
        return dot(reflected, toViewer);
    }
    const Vec3 half =
        (!light.positional && !lighting.localViewer) ? light.infiniteHalf : safeNormalize(toLight + toViewer);
    return dot(normal, half);
}

} // namespace

PreparedLighting prepareLighting(const Light* lights, const bool* lightEnabled, const LightModel& model,
                                 bool colorMaterialEnabled, const ColorMaterial& colorMaterial) {
    PreparedLighting prepared;
    for (int i = 0; i < kMaxLights; ++i)
        if (lightEnabled[i]) prepared.lights[prepared.lightCount++] = prepareLight(lights[i]);
    prepared.modelAmbient = rgb(model.ambient);
    prepared.localViewer = model.localViewer;
    prepared.twoSide = model.twoSide;
    prepared.separateSpecular = model.separateSpecular;
    prepared.specularModel = model.specularModel;
    prepared.colorMaterial = colorMaterialEnabled;
    prepared.colorMaterialMode = colorMaterial;
    return prepared;
}

Material effectiveMaterial(const PreparedLighting& lighting, const Material& material, bool backFace,
                           const Vec4& vertexColor) {
    Material result = material;
    const bool tracksFace = backFace ? lighting.colorMaterialMode.back : lighting.colorMaterialMode.front;
    if (lighting.colorMaterial && tracksFace)
        applyColorMaterial(lighting.colorMaterialMode.property, vertexColor, result);
    return result;
}

LitColor evaluateLighting(const PreparedLighting& lighting, const Material& material, const Vec3& eyePos,
                          const Vec3& eyeNormal) {
    Vec3 color = rgb(material.emission) + multiply(lighting.modelAmbient, rgb(material.ambient));
    Vec3 specular{0, 0, 0};
    for (int i = 0; i < lighting.lightCount; ++i) {
        const PreparedLight& light = lighting.lights[i];
        const LightIncidence lit = incidence(lighting, light, eyePos);
        if (lit.factor == 0.0f) continue;
        Vec3 contribution = multiply(light.ambient, rgb(material.ambient));
        const float normalDotLight = dot(eyeNormal, lit.toLight);
        if (normalDotLight > 0.0f) {
            contribution = contribution + multiply(light.diffuse, rgb(material.diffuse)) * normalDotLight;
            // The specular term is zero on the unlit side (n . l <= 0), as in Mesa.
            const float cosine =
                specularCosine(lighting, light, lit.toLight, eyePos, eyeNormal, normalDotLight);
            const float highlight = power(lighting, cosine, material.shininess);
            specular = specular + multiply(light.specular, rgb(material.specular)) * (highlight * lit.factor);
        }
        color = color + contribution * lit.factor;
    }
    LitColor result;
    const float alpha = material.diffuse.w; // the lit alpha is the material's diffuse alpha
    if (lighting.separateSpecular) {
        result.primary = {color.x, color.y, color.z, alpha};
        result.secondary = {specular.x, specular.y, specular.z, 0};
    } else {
        result.primary = {color.x + specular.x, color.y + specular.y, color.z + specular.z, alpha};
        result.secondary = {0, 0, 0, 0};
    }
    return result;
}

} // namespace swgl::lighting
