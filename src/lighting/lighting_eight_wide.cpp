// evaluateLighting<float> (lighting_model.cpp) for eight vertices at once. This file alone in the
// lighting module is compiled with -mavx2 (without FMA contraction) and only called where
// hasEightWideLighting() says the CPU has AVX2 (raster::hasEightWidePath(), which SWGL_SIMD=sse2 turns
// off too). Each lane does the scalar code's float operations in
// its order: its branches become selects (a skipped term leaves the sum as it was, not + 0), its
// unusual-range paths send the lane back to the scalar code, and pow is power_kernel.h's, as the
// scalar code's.

#include "lighting/lighting_eight_wide.h"

#include "lighting/power_kernel.h"
#include "raster/simple_span.h"

#include <cfloat>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace swgl::lighting {

#if defined(__AVX2__)

namespace {

using Lanes = __m256;

struct Vec3Lanes {
    Lanes x, y, z;
};

Lanes broadcast(float value) {
    return _mm256_set1_ps(value);
}
Vec3Lanes broadcast(const Vec3& v) {
    return {broadcast(v.x), broadcast(v.y), broadcast(v.z)};
}
Lanes add(Lanes a, Lanes b) {
    return _mm256_add_ps(a, b);
}
Lanes mul(Lanes a, Lanes b) {
    return _mm256_mul_ps(a, b);
}
Vec3Lanes add(const Vec3Lanes& a, const Vec3Lanes& b) {
    return {add(a.x, b.x), add(a.y, b.y), add(a.z, b.z)};
}
Vec3Lanes subtract(const Vec3Lanes& a, const Vec3Lanes& b) {
    return {_mm256_sub_ps(a.x, b.x), _mm256_sub_ps(a.y, b.y), _mm256_sub_ps(a.z, b.z)};
}
Vec3Lanes scale(const Vec3Lanes& v, Lanes s) {
    return {mul(v.x, s), mul(v.y, s), mul(v.z, s)};
}
// a.x * b.x + a.y * b.y + a.z * b.z, summed left to right as vec.h's dot.
Lanes dot(const Vec3Lanes& a, const Vec3Lanes& b) {
    return add(add(mul(a.x, b.x), mul(a.y, b.y)), mul(a.z, b.z));
}
Lanes reciprocal(Lanes value) {
    return _mm256_div_ps(broadcast(1.0f), value);
}
// where ? a : b, lane by lane.
Lanes select(Lanes where, Lanes a, Lanes b) {
    return _mm256_blendv_ps(b, a, where);
}
Vec3Lanes select(Lanes where, const Vec3Lanes& a, const Vec3Lanes& b) {
    return {select(where, a.x, b.x), select(where, a.y, b.y), select(where, a.z, b.z)};
}
Lanes greaterThan(Lanes a, Lanes b) {
    return _mm256_cmp_ps(a, b, _CMP_GT_OQ);
}
bool noLane(Lanes mask) {
    return _mm256_movemask_ps(mask) == 0;
}

// Lanes whose squared length is a normal float (lighting_model.cpp's isNormalSquare): the usual case,
// where the scalar code takes its short path.
Lanes isNormalSquare(Lanes lengthSquared) {
    return _mm256_and_ps(_mm256_cmp_ps(lengthSquared, broadcast(FLT_MIN), _CMP_GE_OQ),
                         _mm256_cmp_ps(lengthSquared, broadcast(FLT_MAX), _CMP_LE_OQ));
}

// The vertices' state while the lights are summed, and the lanes the scalar code must redo.
struct LaneState {
    Vec3Lanes eyePos, normal;
    Vec3Lanes color, specular;
    int scalarLanes = 0; // bit per lane
};

// safeNormalize's usual case; lanes outside it are marked for the scalar code.
Vec3Lanes normalizeUsual(const Vec3Lanes& v, LaneState& state) {
    const Lanes lengthSquared = dot(v, v);
    state.scalarLanes |= _mm256_movemask_ps(isNormalSquare(lengthSquared)) ^ 0xFF;
    return scale(v, reciprocal(_mm256_sqrt_ps(lengthSquared)));
}

// normalize() in lanes: v * (1 / |v|), or v itself where |v| is not above 0.
Vec3Lanes normalizeOrKeep(const Vec3Lanes& v) {
    const Lanes length = _mm256_sqrt_ps(dot(v, v));
    return select(greaterThan(length, broadcast(0.0f)), scale(v, reciprocal(length)), v);
}

// value > 0 ? min(value, 1) : 0 (NaN: 0), lane by lane.
Lanes clampToUnit(Lanes value) {
    return select(greaterThan(value, broadcast(0.0f)), _mm256_min_ps(value, broadcast(1.0f)),
                  broadcast(0.0f));
}

// power_kernel.h's policy for four doubles a register.
struct FourDoubles {
    using Real = __m256d;
    static Real set1(double value) { return _mm256_set1_pd(value); }
    static Real add(Real a, Real b) { return _mm256_add_pd(a, b); }
    static Real sub(Real a, Real b) { return _mm256_sub_pd(a, b); }
    static Real mul(Real a, Real b) { return _mm256_mul_pd(a, b); }
    static Real div(Real a, Real b) { return _mm256_div_pd(a, b); }
    // std::min(a, b) and std::max(a, b) for numbers: b < a ? b : a, a < b ? b : a.
    static Real min(Real a, Real b) { return _mm256_min_pd(b, a); }
    static Real max(Real a, Real b) { return _mm256_max_pd(b, a); }
    static Real roundToNearest(Real value) {
        return _mm256_round_pd(value, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    }
    static Real powerOfTwo(Real whole) {
        const __m256i biased =
            _mm256_add_epi64(_mm256_cvtepi32_epi64(_mm256_cvtpd_epi32(whole)), _mm256_set1_epi64x(1023));
        return _mm256_castsi256_pd(_mm256_slli_epi64(biased, 52));
    }
};

// power_kernel.h's x^y in every lane (splitFloat's steps on eight floats, then four doubles at a time);
// lanes whose base is not a positive normal float get a meaningless value.
Lanes usualPower(Lanes base, float exponent) {
    if (isWholeExponent(exponent)) {
        const int whole = int(exponent);
        const __m256d low = wholePower<FourDoubles>(_mm256_cvtps_pd(_mm256_castps256_ps128(base)), whole);
        const __m256d high = wholePower<FourDoubles>(_mm256_cvtps_pd(_mm256_extractf128_ps(base, 1)), whole);
        return _mm256_set_m128(_mm256_cvtpd_ps(high), _mm256_cvtpd_ps(low));
    }
    const __m256i bits = _mm256_castps_si256(base);
    const __m256i mantissaBits =
        _mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi32(0x7FFFFF)), _mm256_set1_epi32(0x3F800000));
    Lanes mantissa = _mm256_castsi256_ps(mantissaBits);
    __m256i binaryExponent = _mm256_sub_epi32(_mm256_srli_epi32(bits, 23), _mm256_set1_epi32(127));
    const Lanes halve = _mm256_cmp_ps(mantissa, broadcast(kSqrtTwo), _CMP_GE_OQ);
    mantissa = select(halve, mul(mantissa, broadcast(0.5f)), mantissa);
    binaryExponent = _mm256_sub_epi32(binaryExponent, _mm256_castps_si256(halve)); // + 1 where halved
    const __m256d exponentLanes = _mm256_set1_pd(exponent);
    const __m256d low =
        powerOfSplit<FourDoubles>(_mm256_cvtps_pd(_mm256_castps256_ps128(mantissa)),
                                  _mm256_cvtepi32_pd(_mm256_castsi256_si128(binaryExponent)), exponentLanes);
    const __m256d high = powerOfSplit<FourDoubles>(
        _mm256_cvtps_pd(_mm256_extractf128_ps(mantissa, 1)),
        _mm256_cvtepi32_pd(_mm256_extracti128_si256(binaryExponent, 1)), exponentLanes);
    return _mm256_set_m128(_mm256_cvtpd_ps(high), _mm256_cvtpd_ps(low));
}

