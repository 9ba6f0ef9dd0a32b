#include "raster/pixel_rect.h"

#include "raster/fragment_ops.h"

#include <algorithm>
#include <cmath>

namespace swgl::raster {

namespace {

// First pixel whose centre (pixel + 0.5) is at or right of `edge`.
int firstCentreAtOrAfter(float edge) {
    return static_cast<int>(std::ceil(edge - 0.5f));
}

// The fragment rows and columns of a rectangle, clipped to what the scissor and the framebuffer allow.
struct CoveredPixels {
    ZoomedSpan columns, rows;
    int x0, x1, y0, y1;
};

CoveredPixels coveredPixels(const RasterState& state, const FramebufferView& fb,
                            const PixelPlacement& placement, int width, int height) {
    CoveredPixels covered;
    covered.columns = zoomedSpan(placement.x, width, placement.zoomX);
    covered.rows = zoomedSpan(placement.y, height, placement.zoomY);
    const PixelBounds bounds = scissorBounds(state, fb);
    covered.x0 = std::max(covered.columns.first, bounds.x0);
    covered.x1 = std::min(covered.columns.end, bounds.x1);
    covered.y0 = std::max(covered.rows.first, bounds.y0);
    covered.y1 = std::min(covered.rows.end, bounds.y1);
    return covered;
}

} // namespace

ZoomedSpan zoomedSpan(int origin, int size, float zoom) {
    ZoomedSpan span;
    span.origin = origin;
    span.size = size;
    span.zoom = zoom;
    if (size <= 0 || !(std::fabs(zoom) > 0.0f) || !std::isfinite(zoom)) return span;
    const float far = float(origin) + float(size) * zoom;
    const float low = std::min(float(origin), far), high = std::max(float(origin), far);
    // Clamped so that huge zooms cannot overflow int; nothing beyond 2^24 is inside a framebuffer.
    constexpr float kLimit = float(1 << 24);
    span.first = firstCentreAtOrAfter(std::clamp(low, -kLimit, kLimit));
    span.end = firstCentreAtOrAfter(std::clamp(high, -kLimit, kLimit));
    return span;
}

// llvmpipe samples the image as a texture whose coordinate steps by 1 / (size * zoom) per pixel, in
// float; computing it the same way gives the same source pixel except at a few exact ties.
int ZoomedSpan::sourceIndex(int pixel) const {
    if (zoom == 1.0f) return pixel - origin;
    if (zoom == -1.0f) return origin - 1 - pixel;
    const float step = 1.0f / (float(size) * zoom);
    const float coordinate = (float(pixel) + 0.5f - float(origin)) * step;
    const int index = static_cast<int>(std::floor(coordinate * float(size)));
    return std::clamp(index, 0, size - 1);
}

void drawPixelRectangle(const RasterState& state, const FramebufferView& fb, const PixelPlacement& placement,
                        const PixelRectangle& rectangle) {
    const CoveredPixels covered = coveredPixels(state, fb, placement, rectangle.width, rectangle.height);
    float varyings[kMaxVaryings] = {};
    std::copy_n(rectangle.varyings, std::min(rectangle.numVaryings, kMaxVaryings), varyings);
    Fragment fragment;
    fragment.varyings = varyings;
    fragment.depth24 = rectangle.depth24;
    for (int y = covered.y0; y < covered.y1; ++y) {
        const size_t rowStart = size_t(covered.rows.sourceIndex(y)) * size_t(rectangle.width);
        for (int x = covered.x0; x < covered.x1; ++x) {
            const size_t source = rowStart + size_t(covered.columns.sourceIndex(x));
            if (rectangle.coverage && !rectangle.coverage[source]) continue;
            if (rectangle.rgba) std::copy_n(rectangle.rgba + source * 4, 4, varyings + state.colorVarying);
            if (rectangle.depths) fragment.depth24 = rectangle.depths[source];
            fragment.x = x;
            fragment.y = y;
            writeFragment(state, fb, fragment);
        }
    }
}

void drawStencilRectangle(const RasterState& state, const FramebufferView& fb,
                          const PixelPlacement& placement, int width, int height, const uint8_t* stencil) {
    if (fb.stencil == nullptr) return;
    const CoveredPixels covered = coveredPixels(state, fb, placement, width, height);
    const uint8_t writeMask = state.stencil.writeMask;
    for (int y = covered.y0; y < covered.y1; ++y) {
        const size_t rowStart = size_t(covered.rows.sourceIndex(y)) * size_t(width);
        for (int x = covered.x0; x < covered.x1; ++x) {
            uint8_t& stored = fb.stencil[size_t(y) * size_t(fb.width) + size_t(x)];
            const uint8_t value = stencil[rowStart + size_t(covered.columns.sourceIndex(x))];
            stored = uint8_t((stored & ~writeMask) | (value & writeMask));
        }
    }
}

} // namespace swgl::raster
