#pragma once
// Plane equations a(x, y) = a0 + dadx * x + dady * y over the pixel grid, set up the way llvmpipe's
// setup does (lp_state_setup.c): from the unsnapped float window positions, with a0 referring to the
// pixel whose lower-left corner is the origin, so that pixel (px, py) reads a(px, py) at its centre.

#include "raster/raster.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace swgl::raster {

struct Plane {
    // No initialisers on purpose: a triangle's setup holds a plane for every possible varying, writes
    // only those it uses and reads only those; zeroing all of them per triangle cost ~4 % of a frame.
    float a0, dadx, dady;
    float at(int px, int py) const { return a0 + dadx * float(px) + dady * float(py); }
};

// Gradients of a triangle in window space, shared by every attribute of one triangle.
struct TriangleGradients {
    float dx01, dy01, dx20, dy20; // v0 - v1 and v2 - v0
    float invArea;                // 1 / (twice the signed area)
    float x0Centre, y0Centre;     // v0 relative to the pixel-centre grid
};

inline TriangleGradients makeTriangleGradients(const RasterVertex& v0, const RasterVertex& v1,
                                               const RasterVertex& v2) {
    TriangleGradients g;
    g.dx01 = v0.x - v1.x;
    g.dy01 = v0.y - v1.y;
    g.dx20 = v2.x - v0.x;
    g.dy20 = v2.y - v0.y;
    g.invArea = 1.0f / (g.dx01 * g.dy20 - g.dx20 * g.dy01);
    g.x0Centre = v0.x - 0.5f;
    g.y0Centre = v0.y - 0.5f;
    return g;
}

inline Plane makePlane(const TriangleGradients& g, float a0, float a1, float a2) {
    const float da01 = a0 - a1;
    const float da20 = a2 - a0;
    Plane p;
    p.dadx = (da01 * g.dy20 - g.dy01 * da20) * g.invArea;
    p.dady = (da20 * g.dx01 - g.dx20 * da01) * g.invArea;
    p.a0 = a0 - (p.dadx * g.x0Centre + p.dady * g.y0Centre);
    return p;
}

// Four planes at once, for attributes i = 0..3 with corner values a0[i], a1[i], a2[i]: each lane
// computes what makePlane computes, in the same order (no fused multiply-add), so the planes are the
// same bits; triangle setup spends a quarter of the instructions on the colours.
inline void makeFourPlanes(const TriangleGradients& g, const float* a0, const float* a1, const float* a2,
                           Plane* out) {
#if defined(__SSE2__)
    const __m128 corner0 = _mm_loadu_ps(a0);
    const __m128 da01 = _mm_sub_ps(corner0, _mm_loadu_ps(a1));
    const __m128 da20 = _mm_sub_ps(_mm_loadu_ps(a2), corner0);
    const __m128 invArea = _mm_set1_ps(g.invArea);
    const __m128 dadx = _mm_mul_ps(
        _mm_sub_ps(_mm_mul_ps(da01, _mm_set1_ps(g.dy20)), _mm_mul_ps(_mm_set1_ps(g.dy01), da20)), invArea);
    const __m128 dady = _mm_mul_ps(
        _mm_sub_ps(_mm_mul_ps(da20, _mm_set1_ps(g.dx01)), _mm_mul_ps(_mm_set1_ps(g.dx20), da01)), invArea);
    const __m128 atOrigin = _mm_sub_ps(corner0, _mm_add_ps(_mm_mul_ps(dadx, _mm_set1_ps(g.x0Centre)),
                                                           _mm_mul_ps(dady, _mm_set1_ps(g.y0Centre))));
    float origins[4], stepsX[4], stepsY[4];
    _mm_storeu_ps(origins, atOrigin);
    _mm_storeu_ps(stepsX, dadx);
    _mm_storeu_ps(stepsY, dady);
    for (int i = 0; i < 4; ++i)
        out[i] = Plane{origins[i], stepsX[i], stepsY[i]};
#else
    for (int i = 0; i < 4; ++i)
        out[i] = makePlane(g, a0[i], a1[i], a2[i]);
#endif
}

} // namespace swgl::raster