// The fast mode's x^n by repeated squaring (lighting_model.cpp's power), the same products in every lane.
Lanes powerBySquaring(Lanes base, int whole) {
    Lanes result = broadcast(1.0f), square = base;
    for (int n = whole; n != 0; n >>= 1) {
        if (n & 1) result = mul(result, square);
        square = mul(square, square);
    }
    return _mm256_min_ps(broadcast(FLT_MAX),
                         result); // std::min(result, FLT_MAX), operands as minps takes them
}

// powerOf(base) in the lanes of `wanted`, 0 elsewhere. The usual bases in lanes; the others (rare:
// a subnormal or infinite base, or an exponent beyond GL's range) through powerOf one lane at a time.
Lanes powerWhere(const PreparedLighting& lighting, Lanes wanted, Lanes base, float exponent) {
    const Lanes positive = greaterThan(base, _mm256_setzero_ps());
    if (lighting.powersBySquaring && isWholeExponent(exponent))
        return _mm256_and_ps(_mm256_and_ps(wanted, positive), powerBySquaring(base, int(exponent)));
    Lanes usual = _mm256_setzero_ps();
    if (exponent >= 0.0f && exponent <= 128.0f)
        usual = _mm256_and_ps(_mm256_cmp_ps(base, broadcast(FLT_MIN), _CMP_GE_OQ),
                              _mm256_cmp_ps(base, broadcast(FLT_MAX), _CMP_LE_OQ));
    Lanes result = _mm256_and_ps(_mm256_and_ps(wanted, usual), usualPower(base, exponent));
    const int oddLanes = _mm256_movemask_ps(_mm256_andnot_ps(usual, _mm256_and_ps(wanted, positive)));
    if (oddLanes == 0) return result;
    alignas(32) float bases[kLightingLanes], results[kLightingLanes];
    _mm256_store_ps(bases, base);
    _mm256_store_ps(results, result);
    for (int lane = 0; lane < kLightingLanes; ++lane)
        if ((oddLanes >> lane) & 1) results[lane] = powerOf(lighting, bases[lane], exponent);
    return _mm256_load_ps(results);
}

