#pragma once
// Decomposes GL's ten primitive types into triangles, lines and points, in the vertex order and with
// the edge flags Mesa's gallium draw module uses (so that interpolation and the quad diagonal match
// llvmpipe), with GL's provoking vertex last in every triangle and line (GL 1.5 table 2.12).

#include "geometry/pipeline.h"

#include <cstdint>

namespace swgl::geometry {

// Edge flag bits of an assembled triangle: bit k set means the edge from corner k to corner k+1 (mod 3)
// is a polygon boundary edge (drawn in GL_LINE mode, its start vertex drawn in GL_POINT mode).
constexpr uint8_t kAllEdges = 0b111;

struct AssembledTriangle {
    int corner[3];
    uint8_t boundaryEdges;
    int provoking;
};

struct AssembledLine {
    int end[2];
    int provoking;
};

// Calls sink.triangle(AssembledTriangle), sink.line(AssembledLine) or sink.point(int) for each
// primitive of `type` over vertices 0..count-1. `edgeFlags` holds the per-vertex glEdgeFlag values,
// which apply to independent triangles, quads and polygons only. `piece` says where the vertices lie in
// a primitive drawn in pieces (primitive_stream.h): a later piece of a loop starts with its first vertex
// and the last one drawn, and draws no line between them; a polygon's first and closing edges lie in its
// first and last pieces; a strip's triangle parity goes on from the piece before.
template <class Sink>
void assemblePrimitives(PrimitiveType type, int count, const uint8_t* edgeFlags, const PrimitivePiece& piece,
                        Sink& sink);

} // namespace swgl::geometry

#include "geometry/primitive_assembly_impl.h"
