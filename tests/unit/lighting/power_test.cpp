// The float lighting's x^y (powerOf: power_kernel.h's 2^(y log2 x) in double) against x^y in double
// rounded to float: the nearest float to x^y save where x^y lies next to a midpoint, never a float
// further off; the exact cases exact; the caps and the GL-defined zeros. The eight-wide code's powers
// are checked against these bits in eight_wide_lighting_test.cpp.

#include "lighting/lighting_model.h"

#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace swgl::lighting_test {
namespace {

// x^y in double precision, capped and rounded to float as the lighting rounds its powers.
float roundedPower(float base, float exponent) {
    return float(std::min(std::pow(double(base), double(exponent)), double(FLT_MAX)));
}

constexpr int kSamples = 1000000;

// How many of kSamples powers x^y (x = nextBase(i), then y = nextExponent(i)) are not the nearest
// float; a failure for any further off than the next float.
template <class Base, class Exponent> int notNearestCount(Base nextBase, Exponent nextExponent) {
    const lighting::PreparedLighting lighting;
    int notNearest = 0;
    for (int i = 0; i < kSamples; ++i) {
        const float x = nextBase(i);
        const float y = nextExponent(i);
        if (!(x > 0.0f)) continue;
        const float actual = lighting::powerOf(lighting, x, y);
        const float expected = roundedPower(x, y);
        // Positive floats in order are their bit patterns in order: one apart is one ulp.
        if (std::abs(std::bit_cast<int32_t>(actual) - std::bit_cast<int32_t>(expected)) > 1) {
            ADD_FAILURE() << x << "^" << y << " = " << actual << ", not " << expected;
            return kSamples;
        }
        notNearest += actual != expected;
    }
    return notNearest;
}

TEST(LightingPower, NearestFloatToThePower) {
    std::mt19937 random(12345);
    std::uniform_real_distribution<float> cosine(0.0f, 1.0f), exponent(0.0f, 128.0f);
    std::uniform_int_distribution<int> wholeExponent(0, 128);
    const int notNearest = notNearestCount(
        [&](int i) { return i % 7 == 0 ? std::ldexp(cosine(random), -int(i % 40)) : cosine(random); },
        [&](int i) { return i % 2 == 0 ? float(wholeExponent(random)) : exponent(random); });
    // A float next to the nearest only where x^y is within ~1e-12 of a midpoint (glibc's powf, which
    // this replaced, is 1 ulp off at about 1 in 1000 of these; this one at 1 in 10^6).
    EXPECT_LE(notNearest, kSamples / 100000);
}

// Whole exponents (the usual shininess) go by repeated squaring in double: as near, for highlight
// cosines close to 1 as well as anywhere.
TEST(LightingPower, NearestFloatForWholeExponents) {
    std::mt19937 random(54321);
    std::uniform_real_distribution<float> nearOne(0.9f, 1.0f), anywhere(0.0f, 1.0f);
    std::uniform_int_distribution<int> wholeExponent(0, 128);
    const int notNearest = notNearestCount(
        [&](int i) { return i % 2 == 0 ? nearOne(random) : std::ldexp(anywhere(random), -int(i % 9)); },
        [&](int) { return float(wholeExponent(random)); });
    // Off only within ~n 2^-53 of a midpoint: expected well under once in these 10^6.
    EXPECT_LE(notNearest, 2);
}

TEST(LightingPower, ExactWhereThePowerIsAFloat) {
    const lighting::PreparedLighting lighting;
    for (const float x : {1e-30f, 0.1f, 0.5f, 0.9999f, 1.0f, 3.0f, 1e30f})
        EXPECT_EQ(lighting::powerOf(lighting, x, 0.0f), 1.0f) << x; // x^0 = 1
    for (const float y : {0.0f, 0.5f, 1.0f, 32.0f, 127.5f, 128.0f})
        EXPECT_EQ(lighting::powerOf(lighting, 1.0f, y), 1.0f) << y; // 1^y = 1
    EXPECT_EQ(lighting::powerOf(lighting, 0.5f, 3.0f), 0.125f);
    EXPECT_EQ(lighting::powerOf(lighting, 0.25f, 64.0f), std::ldexp(1.0f, -128)); // a subnormal result
    EXPECT_EQ(lighting::powerOf(lighting, 2.0f, 10.0f), 1024.0f);
    EXPECT_EQ(lighting::powerOf(lighting, 0.75f, 1.0f), 0.75f);
}

TEST(LightingPower, CapsZerosAndUnusualBases) {
    const lighting::PreparedLighting lighting;
    EXPECT_EQ(lighting::powerOf(lighting, 1e20f, 128.0f), FLT_MAX); // overflow: capped, not inf
    EXPECT_EQ(lighting::powerOf(lighting, 1e-20f, 128.0f), 0.0f);   // underflow
    EXPECT_EQ(lighting::powerOf(lighting, 0.0f, 0.0f), 0.0f);       // x <= 0 gives 0, as llvmpipe's
    EXPECT_EQ(lighting::powerOf(lighting, -0.5f, 2.0f), 0.0f);
    EXPECT_EQ(lighting::powerOf(lighting, std::numeric_limits<float>::quiet_NaN(), 2.0f), 0.0f);
    EXPECT_EQ(lighting::powerOf(lighting, std::numeric_limits<float>::infinity(), 2.0f), FLT_MAX);
    EXPECT_EQ(lighting::powerOf(lighting, std::numeric_limits<float>::infinity(), 0.0f), 1.0f);
    const float subnormal = std::numeric_limits<float>::denorm_min() * 1000;
    EXPECT_EQ(lighting::powerOf(lighting, subnormal, 0.5f), roundedPower(subnormal, 0.5f));
}

} // namespace
} // namespace swgl::lighting_test
