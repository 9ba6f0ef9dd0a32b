#include "context/begin_end.h"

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

} // namespace swgl::context
