#pragma once
// Reading glDrawPixels and glBitmap images from application memory (GL 1.5 sections 3.6.4, 3.7) with
// the glPixelStore unpack modes, and the pixel transfer of section 3.6.5 (scale and bias, index shift
// and offset, the final clamp). Unpacking happens when the command is issued, so a display list keeps
// the image as it was; the transfer happens when it executes, with the state then current.

#include "context/state.h"

#include <GL/gl.h>

#include <cstdint>
#include <vector>

namespace swgl::api {

enum class PixelKind { Color, Depth, Stencil, ColorIndex };

// An image as its groups convert to (section 3.6.4): RGBA floats for colour formats (missing
// components 0, alpha 1; luminance copied to R, G, B), one float per pixel for depth, one integer per
// pixel for stencil and colour indices. Row 0 (the bottom row) first.
struct UnpackedImage {
    PixelKind kind = PixelKind::Color;
    int width = 0, height = 0;
    std::vector<float> values;    // Color: 4 per pixel; Depth: 1 per pixel
    std::vector<int64_t> indices; // Stencil, ColorIndex
};

// GL_NO_ERROR or the error glDrawPixels raises for this format and type, in Mesa 22's order (measured).
// Checks of the framebuffer (no depth or stencil buffer) are left to execution time.
GLenum validateDrawFormat(GLenum format, GLenum type);
PixelKind kindOfFormat(GLenum format);

UnpackedImage unpackImage(const void* pixels, int width, int height, GLenum format, GLenum type,
                          const context::PixelStoreModes& unpack);

// One byte per pixel, 1 where the bitmap's bit is set (GL_UNPACK_LSB_FIRST picks the bit order).
std::vector<uint8_t> unpackBitmap(const GLubyte* bitmap, int width, int height,
                                  const context::PixelStoreModes& unpack);

// The inverse for glGetPolygonStipple (section 4.3.2): writes `coverage` (one byte per pixel, nonzero
// for a set bit) as a bitmap with the pack modes. The bytes a row touches are overwritten whole, bits
// outside the image cleared, as Mesa 22 does.
void packBitmap(const std::vector<uint8_t>& coverage, int width, int height,
                const context::PixelStoreModes& pack, GLubyte* bitmap);

// Section 3.6.5: colours are scaled, biased and clamped to [0, 1] (twice, as Mesa 22 does: see the
// .cpp); depths likewise; indices shifted
// and offset. Returns the RGBA floats / Z24 depths / 8-bit stencil values the fragments carry.
std::vector<float> transferColors(const std::vector<float>& rgba,
                                  const context::PixelTransferState& transfer);
// The colours as Mesa 22 keeps them in the texture it draws glDrawPixels from: scaled, biased and
// clamped once (what mapDrawnColors, pixel_map.h, reads). Mesa picks the texture's format from the
// source type (measured: float images are not rounded to 8 bits), so no rounding here.
std::vector<float> loadedTexels(const std::vector<float>& rgba, const context::PixelTransferState& transfer);
std::vector<uint32_t> transferDepths(const std::vector<float>& depths,
                                     const context::PixelTransferState& transfer);
// Section 3.6.5, "Arithmetic on indices": shifted left (right for a negative shift), then offset.
int64_t shiftedIndex(int64_t index, const context::PixelTransferState& transfer);
std::vector<uint8_t> transferStencil(const std::vector<int64_t>& indices,
                                     const context::PixelTransferState& transfer);

} // namespace swgl::api
