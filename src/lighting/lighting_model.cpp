#include "lighting/lighting_model.h"

#include "lighting/power_kernel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace swgl::lighting {

namespace {

template <class Real> Vector3<Real> rgb(const Vec4& color) {
    return {Real(color.x), Real(color.y), Real(color.z)};
}
template <class Real> Vector3<Real> multiply(const Vector3<Real>& a, const Vector3<Real>& b) {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}

// power_kernel.h's policy for one double at a time.
struct ScalarDoubles {
    using Real = double;
    static double set1(double value) { return value; }
    static double add(double a, double b) { return a + b; }
    static double sub(double a, double b) { return a - b; }
    static double mul(double a, double b) { return a * b; }
    static double div(double a, double b) { return a / b; }
    static double min(double a, double b) { return std::min(a, b); }
    static double max(double a, double b) { return std::max(a, b); }
    static double roundToNearest(double value) { return std::nearbyint(value); } // the default mode: even
    static double powerOfTwo(double whole) {
        const uint64_t bits = uint64_t(int64_t(whole) + 1023) << 52;
        double result;
        std::memcpy(&result, &bits, sizeof(result));
        return result;
    }
};

// pow as llvmpipe evaluates it for the fixed-function program: exp2(y * log2(x)), so any x <= 0
// (including pow(0, 0)) gives 0. The float path's usual powers are power_kernel.h's (what the
// eight-wide lighting computes too); the reference and the unusual ones (a subnormal or infinite x)
// are std::pow's.
// The result is capped at the largest finite value: a non-unit normal (no GL_NORMALIZE) can make x^s
// overflow, and inf times a zero specular colour would be NaN where the highlight should add nothing.
template <class Real> Real powerAsMesa(Real base, Real exponent) {
    if constexpr (std::is_same_v<Real, float>) {
        if (isUsualPower(base, exponent)) {
            if (isWholeExponent(exponent)) return float(wholePower<ScalarDoubles>(base, int(exponent)));
            const SplitFloat split = splitFloat(base);
            return float(powerOfSplit<ScalarDoubles>(split.mantissa, split.binaryExponent, exponent));
        }
    }
    return base > Real(0) ? std::min(std::pow(base, exponent), std::numeric_limits<Real>::max()) : Real(0);
}

// x^n by repeated squaring, for the fast accuracy mode: the same as powerAsMesa up to a few ulps
// (each squaring rounds) when n is whole and at most 128; otherwise powerAsMesa itself.
template <class Real> Real power(const BasicPreparedLighting<Real>& lighting, Real base, Real exponent) {
    if (!lighting.powersBySquaring || !isWholeExponent(exponent) || !(base > Real(0)))
        return powerAsMesa(base, exponent);
    Real result = 1, square = base;
    for (int n = int(exponent); n != 0; n >>= 1) {
        if (n & 1) result *= square;
        square *= square;
    }
    return std::min(result, std::numeric_limits<Real>::max());
}

// Whether |v|^2 is a normal number: float components beyond ~1.8e19 overflow the square, below ~1e-19
// underflow it (GL does not bound positions). The usual case, where no rescaling is needed.
template <class Real> bool isNormalSquare(Real lengthSquared) {
    return lengthSquared >= std::numeric_limits<Real>::min() &&
           lengthSquared <= std::numeric_limits<Real>::max();
}

// v divided by its largest |component| when |v|^2 would leave the normal range. The direction is
// unchanged; in range (the usual case) v is returned as it is.
template <class Real> Vector3<Real> withinSquareRange(const Vector3<Real>& v) {
    const Real lengthSquared = dot(v, v);
    if (isNormalSquare(lengthSquared)) return v;
    const Real largest = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    if (!(largest > Real(0)) || !std::isfinite(largest)) return v;
    return {v.x / largest, v.y / largest, v.z / largest};
}

// |v|, also where |v|^2 leaves the normal range.
template <class Real> Real lengthOf(const Vector3<Real>& v) {
    const Real lengthSquared = dot(v, v);
    if (isNormalSquare(lengthSquared)) return std::sqrt(lengthSquared); // the usual case
    const Vector3<Real> scaled = withinSquareRange(v);
    if (scaled.x == v.x && scaled.y == v.y && scaled.z == v.z) return std::sqrt(lengthSquared); // 0 or inf
    const Real largest = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    return largest * std::sqrt(dot(scaled, scaled));
}

// Unit vector, or zero for a zero (or non-finite) vector.
template <class Real> Vector3<Real> safeNormalize(const Vector3<Real>& original) {
    const Real originalLengthSquared = dot(original, original);
    // The usual case, decided on the one dot product: what the general path below computes there.
    if (isNormalSquare(originalLengthSquared)) return original * (Real(1) / std::sqrt(originalLengthSquared));
    const Vector3<Real> v = withinSquareRange(original);
    const Real lengthSquared = dot(v, v);
    if (!(lengthSquared > Real(0)) || !std::isfinite(lengthSquared)) return {0, 0, 0};
    return v * (Real(1) / std::sqrt(lengthSquared));
}

// The spot cone's cosine as Mesa 22 keeps it (main/light.c, at glLight time): the angle in double,
// rounded to float, its float cosine, a negative one (a cutoff of 90: cos(float(pi / 2)) = -4.4e-8)
// taken as 0, so that a vertex at exactly 90 degrees is outside. The reference mode keeps the double.
template <class Real> Real spotCosCutoff(float cutoff) {
    const double angle = double(cutoff) * M_PI / 180.0;
    if constexpr (std::is_same_v<Real, float>) return std::max(std::cos(float(angle)), 0.0f);
    return std::cos(angle);
}

// The spot direction as Mesa 22 normalises it at validate time: twice in float (its light.c
// normalises the eye-space copy, then the result once more), which moves the last bit now and then.
template <class Real> Vector3<Real> spotUnitDirection(const Vec3& eyeSpotDirection) {
    const Vector3<Real> once = safeNormalize(convertVector<Real>(eyeSpotDirection));
    if constexpr (std::is_same_v<Real, float>) return safeNormalize(once);
    return once;
}

template <class Real> BasicPreparedLight<Real> prepareLight(const Light& light) {
    BasicPreparedLight<Real> prepared;
    prepared.positional = light.eyePosition.w != 0.0f;
    const Vector3<Real> position = rgb<Real>(light.eyePosition); // xyz
    if (prepared.positional) {
        prepared.position = position * (Real(1) / Real(light.eyePosition.w));
    } else {
        prepared.direction = safeNormalize(position);
        prepared.infiniteHalf = safeNormalize(prepared.direction + Vector3<Real>{0, 0, 1});
    }
    // Mesa applies the spot cone to directional lights too; only a cutoff of exactly 180 turns it off.
    prepared.spot = light.spotCutoff != 180.0f;
    prepared.spotDirection = spotUnitDirection<Real>(light.eyeSpotDirection);
    prepared.spotCosCutoff = spotCosCutoff<Real>(light.spotCutoff);
    prepared.spotExponent = light.spotExponent;
    // Distance attenuation is skipped for directional lights (section 2.14.1).
    prepared.attenuated =
        prepared.positional && (light.constantAttenuation != 1.0f || light.linearAttenuation != 0.0f ||
                                light.quadraticAttenuation != 0.0f);
    prepared.constantAttenuation = light.constantAttenuation;
    prepared.linearAttenuation = light.linearAttenuation;
    prepared.quadraticAttenuation = light.quadraticAttenuation;
    prepared.ambient = rgb<Real>(light.ambient);
    prepared.diffuse = rgb<Real>(light.diffuse);
    prepared.specular = rgb<Real>(light.specular);
    prepared.hasSpecular = light.specular.x != 0.0f || light.specular.y != 0.0f || light.specular.z != 0.0f;
    return prepared;
}

// The cosine between the spot direction and the way from the light to the vertex, -(toLight . dir),
// summed as llvmpipe sums its DP3 (measured on the spot_cone_edge_ulps scene: x + (y + z), no fused
// multiply-add), since the cone's edge compares it with the cutoff to the last bit.
template <class Real> Real spotCosine(const Vector3<Real>& toLight, const Vector3<Real>& spotDirection) {
    return -(toLight.x * spotDirection.x + (toLight.y * spotDirection.y + toLight.z * spotDirection.z));
}

// The product of distance attenuation and spot factor for one light, and the unit vector to it.
template <class Real> struct LightIncidence {
    Vector3<Real> toLight;
    Real factor;
};

template <class Real>
LightIncidence<Real> incidence(const BasicPreparedLighting<Real>& lighting,
                               const BasicPreparedLight<Real>& light, const Vector3<Real>& eyePos) {
    LightIncidence<Real> result{light.direction, Real(1)};
    if (light.positional) {
        const Vector3<Real> offset = light.position - eyePos;
        const Real lengthSquared = dot(offset, offset);
        // In the normal range (the usual case) the length serves both the direction and the
        // attenuation; these are the very operations safeNormalize and lengthOf would do.
        const bool usualRange = isNormalSquare(lengthSquared);
        const Real usualDistance = usualRange ? std::sqrt(lengthSquared) : Real(0);
        result.toLight = usualRange ? offset * (Real(1) / usualDistance) : safeNormalize(offset);
        if (light.attenuated) {
            const Real distance = usualRange ? usualDistance : lengthOf(offset);
            const Real denominator = light.constantAttenuation + light.linearAttenuation * distance +
                                     light.quadraticAttenuation * distance * distance;
            // All-zero attenuation at d = 0 would divide by zero; GL leaves it undefined, we keep it finite.
            result.factor = denominator > Real(0) ? Real(1) / denominator : Real(0);
        }
    }
    if (light.spot) {
        const Real spotCos = spotCosine(result.toLight, light.spotDirection);
        // Strict, as Mesa tests it: a vertex exactly on the cone's edge is outside.
        result.factor *=
            spotCos > light.spotCosCutoff ? power(lighting, spotCos, light.spotExponent) : Real(0);
    }
    return result;
}

// (n . h) for GL's half-vector model, or (r . v) for the classic reflection-vector model.
template <class Real>
Real specularCosine(const BasicPreparedLighting<Real>& lighting, const BasicPreparedLight<Real>& light,
                    const Vector3<Real>& toLight, const Vector3<Real>& eyePos, const Vector3<Real>& normal,
                    Real normalDotLight) {
    const Vector3<Real> toViewer =
        lighting.localViewer ? safeNormalize(Vector3<Real>{0, 0, 0} - eyePos) : Vector3<Real>{0, 0, 1};
    if (lighting.specularModel == SpecularModel::ReflectionVector) {
        const Vector3<Real> reflected = normal * (Real(2) * normalDotLight) - toLight;
        return dot(reflected, toViewer);
    }
    const Vector3<Real> half =
        (!light.positional && !lighting.localViewer) ? light.infiniteHalf : safeNormalize(toLight + toViewer);
    return dot(normal, half);
}

} // namespace

