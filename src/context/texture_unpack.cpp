#include "context/texture_unpack.h"

#include "context/base_format_texel.h"

#include <GL/glext.h>

namespace swgl::context {

namespace {

using raster::TextureBaseFormat;

// Luminance is copied into R, G and B (section 3.6.4, "Conversion to RGB").
constexpr SourceFormat kSourceFormats[] = {
    {GL_RGB, 3, {0, 1, 2, -1}},     {GL_RGBA, 4, {0, 1, 2, 3}},       {GL_BGR, 3, {2, 1, 0, -1}},
    {GL_BGRA, 4, {2, 1, 0, 3}},     {GL_LUMINANCE, 1, {0, 0, 0, -1}}, {GL_LUMINANCE_ALPHA, 2, {0, 0, 0, 1}},
    {GL_ALPHA, 1, {-1, -1, -1, 0}}, {GL_RED, 1, {0, -1, -1, -1}},     {GL_GREEN, 1, {-1, 0, -1, -1}},
    {GL_BLUE, 1, {-1, -1, 0, -1}},
};

struct InternalFormat {
    GLenum internalFormat;
    TextureBaseFormat base;
};

constexpr InternalFormat kInternalFormats[] = {
    {1, TextureBaseFormat::Luminance},
    {2, TextureBaseFormat::LuminanceAlpha},
    {3, TextureBaseFormat::Rgb},
    {4, TextureBaseFormat::Rgba},
    {GL_ALPHA, TextureBaseFormat::Alpha},
    {GL_ALPHA4, TextureBaseFormat::Alpha},
    {GL_ALPHA8, TextureBaseFormat::Alpha},
    {GL_ALPHA12, TextureBaseFormat::Alpha},
    {GL_ALPHA16, TextureBaseFormat::Alpha},
    {GL_LUMINANCE, TextureBaseFormat::Luminance},
    {GL_LUMINANCE4, TextureBaseFormat::Luminance},
    {GL_LUMINANCE8, TextureBaseFormat::Luminance},
    {GL_LUMINANCE12, TextureBaseFormat::Luminance},
    {GL_LUMINANCE16, TextureBaseFormat::Luminance},
    {GL_LUMINANCE_ALPHA, TextureBaseFormat::LuminanceAlpha},
    {GL_LUMINANCE4_ALPHA4, TextureBaseFormat::LuminanceAlpha},
    {GL_LUMINANCE6_ALPHA2, TextureBaseFormat::LuminanceAlpha},
    {GL_LUMINANCE8_ALPHA8, TextureBaseFormat::LuminanceAlpha},
    {GL_LUMINANCE12_ALPHA4, TextureBaseFormat::LuminanceAlpha},
    {GL_LUMINANCE12_ALPHA12, TextureBaseFormat::LuminanceAlpha},
    {GL_LUMINANCE16_ALPHA16, TextureBaseFormat::LuminanceAlpha},
    {GL_INTENSITY, TextureBaseFormat::Intensity},
    {GL_INTENSITY4, TextureBaseFormat::Intensity},
    {GL_INTENSITY8, TextureBaseFormat::Intensity},
    {GL_INTENSITY12, TextureBaseFormat::Intensity},
    {GL_INTENSITY16, TextureBaseFormat::Intensity},
    {GL_RGB, TextureBaseFormat::Rgb},
    {GL_R3_G3_B2, TextureBaseFormat::Rgb},
    {GL_RGB4, TextureBaseFormat::Rgb},
    {GL_RGB5, TextureBaseFormat::Rgb},
    {GL_RGB8, TextureBaseFormat::Rgb},
    {GL_RGB10, TextureBaseFormat::Rgb},
    {GL_RGB12, TextureBaseFormat::Rgb},
    {GL_RGB16, TextureBaseFormat::Rgb},
    {GL_RGBA, TextureBaseFormat::Rgba},
    {GL_RGBA2, TextureBaseFormat::Rgba},
    {GL_RGBA4, TextureBaseFormat::Rgba},
    {GL_RGB5_A1, TextureBaseFormat::Rgba},
    {GL_RGBA8, TextureBaseFormat::Rgba},
    {GL_RGB10_A2, TextureBaseFormat::Rgba},
    {GL_RGBA12, TextureBaseFormat::Rgba},
    {GL_RGBA16, TextureBaseFormat::Rgba},
    // GL 1.3's generic compressed formats: the GL may store them uncompressed (section 3.8.1), as here.
    {GL_COMPRESSED_ALPHA, TextureBaseFormat::Alpha},
    {GL_COMPRESSED_LUMINANCE, TextureBaseFormat::Luminance},
    {GL_COMPRESSED_LUMINANCE_ALPHA, TextureBaseFormat::LuminanceAlpha},
    {GL_COMPRESSED_INTENSITY, TextureBaseFormat::Intensity},
    {GL_COMPRESSED_RGB, TextureBaseFormat::Rgb},
    {GL_COMPRESSED_RGBA, TextureBaseFormat::Rgba},
};

// Bytes from one row's start to the next: whole groups, rounded up to the alignment (section 3.6.4).
size_t rowStride(int rowLength, int components, int alignment) {
    const size_t bytes = static_cast<size_t>(rowLength) * components;
    const size_t align = alignment > 0 ? static_cast<size_t>(alignment) : 1;
    return (bytes + align - 1) / align * align;
}

} // namespace

const SourceFormat* findSourceFormat(GLenum format) {
    for (const SourceFormat& source : kSourceFormats)
        if (source.format == format) return &source;
    return nullptr;
}

const raster::TextureBaseFormat* findBaseFormat(GLenum internalFormat) {
    for (const InternalFormat& entry : kInternalFormats)
        if (entry.internalFormat == internalFormat) return &entry.base;
    return nullptr;
}

std::vector<uint8_t> unpackToRgba(const uint8_t* pixels, int width, int height, const SourceFormat& format,
                                  const PixelStoreModes& unpack) {
    const int rowLength = unpack.rowLength > 0 ? unpack.rowLength : width;
    const size_t stride = rowStride(rowLength, format.components, unpack.alignment);
    const uint8_t* first =
        pixels + unpack.skipRows * stride + static_cast<size_t>(unpack.skipPixels) * format.components;
    std::vector<uint8_t> rgba(static_cast<size_t>(width) * height * 4);
    for (int row = 0; row < height; ++row) {
        for (int column = 0; column < width; ++column) {
            const uint8_t* group = first + row * stride + static_cast<size_t>(column) * format.components;
            uint8_t* out = &rgba[(static_cast<size_t>(row) * width + column) * 4];
            for (int c = 0; c < 4; ++c) {
                const int source = format.rgbaSource[c];
                out[c] = source >= 0 ? group[source] : (c == 3 ? 255 : 0);
            }
        }
    }
    return rgba;
}

void storeTexels(TextureImage& image, int x, int y, int width, int height, const uint8_t* rgba) {
    for (int row = 0; row < height; ++row)
        for (int column = 0; column < width; ++column) {
            const uint8_t* pixel = rgba + (static_cast<size_t>(row) * width + column) * 4;
            uint8_t* texel = &image.texels[(static_cast<size_t>(y + row) * image.width + x + column) * 4];
            keepBaseFormatChannels<uint8_t>(image.baseFormat, pixel, 255, texel);
        }
}

} // namespace swgl::context
