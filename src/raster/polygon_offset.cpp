#include "raster/polygon_offset.h"

#include <algorithm>
#include <cmath>

namespace swgl::raster {

namespace {

// llvmpipe's minimum resolvable difference for a 24-bit unorm depth buffer, 1 / (2^24 - 1), doubled
// as gallium scales glPolygonOffset's units (computed in double, used as float).
constexpr double kUnitsScale = 2.0 / 16777215.0;

} // namespace

float polygonOffsetOf(float factor, float units, const RasterVertex& v0, const RasterVertex& v1,
                      const RasterVertex& v2) {
    // Edge vectors from v2 and the x, y parts of their cross product over the determinant: the
    // plane's gradients, in the order gallium's offset stage forms them.
    const float ex = v0.x - v2.x, ey = v0.y - v2.y, ez = v0.z - v2.z;
    const float fx = v1.x - v2.x, fy = v1.y - v2.y, fz = v1.z - v2.z;
    const float determinant = ex * fy - ey * fx;
    const float slope = determinant == 0.0f ? 0.0f
                                            : std::max(std::fabs((ey * fz - ez * fy) / determinant),
                                                       std::fabs((ez * fx - ex * fz) / determinant));
    return polygonOffsetUnits(units) + slope * factor;
}

float feedbackPolygonOffsetOf(float factor, const RasterVertex& v0, const RasterVertex& v1,
                              const RasterVertex& v2) {
    const float ex = v0.x - v2.x, ey = v0.y - v2.y, ez = v0.z - v2.z;
    const float fx = v1.x - v2.x, fy = v1.y - v2.y, fz = v1.z - v2.z;
    const float determinant = ex * fy - ey * fx;
    const float inverseDeterminant = determinant == 0.0f ? 0.0f : 1.0f / determinant;
    const float slope = std::max(std::fabs((ey * fz - ez * fy) * inverseDeterminant),
                                 std::fabs((ez * fx - ex * fz) * inverseDeterminant));
    return slope * factor;
}

float polygonOffsetUnits(float units) {
    return float(double(units) * kUnitsScale);
}

void applyDepthOffset(float offset, RasterVertex* vertices, int count) {
    for (int i = 0; i < count; ++i)
        vertices[i].z += offset;
}

} // namespace swgl::raster
