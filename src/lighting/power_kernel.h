#pragma once
// x^y for the float lighting (highlight and spot cosines) as 2^(y log2 x) in double precision, written
// once over a lanes policy D: the scalar code (lighting_model.cpp, plain doubles) and the eight-wide
// code (lighting_eight_wide.cpp, four doubles a register) do the same double operations in the same
// order, so their floats are the same bits. The double result lies within about 1e-12 (relative) of
// x^y for the exponents GL allows, so its rounding to float is x^y correctly rounded except within
// that distance of a midpoint between floats (glibc's powf, which this replaces, gave the other
// neighbour about once in a thousand random highlights: tests/unit/lighting/power_test.cpp).
//
// Only for a positive normal float x and 0 <= y <= 128 (what GL allows of GL_SHININESS and
// GL_SPOT_EXPONENT): powerOfSplit takes x split by splitFloat, so that y log2 x lies within
// [-126 * 128, 128 * 128]. A whole y (the usual shininess) goes by repeated squaring (wholePower).
//
// D provides: Real; set1, add, sub, mul, div, min, max; roundToNearest (ties to even); powerOfTwo
// (2^n for a Real holding a whole n in [-1022, 1023]).

#include <cfloat>
#include <cstdint>
#include <cstring>

namespace swgl::lighting {
namespace {

constexpr double kLn2 = 0.69314718055994530942;
constexpr float kSqrtTwo = 1.41421356f;

// 2 atanh(s) = ln((1 + s) / (1 - s)) = 2 (s + s^3/3 + s^5/5 + ...): the factors 1 / (2k + 1) of
// s^(2k). With |s| <= 0.172 (m within [sqrt(1/2), sqrt(2)]) the first term left out, s^16 / 17, is
// below 2e-14 of the sum.
constexpr int kAtanhTerms = 8;
struct AtanhFactors {
    double of[kAtanhTerms];
};
constexpr AtanhFactors atanhFactors() {
    AtanhFactors factors{};
    for (int k = 0; k < kAtanhTerms; ++k)
        factors.of[k] = 1.0 / double(2 * k + 1);
    return factors;
}

// 2^f = sum (f ln 2)^k / k!: the factors ln2^k / k! of f^k. With |f| <= 1/2 the first term left out,
// (ln 2 / 2)^12 / 12!, is below 1e-14.
constexpr int kExpTerms = 12;
struct ExpFactors {
    double of[kExpTerms];
};
constexpr ExpFactors expFactors() {
    ExpFactors factors{};
    factors.of[0] = 1.0;
    for (int k = 1; k < kExpTerms; ++k)
        factors.of[k] = factors.of[k - 1] * kLn2 / double(k);
    return factors;
}

// sum factor[k] x^k by Estrin's scheme: pairs a + b x, then pairs of those with x^2, with x^4, ...
// Its chain of dependent operations is a few steps long where Horner's is as long as the polynomial
// (the lighting waits on it).
template <class D, int Count> typename D::Real polynomial(const double (&factor)[Count], typename D::Real x) {
    using Real = typename D::Real;
    Real term[Count];
    for (int k = 0; k < Count; ++k)
        term[k] = D::set1(factor[k]);
    Real power = x;
    for (int count = Count; count > 1; count = (count + 1) / 2) {
        for (int k = 0; 2 * k < count; ++k)
            term[k] = 2 * k + 1 < count ? D::add(term[2 * k], D::mul(term[2 * k + 1], power)) : term[2 * k];
        power = D::mul(power, power);
    }
    return term[0];
}

// log2 m for m in [sqrt(1/2), sqrt(2)): (2 / ln 2) atanh((m - 1) / (m + 1)).
template <class D> typename D::Real log2NearOne(typename D::Real m) {
    using Real = typename D::Real;
    constexpr AtanhFactors factors = atanhFactors();
    const Real one = D::set1(1.0);
    const Real s = D::div(D::sub(m, one), D::add(m, one));
    const Real series = polynomial<D>(factors.of, D::mul(s, s));
    return D::mul(D::mul(s, series), D::set1(2.0 / kLn2));
}

// 2^t for t in [-200, 200]: 2^n times 2^f for the nearest whole n and f = t - n (exact) in [-1/2, 1/2].
template <class D> typename D::Real exp2Bounded(typename D::Real t) {
    using Real = typename D::Real;
    constexpr ExpFactors factors = expFactors();
    const Real whole = D::roundToNearest(t);
    return D::mul(polynomial<D>(factors.of, D::sub(t, whole)), D::powerOfTwo(whole));
}

// x^y for x = mantissa * 2^binaryExponent (splitFloat), capped at the largest float (a non-unit
// normal can make the highlight overflow; lighting_model.cpp caps std::pow the same way). 2^t below
// 2^-200 or above 2^200 is the same float as 0 or the cap.
template <class D>
typename D::Real powerOfSplit(typename D::Real mantissa, typename D::Real binaryExponent,
                              typename D::Real exponent) {
    using Real = typename D::Real;
    const Real log2Base = D::add(binaryExponent, log2NearOne<D>(mantissa));
    const Real t = D::min(D::max(D::mul(exponent, log2Base), D::set1(-200.0)), D::set1(200.0));
    return D::min(exp2Bounded<D>(t), D::set1(double(FLT_MAX)));
}

// x = mantissa * 2^binaryExponent with the mantissa in [sqrt(1/2), sqrt(2)), for a positive normal
// float x: exact float operations, which the eight-wide code does on its lanes the same way.
struct SplitFloat {
    float mantissa;
    int binaryExponent;
};
inline SplitFloat splitFloat(float x) {
    uint32_t bits;
    std::memcpy(&bits, &x, sizeof(bits));
    const uint32_t mantissaBits = (bits & 0x7FFFFFu) | 0x3F800000u; // the same significand in [1, 2)
    SplitFloat split;
    std::memcpy(&split.mantissa, &mantissaBits, sizeof(float));
    split.binaryExponent = int(bits >> 23) - 127;
    if (split.mantissa >= kSqrtTwo) {
        split.mantissa *= 0.5f;
        split.binaryExponent += 1;
    }
    return split;
}

// x^n for a whole n in [0, 128] by repeated squaring in double precision, capped as powerOfSplit caps:
// at most 14 products, each rounded to 53 bits, so within about n 2^-53 (relative) of x^n, and its
// float the nearest but about once in 10^7 for the usual shininess (a few times as often at 128), in
// a third of the series' operations. Intermediate squares that underflow or overflow the double range
// belong to results that are 0 or the cap as floats.
template <class D> typename D::Real wholePower(typename D::Real base, int whole) {
    using Real = typename D::Real;
    Real result = D::set1(1.0), square = base;
    for (int n = whole; n != 0; n >>= 1) {
        if (n & 1) result = D::mul(result, square);
        square = D::mul(square, square);
    }
    return D::min(result, D::set1(double(FLT_MAX)));
}

// Whether y is whole and in [0, 128], so that wholePower (or the fast mode's float squaring) computes
// x^y. The range is tested first: converting a larger y to int would be undefined.
template <class Real> bool isWholeExponent(Real exponent) {
    return exponent >= Real(0) && exponent <= Real(128) && Real(int(exponent)) == exponent;
}

// Whether x and y are the ones powerOfSplit is for.
inline bool isUsualPower(float base, float exponent) {
    return base >= FLT_MIN && base <= FLT_MAX && exponent >= 0.0f && exponent <= 128.0f;
}

} // namespace
} // namespace swgl::lighting