// lighting_model.cpp's incidence(): the unit vector to the light and the attenuation times spot factor.
struct IncidenceLanes {
    Vec3Lanes toLight;
    Lanes factor;
};

IncidenceLanes incidence(const PreparedLighting& lighting, const PreparedLight& light, LaneState& state) {
    IncidenceLanes result{broadcast(light.direction), broadcast(1.0f)};
    if (light.positional) {
        const Vec3Lanes offset = subtract(broadcast(light.position), state.eyePos);
        const Lanes lengthSquared = dot(offset, offset);
        state.scalarLanes |= _mm256_movemask_ps(isNormalSquare(lengthSquared)) ^ 0xFF;
        const Lanes distance = _mm256_sqrt_ps(lengthSquared);
        result.toLight = scale(offset, reciprocal(distance));
        if (light.attenuated) {
            const Lanes denominator = add(
                add(broadcast(light.constantAttenuation), mul(broadcast(light.linearAttenuation), distance)),
                mul(mul(broadcast(light.quadraticAttenuation), distance), distance));
            result.factor = select(greaterThan(denominator, _mm256_setzero_ps()), reciprocal(denominator),
                                   _mm256_setzero_ps());
        }
    }
    if (light.spot) {
        // lighting_model.cpp's spotCosine: x + (y + z), then negated.
        const Vec3Lanes direction = broadcast(light.spotDirection);
        const Lanes yz = add(mul(result.toLight.y, direction.y), mul(result.toLight.z, direction.z));
        const Lanes spotCos = _mm256_xor_ps(add(mul(result.toLight.x, direction.x), yz), broadcast(-0.0f));
        const Lanes inCone = greaterThan(spotCos, broadcast(light.spotCosCutoff));
        result.factor = mul(result.factor, powerWhere(lighting, inCone, spotCos, light.spotExponent));
    }
    return result;
}

Vec3 product(const Vec3& a, const Vec3& b) {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}
Vec3 rgbOf(const Vec4& color) {
    return {color.x, color.y, color.z};
}

// One light's terms added to the lanes' colour and specular sums, as evaluateLighting's loop body.
void addLight(const PreparedLighting& lighting, const PreparedLight& light, const Material& material,
              bool materialSpecular, LaneState& state) {
    const IncidenceLanes lit = incidence(lighting, light, state);
    const Lanes active = _mm256_cmp_ps(lit.factor, _mm256_setzero_ps(), _CMP_NEQ_UQ); // factor != 0
    const Vec3Lanes ambient = broadcast(product(light.ambient, rgbOf(material.ambient)));
    const Lanes normalDotLight = dot(state.normal, lit.toLight);
    const Lanes facing = greaterThan(normalDotLight, _mm256_setzero_ps());
    const Vec3Lanes diffuse = broadcast(product(light.diffuse, rgbOf(material.diffuse)));
    const Vec3Lanes contribution = select(facing, add(ambient, scale(diffuse, normalDotLight)), ambient);
    const Lanes highlighted = _mm256_and_ps(active, facing);
    if (light.hasSpecular && materialSpecular && !noLane(highlighted)) {
        const Vec3Lanes toViewer =
            lighting.localViewer ? normalizeUsual(subtract(broadcast(Vec3{0, 0, 0}), state.eyePos), state)
                                 : broadcast(Vec3{0, 0, 1});
        const Vec3Lanes half = (!light.positional && !lighting.localViewer)
                                   ? broadcast(light.infiniteHalf)
                                   : normalizeUsual(add(lit.toLight, toViewer), state);
        const Lanes cosine = dot(state.normal, half);
        const Lanes highlight = powerWhere(lighting, highlighted, cosine, material.shininess);
        const Vec3Lanes specular = broadcast(product(light.specular, rgbOf(material.specular)));
        state.specular = select(highlighted, add(state.specular, scale(specular, mul(highlight, lit.factor))),
                                state.specular);
    }
    state.color = select(active, add(state.color, scale(contribution, lit.factor)), state.color);
}

