#pragma once
// The primitive being specified a vertex at a time: glBegin/glEnd (called, or played from a display
// list), the evaluator meshes, and glDrawArrays' strips, loops, fans and polygons. Its vertices go into
// ctx.batch, whose complete primitives are drawn whenever it holds a block (geometry/primitive_stream.h), so
// a primitive of any length takes bounded memory and draws the pixels one batch of all its vertices would.

#include "context/context.h"

#include <algorithm>
#include <cstddef>

namespace swgl::context {

// Starts a primitive of `mode` (GL_POINTS .. GL_POLYGON, checked): an empty batch, its first piece.
void beginPrimitive(Context& ctx, GLenum mode);

// Draws the complete primitives ctx.batch holds and keeps the vertices the primitive continues from.
void drawCompletePrimitives(Context& ctx);

// The batch the primitive's next vertex goes into, first drawn down to what the primitive continues from
// when it holds a block: one comparison a vertex. Drawing before the vertex, not after the block's last,
// leaves every primitive's last piece at least one vertex of its own (a polygon's closing edge).
inline geometry::VertexBatch& batchForNextVertex(Context& ctx) {
    if (ctx.batch.size() >= ctx.streamBlockVertices) drawCompletePrimitives(ctx);
    return ctx.batch;
}

// Draws what is left of the primitive, its last piece, and empties the batch.
void endPrimitive(Context& ctx);

// Streams `count` vertices of one `mode` primitive through the batch: appendRange(first, n) appends the
// primitive's vertices first .. first + n - 1 to ctx.batch, which is drawn whenever it holds a block and
// more vertices follow (as batchForNextVertex does).
template <class AppendRange>
void streamPrimitive(Context& ctx, GLenum mode, size_t count, const AppendRange& appendRange) {
    beginPrimitive(ctx, mode);
    for (size_t done = 0; done < count;) {
        if (ctx.batch.size() >= ctx.streamBlockVertices) drawCompletePrimitives(ctx);
        const size_t take = std::min(size_t(ctx.streamBlockVertices - ctx.batch.size()), count - done);
        appendRange(done, take);
        done += take;
    }
    endPrimitive(ctx);
}

// glDrawArrays of a strip, loop, fan or polygon: elements first .. first + count - 1 of the enabled
// arrays, streamed through the batch a block at a time as glBegin/glEnd's vertices are.
void drawArrayRangeStreamed(Context& ctx, GLenum mode, size_t first, size_t count);

} // namespace swgl::context
