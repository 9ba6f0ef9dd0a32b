#include "context/begin_end.h"

#include "context/array_fetch.h"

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
    streamPrimitive(ctx, mode, count, [&](size_t from, size_t n) {
        fetchRange(fetcher, ctx.current, first + from, n, ctx.batch);
    });
}

} // namespace swgl::context