Vec3Lanes loadLanes(const float* x, const float* y, const float* z) {
    return {_mm256_loadu_ps(x), _mm256_loadu_ps(y), _mm256_loadu_ps(z)};
}

void storeLanes(const Vec3Lanes& v, float alpha, float (*out)[kLightingLanes]) {
    _mm256_storeu_ps(out[0], v.x);
    _mm256_storeu_ps(out[1], v.y);
    _mm256_storeu_ps(out[2], v.z);
    _mm256_storeu_ps(out[3], broadcast(alpha));
}

void storeLitColor(const LitColor& color, int lane, EightLitColors* out) {
    const float primary[4] = {color.primary.x, color.primary.y, color.primary.z, color.primary.w};
    const float secondary[4] = {color.secondary.x, color.secondary.y, color.secondary.z, color.secondary.w};
    for (int c = 0; c < 4; ++c) {
        out->primary[c][lane] = primary[c];
        out->secondary[c][lane] = secondary[c];
    }
}

} // namespace

bool hasEightWideLighting(const PreparedLighting& lighting) {
    return raster::hasEightWidePath() && !lighting.twoSide && !lighting.colorMaterial &&
           lighting.specularModel == SpecularModel::HalfVector;
}

void evaluateLightingEightWide(const PreparedLighting& lighting, const Material& material,
                               const EightVertices& vertices, EightLitColors* out) {
    LaneState state;
    state.eyePos = loadLanes(vertices.eyeX, vertices.eyeY, vertices.eyeZ);
    state.normal = loadLanes(vertices.normalX, vertices.normalY, vertices.normalZ);
    const Vec3 base = rgbOf(material.emission) + product(lighting.modelAmbient, rgbOf(material.ambient));
    state.color = broadcast(base);
    state.specular = broadcast(Vec3{0, 0, 0});
    const bool materialSpecular =
        material.specular.x != 0.0f || material.specular.y != 0.0f || material.specular.z != 0.0f;
    for (int i = 0; i < lighting.lightCount; ++i)
        addLight(lighting, lighting.lights[i], material, materialSpecular, state);

    const float alpha = material.diffuse.w; // the lit alpha is the material's diffuse alpha
    if (lighting.separateSpecular) {
        storeLanes(state.color, alpha, out->primary);
        storeLanes(state.specular, 0.0f, out->secondary);
    } else {
        storeLanes(add(state.color, state.specular), alpha, out->primary);
        storeLanes(broadcast(Vec3{0, 0, 0}), 0.0f, out->secondary);
    }
    for (int lane = 0; lane < kLightingLanes; ++lane) {
        if (!((state.scalarLanes >> lane) & 1)) continue;
        const Vec3 eyePos{vertices.eyeX[lane], vertices.eyeY[lane], vertices.eyeZ[lane]};
        const Vec3 normal{vertices.normalX[lane], vertices.normalY[lane], vertices.normalZ[lane]};
        storeLitColor(evaluateLighting(lighting, material, eyePos, normal), lane, out);
    }
}

void lightPixelsEightWide(const PreparedLighting& lighting, const Material& material,
                          const EightVertices& interpolated, EightLitColors* out) {
    EightVertices vertices = interpolated;
    const Vec3Lanes normal = normalizeOrKeep(loadLanes(vertices.normalX, vertices.normalY, vertices.normalZ));
    _mm256_storeu_ps(vertices.normalX, normal.x);
    _mm256_storeu_ps(vertices.normalY, normal.y);
    _mm256_storeu_ps(vertices.normalZ, normal.z);
    evaluateLightingEightWide(lighting, material, vertices, out);
    for (int c = 0; c < 4; ++c) {
        _mm256_storeu_ps(out->primary[c], clampToUnit(_mm256_loadu_ps(out->primary[c])));
        _mm256_storeu_ps(out->secondary[c], clampToUnit(_mm256_loadu_ps(out->secondary[c])));
    }
}

#else

bool hasEightWideLighting(const PreparedLighting&) {
    return false;
}

void evaluateLightingEightWide(const PreparedLighting&, const Material&, const EightVertices&,
                               EightLitColors*) {}

void lightPixelsEightWide(const PreparedLighting&, const Material&, const EightVertices&, EightLitColors*) {}

#endif

} // namespace swgl::lighting
