// Perspective division and viewport transform with llvmpipe's float rounding (Mesa 22.3: the state
// tracker's st_update_viewport, draw_llvm.c generate_viewport for shaded vertices, draw_pipe_clip.c
// interp for clipper-made ones).

#include "geometry/viewport.h"

#include <algorithm>
#include <cmath>

namespace swgl::geometry {

bool cpuHasFma() {
    return __builtin_cpu_supports("fma");
}

ViewportTransform viewportTransform(const Viewport& viewport) {
    // Mesa holds the viewport rectangle in float and the depth range in double.
    const float halfWidth = 0.5f * static_cast<float>(viewport.width);
    const float halfHeight = 0.5f * static_cast<float>(viewport.height);
    ViewportTransform result{};
    result.scale[0] = halfWidth;
    result.translate[0] = halfWidth + static_cast<float>(viewport.x);
    result.scale[1] = halfHeight;
    result.translate[1] = halfHeight + static_cast<float>(viewport.y);
    result.scale[2] = static_cast<float>(0.5 * (viewport.zFar - viewport.zNear));
    result.translate[2] = static_cast<float>(0.5 * (viewport.zNear + viewport.zFar));
    if (viewport.surfaceHeight > 0) {
        result.scale[1] = -result.scale[1];
        result.translate[1] = static_cast<float>(viewport.surfaceHeight) - result.translate[1];
    }
    return result;
}

namespace {

float mapAxis(float clipCoord, float invW, float scale, float translate, bool fused) {
    const float ndc = clipCoord * invW;
    return fused ? std::fma(ndc, scale, translate) : ndc * scale + translate;
}

} // namespace

void toWindowInto(const ClipVertex& v, const ViewportTransform& transform, const Viewport& viewport,
                  int numVaryings, raster::RasterVertex* out) {
    // gallium's clipper (C, compiled without FMA) rounds the product and the sum separately.
    const bool fused = viewport.fusedMultiplyAdd && !v.clipGenerated;
    out->invW = 1.0f / v.clipPos.w;
    out->x = mapAxis(v.clipPos.x, out->invW, transform.scale[0], transform.translate[0], fused);
    out->y = mapAxis(v.clipPos.y, out->invW, transform.scale[1], transform.translate[1], fused);
    out->z = mapAxis(v.clipPos.z, out->invW, transform.scale[2], transform.translate[2], fused);
    if (viewport.surfaceHeight > 0) out->y = static_cast<float>(viewport.surfaceHeight) - out->y;
    const int paddedCount = std::min((numVaryings + 3) / 4 * 4, raster::kMaxVaryings);
    for (int i = 0; i < numVaryings; ++i)
        out->varyings[i] = v.varyings[i];
    for (int i = numVaryings; i < paddedCount; ++i)
        out->varyings[i] = 0.0f;
}

raster::RasterVertex toWindow(const ClipVertex& v, const Viewport& viewport, int numVaryings) {
    raster::RasterVertex out{};
    toWindowInto(v, viewportTransform(viewport), viewport, numVaryings, &out);
    return out;
}

} // namespace swgl::geometry
