#include "context/accum_buffer.h"

#include "context/draw_buffers.h"
#include "raster/accum.h"

namespace swgl::context {

namespace {

// The accumulation buffer and the region glAccum and glClear work on: as in Mesa, the drawing
// region cut to the scissor box when the scissor test is on (GL 1.5 section 4.2.4 leaves glAccum's
// region to the "pixels of the window"; Mesa 22 restricts it to the scissor, measured).
struct AccumRegion {
    raster::AccumTarget target;
    raster::PixelBounds bounds;
};

AccumRegion accumRegion(Context& ctx) {
    validate(ctx);
    Framebuffer& surface = *ctx.drawSurface;
    // glAccum reads and writes colour on this thread: what is queued for the surface lands first.
    finishQueuedDrawing(ctx);
    return {{surface.accum(), surface.width()},
            raster::scissorBounds(ctx.pipeline.raster, ctx.pipeline.framebuffer)};
}

// GL_LOAD and GL_ACCUM read the colour buffer GL_READ_BUFFER names.
template <bool Load> void fromColor(Context& ctx, float value) {
    const AccumRegion region = accumRegion(ctx);
    const uint8_t* color = ctx.drawSurface->colorRow(readColorBuffer(ctx), 0);
    raster::accumulateColor(region.target, region.bounds, color, value, Load);
}

// GL_RETURN writes every colour buffer of the draw buffer, through the colour write mask.
void returnToColor(Context& ctx, float value) {
    const AccumRegion region = accumRegion(ctx);
    const DrawColorBuffers targets = drawColorBuffers(ctx);
    for (int i = 0; i < targets.count; ++i) {
        uint8_t* color = ctx.drawSurface->writableColor(targets.buffers[i]);
        raster::returnAccum(region.target, region.bounds, color, value, ctx.colorBuffer.writeMask);
    }
}

void multiply(Context& ctx, float value) {
    const AccumRegion region = accumRegion(ctx);
    raster::multiplyAccum(region.target, region.bounds, value);
}

void add(Context& ctx, float value) {
    const AccumRegion region = accumRegion(ctx);
    raster::addToAccum(region.target, region.bounds, value);
}

struct AccumOperation {
    GLenum op;
    void (*run)(Context&, float value);
};

const AccumOperation kAccumOperations[] = {
    {GL_ACCUM, fromColor<false>},
    {GL_LOAD, fromColor<true>},
    {GL_RETURN, returnToColor},
    {GL_MULT, multiply},
    {GL_ADD, add},
};

const AccumOperation* findAccumOperation(GLenum op) {
    for (const AccumOperation& operation : kAccumOperations)
        if (operation.op == op) return &operation;
    return nullptr;
}

} // namespace

bool isAccumOperation(GLenum op) {
    return findAccumOperation(op) != nullptr;
}

void accumulate(Context& ctx, GLenum op, float value) {
    findAccumOperation(op)->run(ctx, value);
}

void clearAccumBuffer(Context& ctx) {
    if (!ctx.drawSurface || !ctx.drawSurface->accum()) return;
    const AccumRegion region = accumRegion(ctx);
    int16_t value[4];
    for (int i = 0; i < 4; ++i)
        value[i] = raster::accumClearValue(ctx.accum.clearValue[i]);
    raster::clearAccum(region.target, region.bounds, value);
}

} // namespace swgl::context
