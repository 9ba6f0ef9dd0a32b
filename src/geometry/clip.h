#pragma once
// Clipping in homogeneous clip space: one algorithm, parameterised by the plane, for the six view-volume
// planes and the user clip planes. It reproduces gallium's draw clipper (draw_pipe_clip.c), which
// llvmpipe runs for every primitive with a vertex outside (no guard band). See src/geometry/README.md.

#include "math/vec.h"
#include "raster/raster.h"

#include <cstdint>

namespace swgl::geometry {

constexpr int kMaxUserClipPlanes = 6;
constexpr int kMaxVaryings = raster::kMaxVaryings;
constexpr int kViewVolumePlaneCount = 6;
constexpr int kMaxClipPlanes = kViewVolumePlaneCount + kMaxUserClipPlanes;
// Each plane adds at most one vertex to a convex polygon: a triangle leaves at most 3 + 12 vertices.
constexpr int kMaxClippedTriangleVertices = 3 + kMaxClipPlanes;
// Largest polygon clipPolygon accepts; larger input is rejected (returns 0).
constexpr int kMaxClipInputVertices = 64;

// A vertex in clip space with everything that gets interpolated along a clipped edge.
struct ClipVertex {
    Vec4 clipPos;
    Vec4 eyePos; // needed for user clip planes tested in eye space
    float varyings[kMaxVaryings];
    bool edgeFlag = true;       // the polygon edge that starts at this vertex is a boundary edge
    bool clipGenerated = false; // made by the clipper (toWindow rounds these as gallium's C clipper does)
};

// Where user clip planes are tested. GL 1.5 section 2.12 defines them in eye space. Mesa's state tracker
// instead hands llvmpipe clip-space planes (eye plane * inverse projection, Mesa's _ClipUserPlane) and
// tests them against the clip position, so `Clip` with such planes reproduces Mesa's rounding.
enum class UserPlaneSpace : uint8_t { Eye, Clip };

// Planes as a*x + b*y + c*z + d*w >= 0 being inside. View-volume planes act on clipPos; user planes
// act on eyePos or clipPos as userPlaneSpace says.
struct ClipPlanes {
    uint32_t enabledUserPlanes = 0; // bit i: GL_CLIP_PLANEi enabled
    Vec4 userPlanes[kMaxUserClipPlanes];
    UserPlaneSpace userPlaneSpace = UserPlaneSpace::Eye;
};

// The view-volume planes in gallium's order, which is also the order they are clipped in:
// bit 0: x <= w, 1: -w <= x, 2: y <= w, 3: -w <= y, 4: -w <= z (near), 5: z <= w (far).
constexpr Vec4 kViewVolumePlanes[kViewVolumePlaneCount] = {
    {-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {0, 0, -1, 1},
};
constexpr uint32_t kViewVolumeCodes = (1u << kViewVolumePlaneCount) - 1;
constexpr uint32_t kUserPlaneCodeShift = kViewVolumePlaneCount;
// Set for the one point inside every plane that has no window position: clipPos = (0, 0, 0, 0).
// Primitives with such a vertex are dropped (Mesa would divide by zero).
constexpr uint32_t kDegenerateCode = 1u << kMaxClipPlanes;

// Bit i (0..5): outside view-volume plane i of kViewVolumePlanes; bit 6+j: outside user plane j;
// kDegenerateCode as above. A NaN or -inf plane distance counts as outside, so NaN vertices are never
// accepted trivially. 0 means the vertex is inside everything.
uint32_t clipCodes(const ClipVertex& v, const ClipPlanes& planes);

// Clips a convex polygon given in order. Writes at most `maxOut` vertices to `out` and returns how many
// (0 when nothing is left, when a plane distance is NaN or infinite, or when the output would not fit).
// Planes are applied in code-bit order, only those some input vertex is outside of (as gallium does).
// The output starts with the first surviving input vertex; a triangle fan (out[i-1], out[i], out[0])
// reproduces gallium's triangles. Edge flags: a new edge along a view-volume plane gets false, a new
// edge along a user plane gets true (gallium copies NVIDIA here), a cut edge keeps its flag.
// Intersections interpolate from whichever endpoint lies nearer the plane (ties: the inside one), with
// t computed from that endpoint, so two polygons sharing an edge produce bit-identical vertices on it.
int clipPolygon(const ClipVertex* in, int count, const ClipPlanes& planes, int numVaryings, ClipVertex* out,
                int maxOut);

// Clips a segment; returns false when nothing is left. Both ends are interpolated from the original
// segment (gallium's Liang-Barsky form), and the segment is dropped when t0 + t1 >= 1.
bool clipLine(ClipVertex& a, ClipVertex& b, const ClipPlanes& planes, int numVaryings);

// A point is drawn only when its vertex is inside every plane (GL 1.5 section 2.12).
inline bool pointVisible(const ClipVertex& v, const ClipPlanes& planes) {
    return clipCodes(v, planes) == 0;
}

} // namespace swgl::geometry
