#pragma once
// GL 1.4 point parameters (GL 1.5 section 3.3): one table row per pname, read by glPointParameter*
// (set), glGet and glPopAttrib(GL_POINT_BIT), so a new parameter is a row, not a case in each.

#include "context/context.h"

#include <span>

namespace swgl::context {

struct PointParameter {
    GLenum pname;
    int count;                         // floats the parameter holds
    float* (*values)(PointLineState&); // where they are kept
    bool nonNegative;                  // GL_INVALID_VALUE for a value below 0
};

std::span<const PointParameter> pointParameters();
const PointParameter* findPointParameter(GLenum pname); // nullptr for an unknown pname

// Copies every point parameter of `from` into `to` (GL_POINT_BIT).
void copyPointParameters(PointLineState& to, const PointLineState& from);

// What the vertex stage needs for per-vertex point sizes (geometry::PointSizing), from the state.
void derivePointSizing(const Context& ctx, geometry::PipelineState& pipeline);

} // namespace swgl::context
