#pragma once
// The common fragment path (depth test, plain colour write; see isSimpleFragmentPath in triangle.cpp)
// four pixels at a time with SSE2. Every lane computes exactly what the scalar loop computes, in the
// same order (plane evaluation, 1/w, clamp, *255, round to nearest even), so the pixels are identical.

#include "raster/plane.h"
#include "raster/raster.h"

#include <cstdint>

namespace swgl::raster {

struct SimpleSpan {
    const Plane* depth;
    const Plane* invW;  // perspective-correct colour: the colour planes hold colour / w
    const Plane* color; // four planes: R, G, B, A
    uint8_t* colorRow;
    uint32_t* depthRow; // null: no depth test
    CompareFunc depthFunc;
    bool depthWrite;
};

// Shades whole groups of four pixels from x0 on; returns the first pixel it left for the scalar loop
// (x0 when SSE2 is not available).
int shadeSimpleSpanFourWide(const SimpleSpan& span, int py, int x0, int x1);

} // namespace swgl::raster
