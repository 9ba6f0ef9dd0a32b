#pragma once
// Plane equations a(x, y) = a0 + dadx * x + dady * y over the pixel grid, set up the way llvmpipe's
// setup does (lp_state_setup.c): from the unsnapped float window positions, with a0 referring to the
// pixel whose lower-left corner is the origin, so that pixel (px, py) reads a(px, py) at its centre.

#include "raster/raster.h"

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

} // namespace swgl::raster
