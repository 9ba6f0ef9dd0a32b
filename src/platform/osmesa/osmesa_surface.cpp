#include "platform/osmesa/osmesa_context.h"

#include "raster/parallel_raster.h"

#include <GL/osmesa.h>

#include <cstdint>
#include <cstring>

namespace swgl::platform {

namespace {

constexpr int kMaxSurfaceSize = 16384; // OSMESA_MAX_WIDTH / OSMESA_MAX_HEIGHT, as Mesa 22

// Mesa 22 picks its depth/stencil format like this (measured with OSMesaCreateContextExt):
// depth and stencil together give Z24S8; depth alone gives Z16 up to 16 bits, else Z24; fewer than
// 16 depth bits give no depth buffer.
int effectiveDepthBits(int depthBits, int stencilBits) {
    if (depthBits <= 0) return 0;
    if (stencilBits > 0) return 24;
    if (depthBits > 16) return 24;
    return depthBits >= 16 ? 16 : 0;
}

} // namespace

bool isSupportedFormat(GLenum format, GLenum type) {
    switch (format) {
    case OSMESA_RGBA:
    case OSMESA_BGRA:
    case OSMESA_ARGB:
    case OSMESA_RGB:
        return type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_FLOAT;
    case OSMESA_BGR:
        return type == GL_UNSIGNED_BYTE; // Mesa 22 refuses BGR; we accept it
    case OSMESA_RGB_565:
        return type == GL_UNSIGNED_SHORT_5_6_5;
    default:
        return false;
    }
}

int bytesPerPixel(GLenum format, GLenum type) {
    if (format == OSMESA_RGB_565) return 2;
    const int channels = (format == OSMESA_RGB || format == OSMESA_BGR) ? 3 : 4;
    const int channelBytes = type == GL_FLOAT ? 4 : type == GL_UNSIGNED_SHORT ? 2 : 1;
    return channels * channelBytes;
}

OSMesaSurface::OSMesaSurface(GLenum format, int depthBits, int stencilBits, int accumBits)
    : format(format), depthBits(effectiveDepthBits(depthBits, stencilBits)),
      stencilBits(stencilBits > 0 ? 8 : 0), accumBits(accumBits) {
    gl.platform = this;
}

bool OSMesaSurface::bind(void* buffer, GLenum type, int newWidth, int newHeight) {
    if (!buffer || newWidth < 1 || newHeight < 1 || newWidth > kMaxSurfaceSize || newHeight > kMaxSurfaceSize)
        return false;
    if (!isSupportedFormat(format, type)) return false;
    // A buffer of another size gets a fresh (cleared) framebuffer; the same size keeps its contents.
    // The fresh one is made before anything changes: when it is refused (std::bad_alloc, caught by
    // the entry point) the context keeps the surface it had. Any accumBits above 0 gives Mesa 22's one
    // accumulation format, 16 bits a channel (measured).
    std::unique_ptr<context::Framebuffer> fresh;
    if (!framebuffer || framebuffer->width() != newWidth || framebuffer->height() != newHeight) {
        fresh = std::make_unique<context::Framebuffer>(newWidth, newHeight, depthBits, stencilBits);
        if (accumBits > 0) fresh->addAccumBuffer();
    }
    context::bindDrawSurface(gl, nullptr); // finishes drawing into the framebuffer it may replace
    if (fresh) framebuffer = std::move(fresh);
    const bool hasAlpha = format == OSMESA_RGBA || format == OSMESA_BGRA || format == OSMESA_ARGB;
    framebuffer->setAlphaBits(hasAlpha ? 8 : 0);
    framebuffer->setBackIsFront(true); // Mesa's OSMesa takes GL_BACK for its one buffer (measured)
    userBuffer = buffer;
    userType = type;
    width = newWidth;
    height = newHeight;
    context::bindDrawSurface(gl, framebuffer.get());
    gl.dirty |= context::kDirtyFramebuffer | context::kDirtyRaster;
    context::initializeViewportOnce(gl, newWidth, newHeight);
    return true;
}

void OSMesaSurface::flush(context::Context& ctx) {
    if (!userBuffer || !framebuffer) return;
    // A large frame's rows are shared out among the context's vertex workers, idle now: on its own
    // the copy kept the other cores waiting at every glFinish (4 MB at 1024², several per cent of a
    // small scene's frame).
    constexpr int kFewestRowsToShare = 64;
    if (!ctx.workers || ctx.workers->threadCount() == 1 || height < kFewestRowsToShare) {
        for (int y = 0; y < height; ++y)
            copyRowToUser(y);
        return;
    }
    constexpr int kRowsPerBlock = 32;
    ctx.workers->forEachBlock(height, kRowsPerBlock, [&](int firstRow, int endRow) {
        for (int y = firstRow; y < endRow; ++y)
            copyRowToUser(y);
    });
}

void OSMesaSurface::copyRowToUser(int y) {
    const int pixelBytes = bytesPerPixel(format, userType);
    const int stridePixels = rowLength > 0 ? rowLength : width;
    const int userRow = yUp ? y : height - 1 - y;
    auto* row = static_cast<uint8_t*>(userBuffer) + static_cast<size_t>(userRow) * stridePixels * pixelBytes;
    const uint8_t* source = framebuffer->colorRow(context::ColorBuffer::Front, y); // the one buffer
    if (format == OSMESA_RGBA && userType == GL_UNSIGNED_BYTE) { // the internal layout already
        std::memcpy(row, source, static_cast<size_t>(width) * 4);
        return;
    }
    // Channel order in the user's buffer, as indices into our RGBA.
    static constexpr int kRgba[4] = {0, 1, 2, 3}, kBgra[4] = {2, 1, 0, 3}, kArgb[4] = {3, 0, 1, 2};
    const int* order = format == OSMESA_BGRA || format == OSMESA_BGR ? kBgra
                       : format == OSMESA_ARGB                       ? kArgb
                                                                     : kRgba;
    const int channels = (format == OSMESA_RGB || format == OSMESA_BGR) ? 3 : 4;
    for (int x = 0; x < width; ++x) {
        const uint8_t* rgba = source + 4 * x;
        if (format == OSMESA_RGB_565) {
            uint16_t packed =
                static_cast<uint16_t>(((rgba[0] >> 3) << 11) | ((rgba[1] >> 2) << 5) | (rgba[2] >> 3));
            std::memcpy(row + 2 * x, &packed, 2);
            continue;
        }
        for (int c = 0; c < channels; ++c) {
            const uint8_t value = rgba[order[c]];
            if (userType == GL_UNSIGNED_BYTE) {
                row[x * channels + c] = value;
            } else if (userType == GL_UNSIGNED_SHORT) {
                const uint16_t wide = static_cast<uint16_t>(value * 257);
                std::memcpy(row + 2 * (x * channels + c), &wide, 2);
            } else {
                const float real = value / 255.0f;
                std::memcpy(row + 4 * (x * channels + c), &real, 4);
            }
        }
    }
}

} // namespace swgl::platform
