#pragma once
// A primitive of any length in bounded memory: a glBegin/glEnd (or an evaluator mesh) is drawn a block
// of vertices at a time. When the batch holds a block, its complete primitives are drawn (drawBatch with
// a PrimitivePiece) and the batch restarts with only the vertices the primitive type continues from, so
// that the pieces draw exactly the primitives, vertex orders, facings, provoking vertices, edge flags
// and stipple positions one long batch would.

#include "geometry/pipeline.h"
#include "geometry/vertex_batch.h"

namespace swgl::geometry {

// Vertices a glBegin/glEnd collects before its complete primitives are drawn: four of the vertex
// stage's 1024-vertex blocks, so both workers of a two-core machine share each piece.
constexpr int kStreamBlockVertices = 4096;
// The smallest block that always draws something: a piece hands on at most three vertices.
constexpr int kMinStreamBlockVertices = 4;

// Which of a piece's `count` vertices the next piece of a `type` primitive starts with, in order; returns
// how many (at most 3).
int carriedVertices(PrimitiveType type, int count, int carried[3]);

// After `batch` was drawn as `piece` of a `type` primitive: keeps only the vertices the primitive
// continues from (with their glMaterial changes, and those made after the last vertex), and makes
// `piece` the next one. The batch keeps its capacity.
void startNextPiece(PrimitiveType type, VertexBatch& batch, PrimitivePiece& piece);

} // namespace swgl::geometry
