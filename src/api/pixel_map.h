#pragma once
// The table lookups of the pixel transfer (GL 1.5 section 3.6.5: "Color index lookup", "Stencil index
// lookup", "RGBA to RGBA lookup") over glPixelMap's tables, as Mesa 22's llvmpipe applies them. Mesa
// looks a colour up two ways (measured on libOSMesa.so.8, see pixel_map.cpp): glReadPixels and
// glTexImage take entry round(c * (size - 1)); glDrawPixels and glCopyPixels take entry
// floor(c * 256) * size / 256 for red and green from a 256-texel table, and do not map blue and alpha.

#include "context/state.h"

#include <GL/gl.h>

#include <cstdint>
#include <vector>

namespace swgl::api {

// RGBA to RGBA lookup of one colour (4 floats) as glReadPixels and glTexImage2D do it: the clamped
// component times (size - 1), rounded half to even, picks the entry.
void mapColorForReadOrTexture(const context::PixelMaps& maps, float* rgba);

// Colour index lookup: an index (after shift and offset) becomes the RGBA of the I_TO_R .. I_TO_A
// maps; the index is masked to the map's size, which is a power of two.
void mapIndexToColor(const context::PixelMaps& maps, int64_t index, float* rgba);

// Stencil index lookup through S_TO_S, masked to its size like a colour index.
int64_t mapStencilIndex(const context::PixelMaps& maps, int64_t index);

// What glDrawPixels and glCopyPixels do with GL_MAP_COLOR on Mesa 22's llvmpipe: `texels` is the
// image as Mesa stores it in its texture (scaled and biased once; width x height, row 0 first).
// Red and green are looked up in R_TO_R and G_TO_G; blue and alpha take the red and green of the
// texel at (blue, alpha) in texture coordinates (measured: Mesa's second lookup reads the image
// instead of the blue/alpha table). Returns the fragment colours; scale and bias are not applied again.
std::vector<float> mapDrawnColors(const context::PixelMaps& maps, const std::vector<float>& texels, int width,
                                  int height);

} // namespace swgl::api
