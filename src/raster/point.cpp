// Non-sprite points (GL 1.5 section 3.3), as llvmpipe draws "legacy" points (lp_setup_point.c): the
// position is snapped to 1/256 pixel without the half-pixel offset, the size is rounded to a whole
// number of pixels, and a square of that many pixels is lit around the snapped position.
//
// The snap rounds halves away from zero (util_iround) in llvmpipe's y-down framebuffer, so measured
// in GL's y-up coordinates a half-step rounds up in x and down in y: (2.998046875, 2.998046875)
// lights pixel (3, 2) in Mesa 22, while (2.0, 2.0) lights (2, 2).
//
// Size: round(256 * size), plus 127, truncated to whole pixels, at least one: 1.5 draws 1 pixel,
// 1.6 draws 2, 2.5 draws 2. An odd size n is centred on the pixel holding the snapped position
// (n - 1) / 2 pixels each side; an even size n starts n / 2 pixels before the pixel border nearest
// to it. Both checked on 300 random points of sizes 0.5 to 7.5 against Mesa 22.

#include "raster/edge.h"
#include "raster/fixed_point.h"
#include "raster/fragment_ops.h"
#include "raster/raster.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace swgl::raster {

namespace {

// The point's width in whole pixels, from a size already clamped to the implementation's range.
int64_t pointWidthInPixels(float size) {
    const int64_t fixedSize = int64_t(std::round(size * float(kSubpixelOne)));
    return std::max<int64_t>(1, (fixedSize + kSubpixelOne / 2 - 1) >> kSubpixelBits);
}

// First pixel of the square along one axis, from the snapped coordinate.
int64_t firstPixel(int64_t snapped, int64_t width) {
    if (width & 1) return floorDiv(snapped, kSubpixelOne) - (width - 1) / 2;
    return floorDiv(snapped + kSubpixelOne / 2, kSubpixelOne) - width / 2;
}

} // namespace

void drawPoint(const RasterState& state, const FramebufferView& fb, const RasterVertex& v,
               const RowSubset& rows) {
    if (!isUsableCoordinate(v.x) || !isUsableCoordinate(v.y)) return;
    if (state.colorVarying < 0 || state.colorVarying > kMaxVaryings - 4) return;
    const int64_t snappedX = int64_t(std::round(v.x * float(kSubpixelOne)));       // half away from zero
    const int64_t snappedY = int64_t(std::ceil(v.y * float(kSubpixelOne) - 0.5f)); // half towards -infinity
    const int64_t width = pointWidthInPixels(state.pointSize);
    const int64_t x0 = firstPixel(snappedX, width), y0 = firstPixel(snappedY, width);
    const PixelBounds bounds = scissorBounds(state, fb);
    const int64_t xBegin = std::max<int64_t>(x0, bounds.x0), xEnd = std::min<int64_t>(x0 + width, bounds.x1);
    const int64_t yBegin = std::max<int64_t>(y0, bounds.y0), yEnd = std::min<int64_t>(y0 + width, bounds.y1);
    Fragment fragment;
    fragment.depth24 = depthToUnorm24(v.z);
    fragment.varyings = v.varyings;
    for (int64_t y = yBegin; y < yEnd; ++y) {
        if (!rows.owns(int(y))) continue;
        for (int64_t x = xBegin; x < xEnd; ++x) {
            fragment.x = int(x);
            fragment.y = int(y);
            writeFragment(state, fb, fragment);
        }
    }
}

} // namespace swgl::raster
