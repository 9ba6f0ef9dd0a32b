#pragma once
// Per-pixel lit fragments waiting to be lit eight at a time (FragmentShading::lightLanes), for the
// states usesLitLanes() accepts: no texture, no fog, and after the lighting nothing but the depth test
// and a plain colour write. One batch may serve a run of triangles of one state: a fragment's depth is
// written as it is added, so that later triangles test against it, and the colours are written in the
// order the fragments came, so that the last one on a pixel wins, as one at a time.

#include "raster/fragment_shading.h"
#include "raster/raster.h"

#include <cstddef>

namespace swgl::raster {

// Whether triangles drawn with this state take a LitLanesBatch (drawTriangle).
bool usesLitLanes(const RasterState& state, const FramebufferView& fb);

class LitLanesBatch {
  public:
    LitLanesBatch(const RasterState& state, const FramebufferView& fb) : state_(state), fb_(fb) {}
    ~LitLanesBatch() { flush(); }
    LitLanesBatch(const LitLanesBatch&) = delete;
    LitLanesBatch& operator=(const LitLanesBatch&) = delete;

    // The fragment at (px, py), which passed the depth test, with its interpolated eye position and
    // normal (xyz each).
    void add(int px, int py, uint32_t depth24, const float eyePosition[3], const float normal[3]);
    // Lights the waiting fragments and writes their colours.
    void flush();

  private:
    const RasterState& state_;
    const FramebufferView& fb_;
    LitLanesInput waiting_;
    size_t pixel_[kFragmentBatch]; // index into the colour and depth buffers
    int count_ = 0;
};

} // namespace swgl::raster
