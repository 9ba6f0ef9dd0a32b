#include "context/point_parameters.h"

#include <GL/glext.h>

#include <algorithm>

namespace swgl::context {

namespace {

// Mesa 22: GL_POINT_SIZE_MIN, _MAX and _FADE_THRESHOLD_SIZE below 0 are GL_INVALID_VALUE; the
// attenuation coefficients are taken as given, negative ones too (measured).
const PointParameter kPointParameters[] = {
    {GL_POINT_SIZE_MIN, 1, [](PointLineState& p) { return &p.pointSizeMin; }, true},
    {GL_POINT_SIZE_MAX, 1, [](PointLineState& p) { return &p.pointSizeMax; }, true},
    {GL_POINT_FADE_THRESHOLD_SIZE, 1, [](PointLineState& p) { return &p.pointFadeThreshold; }, true},
    {GL_POINT_DISTANCE_ATTENUATION, 3, [](PointLineState& p) { return p.pointDistanceAttenuation; }, false},
};

// The implementation's point size range (GL_POINT_SIZE_RANGE, Mesa 22: 1 to 255).
constexpr float kMinPointSize = 1.0f, kMaxPointSize = 255.0f;

} // namespace

std::span<const PointParameter> pointParameters() {
    return kPointParameters;
}

const PointParameter* findPointParameter(GLenum pname) {
    for (const PointParameter& parameter : kPointParameters)
        if (parameter.pname == pname) return &parameter;
    return nullptr;
}

void copyPointParameters(PointLineState& to, const PointLineState& from) {
    for (const PointParameter& parameter : kPointParameters)
        std::copy_n(parameter.values(const_cast<PointLineState&>(from)), parameter.count,
                    parameter.values(to));
}

// Mesa 22's llvmpipe clamps the point size to [GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX] with or without
// attenuation (glPointSize 20 with max 9 draws 9 pixels, 1 with min 3 draws 3, measured), then to its
// own range. Attenuation counts only when the coefficients are not (1, 0, 0). The fade threshold is
// stored and reported but changes no pixel: llvmpipe draws points below it at their size with their
// alpha (measured: threshold 6, a point of 4.9 draws 5 pixels, alpha 255).
void derivePointSizing(const Context& ctx, geometry::PipelineState& pipeline) {
    const PointLineState& point = ctx.pointLine;
    geometry::PointSizing& sizing = pipeline.pointSizing;
    const float* attenuation = point.pointDistanceAttenuation;
    sizing.attenuated = attenuation[0] != 1.0f || attenuation[1] != 0.0f || attenuation[2] != 0.0f;
    std::copy_n(attenuation, 3, sizing.attenuation);
    sizing.minSize = std::max(point.pointSizeMin, kMinPointSize);
    sizing.maxSize = std::min(point.pointSizeMax, kMaxPointSize);
    sizing.size = point.pointSize;
    // As Mesa's vertex program: max with the minimum, then min with the maximum.
    pipeline.raster.pointSize = std::min(std::max(point.pointSize, sizing.minSize), sizing.maxSize);
}

} // namespace swgl::context
