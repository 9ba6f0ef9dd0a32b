// The simple span and the small-triangle kernel sixteen pixels at a time with AVX-512 (F). This file
// alone is compiled with -mavx512f (and without FMA contraction), and only called where
// hasSixteenWidePath() says the CPU has it (simple_span.cpp dispatches). The kernels are
// simple_span_kernel.h's, lane for lane the arithmetic of the eight-wide and scalar paths, so the
// pixels are the same bytes. Masked loads and stores touch only the lanes a group writes: no word
// beside the span is read back or rewritten.

#include "raster/simple_span.h"

#include "raster/simple_span_kernel.h"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace swgl::raster {

#if defined(__AVX512F__)

namespace {

// Sixteen lanes of AVX-512 for simple_span_kernel.h, with mask registers for the masks.
struct Avx512Lanes {
    using Float = __m512;
    using Int = __m512i;
    using Mask = __mmask16;
    static constexpr int kWidthBits = 4, kWidth = 1 << kWidthBits;

    static Float set1(float value) { return _mm512_set1_ps(value); }
    static Float zero() { return _mm512_setzero_ps(); }
    static Float add(Float a, Float b) { return _mm512_add_ps(a, b); }
    static Float mul(Float a, Float b) { return _mm512_mul_ps(a, b); }
    static Float div(Float a, Float b) { return _mm512_div_ps(a, b); }
    // NaN in either operand gives the second, as the SSE and AVX2 instructions do.
    static Float min(Float a, Float b) { return _mm512_min_ps(a, b); }
    static Float max(Float a, Float b) { return _mm512_max_ps(a, b); }
    static Int roundToInt(Float value) { return _mm512_cvtps_epi32(value); } // to nearest even
    static Float laneOffsets() { return _mm512_set_ps(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0); }

    static Int setInt(int value) { return _mm512_set1_epi32(value); }
    static Int addInt(Int a, Int b) { return _mm512_add_epi32(a, b); }
    static Int mulInt(Int a, Int b) { return _mm512_mullo_epi32(a, b); }
    // The zero-masking form: the plain one trips GCC 12's -Wuninitialized inside its own header.
    template <int Bits> static Int shiftLeftInt(Int value) {
        return _mm512_maskz_slli_epi32(__mmask16(0xFFFF), value, Bits);
    }
    static Int orInt(Int a, Int b) { return _mm512_or_si512(a, b); }
    static Int andInt(Int a, Int b) { return _mm512_and_si512(a, b); }
    static Int andNotInt(Int a, Int b) { return _mm512_andnot_si512(a, b); } // ~a & b
    static Int laneIndices() {
        return _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);
    }

    static Mask notNegative(Int value) { return _mm512_cmpge_epi32_mask(value, _mm512_setzero_si512()); }
    // Lanes i with begin <= i < end.
    static Mask inRange(int begin, int end) {
        return _mm512_cmpge_epi32_mask(laneIndices(), _mm512_set1_epi32(begin)) &
               _mm512_cmplt_epi32_mask(laneIndices(), _mm512_set1_epi32(end));
    }
    static Mask both(Mask a, Mask b) { return Mask(a & b); }
    static bool none(Mask mask) { return mask == 0; }

    // Lanes where the depth test passes; depths are below 2^24, so signed 32-bit compares are exact.
    template <CompareFunc Func> static Mask depthPasses(Int fragment, Int stored) {
        if constexpr (Func == CompareFunc::Never) return 0;
        if constexpr (Func == CompareFunc::Less) return _mm512_cmplt_epi32_mask(fragment, stored);
        if constexpr (Func == CompareFunc::Equal) return _mm512_cmpeq_epi32_mask(fragment, stored);
        if constexpr (Func == CompareFunc::LessEqual) return _mm512_cmple_epi32_mask(fragment, stored);
        if constexpr (Func == CompareFunc::Greater) return _mm512_cmpgt_epi32_mask(fragment, stored);
        if constexpr (Func == CompareFunc::NotEqual) return _mm512_cmpneq_epi32_mask(fragment, stored);
        if constexpr (Func == CompareFunc::GreaterEqual) return _mm512_cmpge_epi32_mask(fragment, stored);
        return 0xFFFF; // Always
    }

    // Sixteen 32-bit words at `address`: all of them where they lie in the framebuffer row, else only
    // the lanes of `inSpan` (the others read as 0, and nothing outside is touched).
    static Int loadWords(const uint32_t* address, Mask inSpan, bool plainAccess) {
        if (plainAccess) return _mm512_loadu_si512(address);
        return _mm512_maskz_loadu_epi32(inSpan, address);
    }
    // Writes `values` where `write` is set (always inside the span); the other words stay untouched.
    static void storeWhere(uint32_t* address, Int values, Int /*old*/, Mask write, Mask /*inSpan*/,
                           bool /*plainAccess*/) {
        _mm512_mask_storeu_epi32(address, write, values);
    }
    static void storeColorsWhere(uint32_t* address, Int values, Mask write, Mask /*inSpan*/,
                                 bool /*plainAccess*/) {
        _mm512_mask_storeu_epi32(address, write, values);
    }
};

} // namespace

int shadeSimpleSpanSixteenWide(const SimpleSpan& span, int py, int x0, int x1) {
    withDepthFunc(span.depthFunc,
                  [&](auto func) { shadeSpan<Avx512Lanes, decltype(func)::value>(span, py, x0, x1); });
    return x1;
}

bool shadeSmallTriangleSixteenWide(const SimpleSpan& span, const SmallTriangleEdges& edges,
                                   const PixelBounds& box, const RowSubset& rows) {
    withDepthFunc(span.depthFunc, [&](auto func) {
        shadeSmallTriangle<Avx512Lanes, decltype(func)::value>(span, edges, box, rows);
    });
    return true;
}

#else

int shadeSimpleSpanSixteenWide(const SimpleSpan&, int, int x0, int) {
    return x0;
}

bool shadeSmallTriangleSixteenWide(const SimpleSpan&, const SmallTriangleEdges&, const PixelBounds&,
                                   const RowSubset&) {
    return false;
}

#endif

} // namespace swgl::raster
