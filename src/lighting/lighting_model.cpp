#include "lighting/lighting_model.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace swgl::lighting {

namespace {

Vec3 rgb(const Vec4& color) {
    return {color.x, color.y, color.z};
}
Vec3 multiply(const Vec3& a, const Vec3& b) {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}

// The two accuracy modes of the lighting equation (PreparedLighting::fastMath). Precise: libm's pow and
// a correctly rounded square root, matching llvmpipe to an LSB. Fast: approximations (relative error
// about 1e-4 for pow, 1e-7 for the inverse square root) that bench/ measures as error
// against speed.
struct PreciseMath {
    static float pow(float base, float exponent) { return std::pow(base, exponent); }
    static float inverseSqrt(float value) { return 1.0f / std::sqrt(value); }
    // sqrt(value), given inverseSqrt(value) already (the fast mode reuses it).
    static float sqrtGivenInverse(float value, float) { return std::sqrt(value); }
};

struct FastMath {
    static float fromBits(uint32_t bits) {
        float value;
        std::memcpy(&value, &bits, 4);
        return value;
    }
    static uint32_t bitsOf(float value) {
        uint32_t bits;
        std::memcpy(&bits, &value, 4);
        return bits;
    }
    // 2^x for x <= 0 (the equation raises values in (0, 1] to powers >= 0): the integer part goes
    // straight into the exponent field, the fraction through a degree-5 polynomial.
    static float exp2(float x) {
        if (!(x >= -126.0f)) return 0.0f; // also NaN
        int whole = int(x);
        if (float(whole) > x) --whole; // floor
        const float f = x - float(whole);
        const float poly =
            1.0f +
            f * (0.6931472f + f * (0.2402265f + f * (0.05550411f + f * (0.009618129f + f * 0.001333355f))));
        return poly * fromBits(uint32_t(whole + 127) << 23);
    }
    // log2 of a positive normal float: the exponent field plus log2 of the mantissa m in [1, 2), as
    // 2 atanh((m - 1) / (m + 1)) / ln 2 by its series.
    static float log2(float value) {
        const uint32_t bits = bitsOf(value);
        const int exponent = int((bits >> 23) & 0xFF) - 127;
        const float mantissa = fromBits((bits & 0x007FFFFFu) | 0x3F800000u);
        const float t = (mantissa - 1.0f) / (mantissa + 1.0f);
        const float t2 = t * t;
        const float series = t * (2.0f + t2 * (0.6666667f + t2 * (0.4f + t2 * 0.2857143f)));
        return float(exponent) + series * 1.442695f;
    }
    static float pow(float base, float exponent) {
        if (exponent == 0.0f) return 1.0f;
        if (base >= 1.0f) return std::pow(base, exponent); // beyond the range the polynomials cover
        return exp2(exponent * log2(base));
    }
    // The CPU's reciprocal square root estimate (12 bits; its exact value differs between CPU makers)
    // and one Newton step: about 23 bits.
    static float inverseSqrt(float value) {
#if defined(__SSE__)
        const float estimate = _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(value)));
        return estimate * (1.5f - 0.5f * value * estimate * estimate);
#else
        return 1.0f / std::sqrt(value);
#endif
    }
    static float sqrtGivenInverse(float value, float inverse) {
        return value * inverse;
    }
};

// pow as llvmpipe evaluates it for the fixed-function program: exp2(y * log2(x)), so any x <= 0
// (including pow(0, 0)) gives 0.
// The result is capped at FLT_MAX: a non-unit normal (no GL_NORMALIZE) can make x^s overflow, and inf
// times a zero specular colour would be NaN where the highlight should add nothing.
template <class Math> float powerAsMesa(float base, float exponent) {
    return base > 0.0f ? std::min(Math::pow(base, exponent), FLT_MAX) : 0.0f;
}

// v divided by its largest |component| when |v|^2 would leave float's normal range: components beyond
// ~1.8e19 overflow the square, below ~1e-19 underflow it (GL does not bound positions). The direction
// is unchanged; in range (the usual case) v is returned as it is.
Vec3 withinSquareRange(const Vec3& v) {
    const float lengthSquared = dot(v, v);
    if (lengthSquared >= FLT_MIN && lengthSquared <= FLT_MAX) return v;
    const float largest = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    if (!(largest > 0.0f) || !std::isfinite(largest)) return v;
    return {v.x / largest, v.y / largest, v.z / largest};
}

