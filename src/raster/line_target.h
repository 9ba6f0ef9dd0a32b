#pragma once
// What a line's state and framebuffer decide for every line drawn with them: decided once, per queued
// target (parallel_raster.h) or per drawLine call, not again for each line.

#include "raster/fragment_ops.h"
#include "raster/raster.h"

namespace swgl::raster {

// The framebuffer and state the simple fragment path's line writers (line.cpp, line_avx2.cpp) read.
struct SimpleLineTarget {
    uint8_t* color = nullptr;
    uint32_t* depth = nullptr; // null: no depth test
    int rowWidth = 0;
    int height = 0; // of the framebuffer: row y (GL, upwards) is y-down row height - 1 - y
    CompareFunc depthFunc = CompareFunc::Less;
    bool depthWrite = false, flat = false, perspective = false;
};

struct LineTarget {
    int widthInPixels = 1;    // lineWidthInPixels(state.lineWidth)
    PixelBounds clip;         // scissorBounds
    bool colorUsable = false; // the colour's varyings lie in range (else no line is drawn)
    bool simple = false;      // isSimpleFragmentPath
    bool thin = false;        // simple, one pixel wide, and the eight-wide walk present (line_eight_wide.h)
    SimpleLineTarget pixels;  // what the simple path's writers read
};

LineTarget lineTargetOf(const RasterState& state, const FramebufferView& fb);

// A line of drawSolidLines: from v0 to v1, coloured by provoking when flat.
struct SolidLine {
    const RasterVertex *v0, *v1, *provoking;
};

// drawSolidLine (line_stipple.h) for each of `count` lines in turn, with `target` =
// lineTargetOf(state, fb); the quads of kLineLanes at a time made together (makeLineQuads).
void drawSolidLines(const RasterState& state, const FramebufferView& fb, const LineTarget& target,
                    const SolidLine* lines, int count, const RowSubset& rows);

// drawLine (raster.h) with `target` = lineTargetOf(state, fb).
void drawLine(const RasterState& state, const FramebufferView& fb, const LineTarget& target,
              const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& provoking,
              int* stippleCounter, const RowSubset& rows);

} // namespace swgl::raster
