#pragma once
// Lines one pixel wide on the simple fragment path (isSimpleFragmentPath), eight major-axis steps at a
// time with AVX2 (line_avx2.cpp). Each step of such a line is at most one pixel, so the eight are
// distinct pixels: their depth and colour are computed in lanes, exactly as line_steps.h computes one
// step's, and the stored bytes are the scalar writer's (line.cpp).

#include "raster/line_target.h"
#include "raster/line_walk.h"
#include "raster/raster.h"

#include <cstdint>

namespace swgl::raster {

struct ThinLine {
    bool xMajor;
    // The box of pixels (y-down indices, major is x for an x-major line) the walk covers.
    int64_t majorBegin, majorEnd, minorBegin, minorEnd;
    // The steps' parameter, depth and colour (line_steps.h).
    float majorStart, majorDelta, depthStart, depthDelta;
    float invW0, invW1, color0[4], color1[4];
    uint8_t flatColor[4] = {};      // set only when target->flat
    const SimpleLineTarget* target; // the framebuffer and the state's choices
};

// Where a thin line's walk starts: the steps [liveBegin, liveEnd) both end edges admit (within the
// box), the lower side's first covered minor at liveBegin and its edge value there (in [0, stepMinor)),
// and the side's steps (AxisEdge), all integers.
struct ThinLineStart {
    int64_t liveBegin = 0, liveEnd = 0;
    int32_t minor0 = 0;
    double value0 = 0.0, stepMajor = 0.0, stepMinor = 1.0;
};

// Draws the line's pixels on the rows `rows` owns, walking its quad's `edges`. Returns
// false, drawing nothing, without AVX2 or when the line spans more bands of rows than it tracks; the
// caller then walks it one step at a time.
bool drawThinLineEightWide(const ThinLine& line, const LineEdges& edges, const RowSubset& rows);

// makeLineQuads' lanes in AVX2 (out.width already set); false, doing nothing, where this build has no
// AVX2. Call only where hasEightWidePath() (simple_span.h) holds.
bool makeLineQuadsEightWide(const YDownPoint a[kLineLanes], const YDownPoint b[kLineLanes],
                            LineQuadLanes& out);

// The box (ThinLine's majorBegin .. minorEnd, within `clip`, in a framebuffer `height` rows high) and
// the start of the walk of each of kLineLanes one-pixel-wide quads, computed in lanes; bit k of the result
// says lane k's are set (0 without AVX2, or for a lane whose line is 4096 pixels long or more, as the
// lanes' double-precision arithmetic is exact only below that). The same as drawThinLineEightWide's.
int setUpThinLines(const LineQuadLanes& quads, const PixelBounds& clip, int height,
                   ThinLine lines[kLineLanes], ThinLineStart starts[kLineLanes]);

// drawThinLineEightWide for a line whose walk setUpThinLines started.
bool drawThinLineFrom(const ThinLine& line, const ThinLineStart& start, const RowSubset& rows);

} // namespace swgl::raster
