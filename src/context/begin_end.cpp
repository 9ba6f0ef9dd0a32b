#include "context/begin_end.h"

#include "context/array_fetch.h"

#include <algorithm>

namespace swgl::context {

void beginPrimitive(Context& ctx, GLenum mode) {
    ctx.beginMode = mode;
    ctx.batch.clear();
    ctx.piece = geometry::PrimitivePiece{};
    ctx.piece.last = false;
}

void drawCompletePrimitives(Context& ctx) {
    drawBatchPiece(ctx, ctx.beginMode, ctx.piece);
    geometry::startNextPiece(static_cast<geometry::PrimitiveType>(ctx.beginMode), ctx.batch, ctx.piece);
}

void endPrimitive(Context& ctx) {
    ctx.piece.last = true;
    drawBatchPiece(ctx, ctx.beginMode, ctx.piece);
    ctx.batch.clear();
}

void drawArrayRangeStreamed(Context& ctx, GLenum mode, size_t first, size_t count) {
    const ArrayFetcher fetcher(ctx.arrays);
    if (!fetcher.hasVertices()) return;
    beginPrimitive(ctx, mode);
    for (size_t done = 0; done < count;) {
        // As batchForNextVertex: the batch is drawn when full and more vertices follow.
        if (ctx.batch.size() >= ctx.streamBlockVertices) drawCompletePrimitives(ctx);
        const size_t take = std::min(size_t(ctx.streamBlockVertices - ctx.batch.size()), count - done);
        fetchRange(fetcher, ctx.current, first + done, take, ctx.batch);
        done += take;
    }
    endPrimitive(ctx);
}

} // namespace swgl::context