// |v|, also where |v|^2 leaves float's range.
float lengthOf(const Vec3& v) {
    const float lengthSquared = dot(v, v);
    const Vec3 scaled = withinSquareRange(v);
    if (scaled.x == v.x && scaled.y == v.y && scaled.z == v.z) return std::sqrt(lengthSquared); // usual case
    const float largest = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    return largest * std::sqrt(dot(scaled, scaled));
}

// Unit vector, or zero for a zero (or non-finite) vector.
template <class Math = PreciseMath> Vec3 safeNormalize(const Vec3& original) {
    const Vec3 v = withinSquareRange(original);
    const float lengthSquared = dot(v, v);
    if (!(lengthSquared > 0.0f) || !std::isfinite(lengthSquared)) return {0, 0, 0};
    return v * Math::inverseSqrt(lengthSquared);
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

template <class Math> LightIncidence incidence(const PreparedLight& light, const Vec3& eyePos) {
    LightIncidence result{light.direction, 1.0f};
    if (light.positional) {
        const Vec3 offset = light.position - eyePos;
        const float lengthSquared = dot(offset, offset);
        // In float's normal range (the usual case) the length serves both the direction and the
        // attenuation; these are the very operations safeNormalize and lengthOf would do.
        const bool usualRange = lengthSquared >= FLT_MIN && lengthSquared <= FLT_MAX;
        const float inverseDistance = usualRange ? Math::inverseSqrt(lengthSquared) : 0.0f;
        result.toLight = usualRange ? offset * inverseDistance : safeNormalize<Math>(offset);
        if (light.attenuated) {
            const float distance =
                usualRange ? Math::sqrtGivenInverse(lengthSquared, inverseDistance) : lengthOf(offset);
            const float denominator = light.constantAttenuation + light.linearAttenuation * distance +
                                      light.quadraticAttenuation * distance * distance;
            // All-zero attenuation at d = 0 would divide by zero; GL leaves it undefined, we keep it finite.
            result.factor = denominator > 0.0f ? 1.0f / denominator : 0.0f;
        }
    }
    if (light.spot) {
        const float spotCos = -dot(result.toLight, light.spotDirection);
        // Strict, as Mesa tests it: a vertex exactly on the cone's edge is outside.
        result.factor *=
            spotCos > light.spotCosCutoff ? powerAsMesa<Math>(spotCos, light.spotExponent) : 0.0f;
    }
    return result;
}

// (n . h) for GL's half-vector model, or (r . v) for the classic reflection-vector model.
template <class Math>
float specularCosine(const PreparedLighting& lighting, const PreparedLight& light, const Vec3& toLight,
                     const Vec3& eyePos, const Vec3& normal, float normalDotLight) {
    const Vec3 toViewer = lighting.localViewer ? safeNormalize<Math>(Vec3{0, 0, 0} - eyePos) : Vec3{0, 0, 1};
    if (lighting.specularModel == SpecularModel::ReflectionVector) {
        const Vec3 reflected = normal * (2.0f * normalDotLight) - toLight;
        return dot(reflected, toViewer);
    }
    const Vec3 half = (!light.positional && !lighting.localViewer) ? light.infiniteHalf
                                                                   : safeNormalize<Math>(toLight + toViewer);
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

namespace {

template <class Math>
LitColor evaluateWith(const PreparedLighting& lighting, const Material& material, const Vec3& eyePos,
                      const Vec3& eyeNormal) {
    Vec3 color = rgb(material.emission) + multiply(lighting.modelAmbient, rgb(material.ambient));
    Vec3 specular{0, 0, 0};
    for (int i = 0; i < lighting.lightCount; ++i) {
        const PreparedLight& light = lighting.lights[i];
        const LightIncidence lit = incidence<Math>(light, eyePos);
        if (lit.factor == 0.0f) continue;
        Vec3 contribution = multiply(light.ambient, rgb(material.ambient));
        const float normalDotLight = dot(eyeNormal, lit.toLight);
        if (normalDotLight > 0.0f) {
            contribution = contribution + multiply(light.diffuse, rgb(material.diffuse)) * normalDotLight;
            // The specular term is zero on the unlit side (n . l <= 0), as in Mesa.
            const float cosine =
                specularCosine<Math>(lighting, light, lit.toLight, eyePos, eyeNormal, normalDotLight);
            const float highlight = powerAsMesa<Math>(cosine, material.shininess);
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

} // namespace

LitColor evaluateLighting(const PreparedLighting& lighting, const Material& material, const Vec3& eyePos,
                          const Vec3& eyeNormal) {
    if (lighting.fastMath) return evaluateWith<FastMath>(lighting, material, eyePos, eyeNormal);
    return evaluateWith<PreciseMath>(lighting, material, eyePos, eyeNormal);
}

} // namespace swgl::lighting
