#pragma once
// Clipping in homogeneous clip space: one algorithm, parameterised by the plane, for the six view-volume
// planes and the user clip planes. See src/geometry/README.md.

#include "math/vec.h"
#include "raster/raster.h"

#include <cstdint>

namespace swgl::geometry {

constexpr int kMaxUserClipPlanes = 6;
constexpr int kMaxVaryings = raster::kMaxVaryings;

// A vertex in clip space with everything that gets interpolated along a clipped edge.
struct ClipVertex {
    Vec4 clipPos;
    Vec4 eyePos;              // needed for user clip planes (GL tests them in eye space)
    float varyings[kMaxVaryings];
    bool edgeFlag = true;     // the polygon edge that starts at this vertex is a boundary edge
};

// Planes as a + b*x + c*y + d*z + e*w >= 0 being inside. View-volume planes act on clipPos,
// user planes (already transformed to eye space by the inverse modelview at glClipPlane time) on eyePos.
struct ClipPlanes {
    uint32_t enabledUserPlanes = 0; // bit i: GL_CLIP_PLANEi enabled
    Vec4 userPlanes[kMaxUserClipPlanes];
};

// Bit i (0..5) set: outside view-volume plane i (-x, +x, -y, +y, -z, +z: w+x<0, w-x<0, ...);
// bit 6+j: outside user plane j.
uint32_t clipCodes(const ClipVertex& v, const ClipPlanes& planes);

// Clips a convex polygon given in order. Writes at most `maxOut` vertices to `out` and returns how many
// (0 when nothing is left). New edges lying on a clip plane get edgeFlag = false. `numVaryings` varyings
// are interpolated. Always interpolates from the inside vertex, so two polygons sharing an edge produce
// bit-identical vertices on it.
int clipPolygon(const ClipVertex* in, int count, const ClipPlanes& planes, int numVaryings, ClipVertex* out,
                int maxOut);

// Clips a segment; returns false when nothing is left.
bool clipLine(ClipVertex& a, ClipVertex& b, const ClipPlanes& planes, int numVaryings);

} // namespace swgl::geometry
