#include "raster/lit_lanes_batch.h"

#include "raster/fixed_point.h"
#include "raster/fragment_ops.h"

namespace swgl::raster {

bool usesLitLanes(const RasterState& state, const FramebufferView& fb) {
    const FragmentShading& shading = state.shading;
    const int interpolated = triangleVaryingCount(state);
    return shading.enabled && shading.lightLanes && !shading.texture.enabled && !shading.fog.enabled &&
           !state.flatShading && shading.eyePositionVarying >= 0 &&
           shading.eyePositionVarying + 3 <= interpolated && shading.eyeNormalVarying >= 0 &&
           shading.eyeNormalVarying + 3 <= interpolated && isSimpleAfterShading(state, fb);
}

void LitLanesBatch::add(int px, int py, uint32_t depth24, const float eyePosition[3], const float normal[3]) {
    const size_t pixel = size_t(py) * size_t(fb_.width) + size_t(px);
    if (state_.depthTest && fb_.depth && state_.depthWrite)
        fb_.depth[pixel] = (fb_.depth[pixel] & ~kDepthMax) | depth24;
    pixel_[count_] = pixel;
    waiting_.eyeX[count_] = eyePosition[0], waiting_.eyeY[count_] = eyePosition[1];
    waiting_.eyeZ[count_] = eyePosition[2];
    waiting_.normalX[count_] = normal[0], waiting_.normalY[count_] = normal[1];
    waiting_.normalZ[count_] = normal[2];
    if (++count_ == kFragmentBatch) flush();
}

void LitLanesBatch::flush() {
    if (count_ == 0) return;
    for (int lane = count_; lane < kFragmentBatch; ++lane) { // spare lanes repeat the last fragment
        const int last = count_ - 1;
        waiting_.eyeX[lane] = waiting_.eyeX[last], waiting_.eyeY[lane] = waiting_.eyeY[last];
        waiting_.eyeZ[lane] = waiting_.eyeZ[last];
        waiting_.normalX[lane] = waiting_.normalX[last], waiting_.normalY[lane] = waiting_.normalY[last];
        waiting_.normalZ[lane] = waiting_.normalZ[last];
    }
    LitLanesOutput lit;
    state_.shading.lightLanes(state_.shading.lighting, waiting_, &lit);
    for (int k = 0; k < count_; ++k) {
        // shadeLitFragment's colour sum, then writeColor's conversion.
        const float rgba[4] = {lit.primary[0][k] + lit.secondary[0][k],
                               lit.primary[1][k] + lit.secondary[1][k],
                               lit.primary[2][k] + lit.secondary[2][k], lit.primary[3][k]};
        uint8_t* color = fb_.color + pixel_[k] * 4;
        for (int c = 0; c < 4; ++c)
            color[c] = floatToUnorm8(rgba[c]);
    }
    count_ = 0;
}

} // namespace swgl::raster
