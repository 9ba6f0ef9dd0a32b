#pragma once
// Line stipple (GL 1.5 section 3.4.2), done as gallium's draw module does it for llvmpipe: a
// stippled line is cut into the sub-lines its pattern turns on, each drawn as an ordinary line.

#include "raster/line_target.h"
#include "raster/raster.h"

namespace swgl::raster {

// One line without stipple (line.cpp), on the rows of `rows`.
void drawSolidLine(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
                   const RasterVertex& v1, const RasterVertex& provoking, const RowSubset& rows);
// The same with what the state decides for every line decided already (line_target.h).
void drawSolidLine(const RasterState& state, const FramebufferView& fb, const LineTarget& target,
                   const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& provoking,
                   const RowSubset& rows);

// Whether stipple counter value `counter` falls on a set bit of `pattern` repeated `factor` times.
inline bool stippleBitSet(int counter, uint16_t pattern, int factor) {
    const int bit = (counter / factor) & 15;
    return (pattern >> bit) & 1u;
}

} // namespace swgl::raster
