#pragma once
// Reading texture images from application memory (GL 1.5 sections 3.6.4 and 3.8.1): unpacking with
// the glPixelStore unpack modes, conversion to RGBA, and choosing the components of the internal format.

#include "context/state.h"
#include "context/texture_objects.h"
#include "raster/texture.h"

#include <GL/gl.h>

#include <cstdint>
#include <vector>

namespace swgl::context {

// A source format of GL_UNSIGNED_BYTE components: how many there are per pixel, and which component
// becomes R, G, B and A (-1: absent; R, G, B default to 0 and A to 1, section 3.6.4).
struct SourceFormat {
    GLenum format;
    int components;
    int rgbaSource[4];
};

const SourceFormat* findSourceFormat(GLenum format);

// The base internal format of an internal format (table 3.15, sized formats, and the legacy 1..4);
// nullptr when GL does not accept it.
const raster::TextureBaseFormat* findBaseFormat(GLenum internalFormat);

// Reads width x height pixels starting at `pixels` with the unpack modes; returns RGBA8, row 0 first.
std::vector<uint8_t> unpackToRgba(const uint8_t* pixels, int width, int height, const SourceFormat& format,
                                  const PixelStoreModes& unpack);

// Writes RGBA8 pixels into the rectangle (x, y, width, height) of `image`, keeping the components of
// its base format and expanding the others as texture_objects.h says.
void storeTexels(TextureImage& image, int x, int y, int width, int height, const uint8_t* rgba);

} // namespace swgl::context
