#include "raster/simple_span.h"

#include "raster/fixed_point.h"

#include <cstdlib>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace swgl::raster {

#if defined(__SSE2__)

namespace {

// a0 + dadx * x + dady * y for four x, rounded like Plane::at: (a0 + dadx * x) + dady * y.
__m128 evaluate(const Plane& plane, __m128 x, float y) {
    const __m128 alongX = _mm_add_ps(_mm_set1_ps(plane.a0), _mm_mul_ps(_mm_set1_ps(plane.dadx), x));
    return _mm_add_ps(alongX, _mm_set1_ps(plane.dady * y));
}

// clamp to [0, 1] with NaN -> 0 (max returns its second operand for NaN), scale, round to even.
__m128i toUnorm(__m128 value, float scale) {
    const __m128 clamped = _mm_min_ps(_mm_max_ps(value, _mm_setzero_ps()), _mm_set1_ps(1.0f));
    return _mm_cvtps_epi32(_mm_mul_ps(clamped, _mm_set1_ps(scale)));
}

// Lanes where the depth test passes; depths are below 2^24, so signed 32-bit compares are exact.
__m128i depthPasses(CompareFunc func, __m128i fragment, __m128i stored) {
    const __m128i less = _mm_cmplt_epi32(fragment, stored);
    const __m128i equal = _mm_cmpeq_epi32(fragment, stored);
    const __m128i all = _mm_set1_epi32(-1);
    switch (func) {
    case CompareFunc::Never:
        return _mm_setzero_si128();
    case CompareFunc::Less:
        return less;
    case CompareFunc::Equal:
        return equal;
    case CompareFunc::LessEqual:
        return _mm_or_si128(less, equal);
    case CompareFunc::Greater:
        return _mm_andnot_si128(_mm_or_si128(less, equal), all);
    case CompareFunc::NotEqual:
        return _mm_andnot_si128(equal, all);
    case CompareFunc::GreaterEqual:
        return _mm_andnot_si128(less, all);
    case CompareFunc::Always:
        return all;
    }
    return all;
}

// Four RGBA pixels from four lanes per channel.
__m128i packPixels(__m128i r, __m128i g, __m128i b, __m128i a) {
    const __m128i rg = _mm_or_si128(r, _mm_slli_epi32(g, 8));
    const __m128i ba = _mm_or_si128(_mm_slli_epi32(b, 16), _mm_slli_epi32(a, 24));
    return _mm_or_si128(rg, ba);
}

// The colour of four pixels, interpolated through 1/w or linearly.
__m128i shadeColors(const SimpleSpan& span, __m128 x, float y) {
    __m128i channel[4];
    if (!span.perspective) {
        for (int c = 0; c < 4; ++c)
            channel[c] = toUnorm(evaluate(span.color[c], x, y), 255.0f);
        return packPixels(channel[0], channel[1], channel[2], channel[3]);
    }
    const __m128 w = _mm_div_ps(_mm_set1_ps(1.0f), evaluate(*span.invW, x, y));
    for (int c = 0; c < 4; ++c)
        channel[c] = toUnorm(_mm_mul_ps(evaluate(span.color[c], x, y), w), 255.0f);
    return packPixels(channel[0], channel[1], channel[2], channel[3]);
}

} // namespace

int shadeSimpleSpanFourWide(const SimpleSpan& span, int py, int x0, int x1) {
    const float y = float(py);
    const __m128 laneOffsets = _mm_set_ps(3, 2, 1, 0);
    const __m128i depthMask = _mm_set1_epi32(int(kDepthMax));
    int px = x0;
    for (; px + 4 <= x1; px += 4) {
        const __m128 x = _mm_add_ps(_mm_set1_ps(float(px)), laneOffsets);
        __m128i covered = _mm_set1_epi32(-1);
        if (span.depthRow) {
            const __m128i depth24 = toUnorm(evaluate(*span.depth, x, y), float(kDepthMax));
            auto* stored = reinterpret_cast<__m128i*>(span.depthRow + px);
            const __m128i storedWords = _mm_loadu_si128(stored);
            covered = depthPasses(span.depthFunc, depth24, _mm_and_si128(storedWords, depthMask));
            if (_mm_movemask_epi8(covered) == 0) continue;
            if (span.depthWrite) {
                const __m128i written = _mm_or_si128(_mm_andnot_si128(depthMask, storedWords), depth24);
                const __m128i merged =
                    _mm_or_si128(_mm_and_si128(covered, written), _mm_andnot_si128(covered, storedWords));
                _mm_storeu_si128(stored, merged);
            }
        }
        auto* pixels = reinterpret_cast<__m128i*>(span.colorRow + size_t(px) * 4);
        const __m128i newPixels = span.flat ? _mm_set1_epi32(int(span.flatColor)) : shadeColors(span, x, y);
        const __m128i oldPixels = _mm_loadu_si128(pixels);
        _mm_storeu_si128(
            pixels, _mm_or_si128(_mm_and_si128(covered, newPixels), _mm_andnot_si128(covered, oldPixels)));
    }
    return px;
}

#else

int shadeSimpleSpanFourWide(const SimpleSpan&, int, int x0, int) {
    return x0;
}

#endif

namespace {

bool cpuHasAvx2() {
#if defined(__x86_64__) || defined(__i386__)
    return __builtin_cpu_supports("avx2");
#else
    return false;
#endif
}

bool cpuHasAvx512() {
#if defined(__x86_64__) || defined(__i386__)
    return __builtin_cpu_supports("avx512f");
#else
    return false;
#endif
}

// SWGL_SIMD=sse2 or avx2 keeps a CPU on a narrower path than it has (to compare them; same pixels).
bool simdChoiceIs(const char* name) {
    const char* choice = std::getenv("SWGL_SIMD");
    return choice && std::strcmp(choice, name) == 0;
}

} // namespace

bool hasEightWidePath() {
    // Decided once per process: the CPU does not change, and the variable is read at start-up only.
    static const bool eightWide = cpuHasAvx2() && !simdChoiceIs("sse2");
    return eightWide;
}

bool hasSixteenWidePath() {
    static const bool sixteenWide = hasEightWidePath() && cpuHasAvx512() && !simdChoiceIs("avx2");
    return sixteenWide;
}

int shadeSimpleSpanWide(const SimpleSpan& span, int py, int x0, int x1) {
    if (hasSixteenWidePath()) return shadeSimpleSpanSixteenWide(span, py, x0, x1);
    if (hasEightWidePath()) return shadeSimpleSpanEightWide(span, py, x0, x1);
    return shadeSimpleSpanFourWide(span, py, x0, x1);
}

bool shadeSmallTriangleWide(const SimpleSpan& span, const SmallTriangleEdges& edges, const PixelBounds& box,
                            const RowSubset& rows) {
    if (hasSixteenWidePath()) return shadeSmallTriangleSixteenWide(span, edges, box, rows);
    if (hasEightWidePath()) return shadeSmallTriangleEightWide(span, edges, box, rows);
    return false;
}

} // namespace swgl::raster
