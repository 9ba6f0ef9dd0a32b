// glClear (GL 1.5 section 4.2.3): the pixel ownership and scissor tests apply, and so do the write
// masks (colour per channel, depth write mask decided by the caller, stencil bit mask).

#include "raster/fixed_point.h"
#include "raster/fragment_ops.h"
#include "raster/raster.h"

#include <algorithm>
#include <cstring>

namespace swgl::raster {

void clearColor(const RasterState& state, const FramebufferView& fb, const uint8_t rgba[4],
                const RowSubset& rows) {
    const PixelBounds bounds = scissorBounds(state, fb);
    if (fb.color == nullptr || bounds.empty()) return;
    // Per channel: keep the old byte where the mask is off, write the clear value where it is on;
    // done on whole pixels as 32-bit words so the common unmasked clear is a plain fill.
    uint8_t keepBytes[4], writeBytes[4];
    for (int channel = 0; channel < 4; ++channel) {
        keepBytes[channel] = state.colorWrite[channel] ? 0x00 : 0xFF;
        writeBytes[channel] = state.colorWrite[channel] ? rgba[channel] : 0x00;
    }
    uint32_t keep, value;
    std::memcpy(&keep, keepBytes, 4);
    std::memcpy(&value, writeBytes, 4);
    rows.forEachOwnedRow(bounds.y0, bounds.y1, [&](int y) {
        uint8_t* row = fb.color + (size_t(y) * size_t(fb.width) + size_t(bounds.x0)) * 4;
        if (keep == 0) { // every channel written: a fill, without reading the old pixels back
            std::fill_n(reinterpret_cast<uint32_t*>(row), bounds.x1 - bounds.x0, value);
            return;
        }
        for (int x = 0; x < bounds.x1 - bounds.x0; ++x) {
            uint32_t pixel;
            std::memcpy(&pixel, row + 4 * x, 4);
            pixel = (pixel & keep) | value;
            std::memcpy(row + 4 * x, &pixel, 4);
        }
    });
}

void clearDepth(const RasterState& state, const FramebufferView& fb, uint32_t depth24,
                const RowSubset& rows) {
    const PixelBounds bounds = scissorBounds(state, fb);
    if (fb.depth == nullptr || bounds.empty()) return;
    depth24 &= kDepthMax;
    rows.forEachOwnedRow(bounds.y0, bounds.y1, [&](int y) {
        uint32_t* row = fb.depth + size_t(y) * size_t(fb.width);
        for (int x = bounds.x0; x < bounds.x1; ++x)
            row[x] = (row[x] & ~kDepthMax) | depth24;
    });
}

void clearStencil(const RasterState& state, const FramebufferView& fb, uint8_t value, uint8_t writeMask,
                  const RowSubset& rows) {
    const PixelBounds bounds = scissorBounds(state, fb);
    if (fb.stencil == nullptr || bounds.empty()) return;
    rows.forEachOwnedRow(bounds.y0, bounds.y1, [&](int y) {
        uint8_t* row = fb.stencil + size_t(y) * size_t(fb.width);
        for (int x = bounds.x0; x < bounds.x1; ++x)
            row[x] = uint8_t((row[x] & ~writeMask) | (value & writeMask));
    });
}

} // namespace swgl::raster
