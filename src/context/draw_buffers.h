#pragma once
// Which colour buffers drawing writes and reading reads (GL 1.5 sections 4.2.1, 4.3.2), and drawing
// into several of them. The rasterizer writes one colour buffer; GL_FRONT_AND_BACK draws the same
// fragments into both, each blended with its own destination, with one depth and stencil buffer.
// Running the draw once per colour buffer from the same depth and stencil start does exactly that:
// which fragments survive the tests depends on depth, stencil and the fragments only, never on a
// colour buffer, so both passes keep the same fragments and leave the same depth and stencil.

#include "context/context.h"

namespace swgl::context {

// The colour buffers GL_DRAW_BUFFER names on the current surface, back first (0, 1 or 2 of them).
struct DrawColorBuffers {
    ColorBuffer buffers[2] = {}; // the first `count` are meaningful
    int count = 0;
};
DrawColorBuffers drawColorBuffers(const Context& ctx);

// The colour buffer GL_READ_BUFFER names: GL_FRONT_AND_BACK and GL_LEFT read the front, as Mesa does.
ColorBuffer readColorBuffer(const Context& ctx);

// One draw into every colour buffer of the draw buffer. `state` is the raster state the draw uses:
// it says whether depth or stencil can change, so that only then they are saved for a second pass.
class DrawPasses {
  public:
    DrawPasses(Context& ctx, const raster::RasterState& state);
    int count() const { return passCount_; }
    // Points ctx.pipeline.framebuffer at the colour buffer of pass `pass` (in order from 0), first
    // putting depth and stencil back as the first pass found them.
    void begin(int pass);

  private:
    Context& ctx_;
    DrawColorBuffers targets_;
    int passCount_;
    bool keepsDepthStencil_;
    Framebuffer::DepthStencilCopy start_;
};

// Runs `draw()` once per draw colour buffer (once with colour masked for GL_NONE). Needs a surface.
template <class Draw> void drawIntoColorBuffers(Context& ctx, const raster::RasterState& state, Draw&& draw) {
    DrawPasses passes(ctx, state);
    for (int pass = 0; pass < passes.count(); ++pass) {
        passes.begin(pass);
        draw();
    }
}

} // namespace swgl::context
