#pragma once
// What a texture's base format keeps of an RGBA colour (GL 1.5 table 3.15), with the channels it lacks
// expanded as texturing reads them (table 3.21): alpha-only textures have black colour, luminance and
// intensity repeat red, formats without alpha are opaque. One rule for the stored texels (bytes) and
// for the border colour (floats, section 3.8.8), which GL converts the same way.

#include "raster/texture.h"

namespace swgl::context {

// `one` is the channel's full value (255 or 1.0f).
template <class Channel>
void keepBaseFormatChannels(raster::TextureBaseFormat base, const Channel* rgba, Channel one, Channel* out) {
    using raster::TextureBaseFormat;
    const Channel r = rgba[0], a = rgba[3];
    switch (base) {
    case TextureBaseFormat::Alpha:
        out[0] = out[1] = out[2] = Channel(0), out[3] = a;
        break;
    case TextureBaseFormat::Luminance:
        out[0] = out[1] = out[2] = r, out[3] = one;
        break;
    case TextureBaseFormat::LuminanceAlpha:
        out[0] = out[1] = out[2] = r, out[3] = a;
        break;
    case TextureBaseFormat::Intensity:
        out[0] = out[1] = out[2] = out[3] = r;
        break;
    case TextureBaseFormat::Rgb:
        out[0] = r, out[1] = rgba[1], out[2] = rgba[2], out[3] = one;
        break;
    case TextureBaseFormat::Rgba:
        for (int c = 0; c < 4; ++c)
            out[c] = rgba[c];
        break;
    }
}

} // namespace swgl::context
