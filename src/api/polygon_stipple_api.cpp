// glPolygonStipple and glGetPolygonStipple (GL 1.5 sections 3.5.2 and 6.1.6). The pattern is a 32x32
// bitmap read and written like glBitmap data, with the unpack and pack modes of glPixelStore. It is
// unpacked when the command is issued, so a display list keeps the pattern as it was at compile time.

#include "api/pixel_image.h"
#include "context/submit.h"

#include <GL/gl.h>

#include <vector>

using namespace swgl;
using namespace swgl::context;

namespace {

constexpr int kStippleSize = 32;

// One byte per pixel (row 0 first) into rows of bits, bit i of a row holding column i.
raster::PolygonStipplePattern patternOf(const std::vector<uint8_t>& coverage) {
    raster::PolygonStipplePattern pattern{};
    for (int row = 0; row < kStippleSize; ++row)
        for (int column = 0; column < kStippleSize; ++column)
            if (coverage[size_t(row * kStippleSize + column)]) pattern[size_t(row)] |= 1u << column;
    return pattern;
}

std::vector<uint8_t> coverageOf(const raster::PolygonStipplePattern& pattern) {
    std::vector<uint8_t> coverage(size_t(kStippleSize * kStippleSize));
    for (int row = 0; row < kStippleSize; ++row)
        for (int column = 0; column < kStippleSize; ++column)
            coverage[size_t(row * kStippleSize + column)] = (pattern[size_t(row)] >> column) & 1u;
    return coverage;
}

} // namespace

extern "C" {

void glPolygonStipple(const GLubyte* mask) {
    Context* current = currentContext();
    if (!current) return;
    // A null pattern changes nothing (Mesa 22 reads no image from it).
    const bool havePattern = mask != nullptr && !refusedUnrecorded(*current);
    const raster::PolygonStipplePattern pattern =
        havePattern
            ? patternOf(api::unpackBitmap(mask, kStippleSize, kStippleSize, current->pixelStore.unpack))
            : raster::kSolidPolygonStipple;
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx) || !havePattern) return;
        ctx.polygonStipple.pattern = pattern;
        ctx.dirty |= kDirtyRaster;
    });
}

// Not compiled into display lists (a query, GL 1.5 section 5.4).
void glGetPolygonStipple(GLubyte* mask) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx) || !mask) return;
        api::packBitmap(coverageOf(ctx.polygonStipple.pattern), kStippleSize, kStippleSize,
                        ctx.pixelStore.pack, mask);
    });
}

} // extern "C"
