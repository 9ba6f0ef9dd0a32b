// One-pixel points, as llvmpipe draws legacy (non-sprite) points of size 1 (lp_setup_point.c): the
// position is snapped to 1/256 pixel without the half-pixel offset and the pixel containing it is
// lit. Its snap rounds halves away from zero (util_iround) in its y-down framebuffer, so measured in
// GL's y-up coordinates a half-step rounds up in x and down in y: (2.998046875, 2.998046875) lights
// pixel (3, 2) in Mesa 22, while (2.0, 2.0) lights (2, 2).

#include "raster/fixed_point.h"
#include "raster/fragment_ops.h"
#include "raster/raster.h"

#include <cmath>

namespace swgl::raster {

void drawPoint(const RasterState& state, const FramebufferView& fb, const RasterVertex& v) {
    if (!isUsableCoordinate(v.x) || !isUsableCoordinate(v.y)) return;
    if (state.colorVarying < 0 || state.colorVarying > kMaxVaryings - 4) return;
    const float snappedX = std::round(v.x * float(kSubpixelOne));       // half away from zero
    const float snappedY = std::ceil(v.y * float(kSubpixelOne) - 0.5f); // half towards -infinity
    const int px = int(std::floor(snappedX / float(kSubpixelOne)));
    const int py = int(std::floor(snappedY / float(kSubpixelOne)));
    const PixelBounds bounds = scissorBounds(state, fb);
    if (px < bounds.x0 || px >= bounds.x1 || py < bounds.y0 || py >= bounds.y1) return;
    Fragment fragment;
    fragment.x = px;
    fragment.y = py;
    fragment.depth24 = depthToUnorm24(v.z);
    fragment.varyings = v.varyings;
    writeFragment(state, fb, fragment);
}

} // namespace swgl::raster