template <class Real>
BasicPreparedLighting<Real> prepareLighting(const Light* lights, const bool* lightEnabled,
                                            const LightModel& model, bool colorMaterialEnabled,
                                            const ColorMaterial& colorMaterial) {
    BasicPreparedLighting<Real> prepared;
    for (int i = 0; i < kMaxLights; ++i)
        if (lightEnabled[i]) prepared.lights[prepared.lightCount++] = prepareLight<Real>(lights[i]);
    prepared.modelAmbient = rgb<Real>(model.ambient);
    prepared.localViewer = model.localViewer;
    prepared.twoSide = model.twoSide;
    prepared.separateSpecular = model.separateSpecular;
    prepared.specularModel = model.specularModel;
    prepared.colorMaterial = colorMaterialEnabled;
    prepared.colorMaterialMode = colorMaterial;
    return prepared;
}

template <class Real>
BasicLitColor<Real> evaluateLighting(const BasicPreparedLighting<Real>& lighting, const Material& material,
                                     const Vector3<Real>& eyePos, const Vector3<Real>& eyeNormal) {
    Vector3<Real> color =
        rgb<Real>(material.emission) + multiply(lighting.modelAmbient, rgb<Real>(material.ambient));
    Vector3<Real> specular{0, 0, 0};
    // A black specular colour (the default material's) makes the highlight add exactly zero: no pow.
    const bool materialSpecular =
        material.specular.x != 0.0f || material.specular.y != 0.0f || material.specular.z != 0.0f;
    for (int i = 0; i < lighting.lightCount; ++i) {
        const BasicPreparedLight<Real>& light = lighting.lights[i];
        const LightIncidence<Real> lit = incidence(lighting, light, eyePos);
        if (lit.factor == Real(0)) continue;
        Vector3<Real> contribution = multiply(light.ambient, rgb<Real>(material.ambient));
        const Real normalDotLight = dot(eyeNormal, lit.toLight);
        if (normalDotLight > Real(0))
            contribution =
                contribution + multiply(light.diffuse, rgb<Real>(material.diffuse)) * normalDotLight;
        // The specular term is zero on the unlit side (n . l <= 0), as in Mesa.
        if (normalDotLight > Real(0) && light.hasSpecular && materialSpecular) {
            const Real cosine =
                specularCosine(lighting, light, lit.toLight, eyePos, eyeNormal, normalDotLight);
            const Real highlight = power(lighting, cosine, Real(material.shininess));
            specular =
                specular + multiply(light.specular, rgb<Real>(material.specular)) * (highlight * lit.factor);
        }
        color = color + contribution * lit.factor;
    }
    BasicLitColor<Real> result;
    const Real alpha = material.diffuse.w; // the lit alpha is the material's diffuse alpha
    if (lighting.separateSpecular) {
        result.primary = {color.x, color.y, color.z, alpha};
        result.secondary = {specular.x, specular.y, specular.z, 0};
    } else {
        result.primary = {color.x + specular.x, color.y + specular.y, color.z + specular.z, alpha};
        result.secondary = {0, 0, 0, 0};
    }
    return result;
}

float powerOf(const PreparedLighting& lighting, float base, float exponent) {
    return power(lighting, base, exponent);
}

template PreparedLighting prepareLighting<float>(const Light*, const bool*, const LightModel&, bool,
                                                 const ColorMaterial&);
template ReferenceLighting prepareLighting<double>(const Light*, const bool*, const LightModel&, bool,
                                                   const ColorMaterial&);
template LitColor evaluateLighting<float>(const PreparedLighting&, const Material&, const Vec3&, const Vec3&);
template BasicLitColor<double> evaluateLighting<double>(const ReferenceLighting&, const Material&,
                                                        const Vector3<double>&, const Vector3<double>&);

} // namespace swgl::lighting
