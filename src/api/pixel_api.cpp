// glPixelStorei, glPixelStoref and glReadPixels (GL 1.5 sections 3.6.1, 4.3.2). Both are client-side
// or return data, so neither is compiled into display lists (GL 1.5 section 5.4).
//
// glReadPixels converts as Mesa 22's llvmpipe does (measured on libOSMesa.so.8 over every colour byte
// and 4001 depth values): a colour byte c is c * (1.0f / 255) as GL_FLOAT and c / 255 scaled and
// rounded for the integer types; 24-bit depth d is float(d / 0xFFFFFF) as GL_FLOAT and converts from
// that float per type (see kTypes); stencil values are copied, masked to 7 bits for GL_BYTE.

#include "api/pixel_formats.h"
#include "api/pixel_map.h"
#include "context/draw_buffers.h"
#include "context/submit.h"
#include "context/texture_binding.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

using namespace swgl::context;
using namespace swgl::api;

namespace {

// ---------------------------------------------------------------- glPixelStore (table 3.1)

enum class StoreKind { Boolean, Count, Alignment };

struct StoreParam {
    GLenum pname;
    bool pack;
    StoreKind kind;
    void (*store)(PixelStoreModes&, GLint);
};

constexpr StoreKind kBool = StoreKind::Boolean, kCount = StoreKind::Count, kAlign = StoreKind::Alignment;

const StoreParam kStoreParams[] = {
    {GL_PACK_SWAP_BYTES, true, kBool, [](PixelStoreModes& m, GLint v) { m.swapBytes = v != 0; }},
    {GL_PACK_LSB_FIRST, true, kBool, [](PixelStoreModes& m, GLint v) { m.lsbFirst = v != 0; }},
    {GL_PACK_ROW_LENGTH, true, kCount, [](PixelStoreModes& m, GLint v) { m.rowLength = v; }},
    {GL_PACK_SKIP_ROWS, true, kCount, [](PixelStoreModes& m, GLint v) { m.skipRows = v; }},
    {GL_PACK_SKIP_PIXELS, true, kCount, [](PixelStoreModes& m, GLint v) { m.skipPixels = v; }},
    {GL_PACK_ALIGNMENT, true, kAlign, [](PixelStoreModes& m, GLint v) { m.alignment = v; }},
    {GL_PACK_IMAGE_HEIGHT, true, kCount, [](PixelStoreModes& m, GLint v) { m.imageHeight = v; }},
    {GL_PACK_SKIP_IMAGES, true, kCount, [](PixelStoreModes& m, GLint v) { m.skipImages = v; }},
    {GL_UNPACK_SWAP_BYTES, false, kBool, [](PixelStoreModes& m, GLint v) { m.swapBytes = v != 0; }},
    {GL_UNPACK_LSB_FIRST, false, kBool, [](PixelStoreModes& m, GLint v) { m.lsbFirst = v != 0; }},
    {GL_UNPACK_ROW_LENGTH, false, kCount, [](PixelStoreModes& m, GLint v) { m.rowLength = v; }},
    {GL_UNPACK_SKIP_ROWS, false, kCount, [](PixelStoreModes& m, GLint v) { m.skipRows = v; }},
    {GL_UNPACK_SKIP_PIXELS, false, kCount, [](PixelStoreModes& m, GLint v) { m.skipPixels = v; }},
    {GL_UNPACK_ALIGNMENT, false, kAlign, [](PixelStoreModes& m, GLint v) { m.alignment = v; }},
    {GL_UNPACK_IMAGE_HEIGHT, false, kCount, [](PixelStoreModes& m, GLint v) { m.imageHeight = v; }},
    {GL_UNPACK_SKIP_IMAGES, false, kCount, [](PixelStoreModes& m, GLint v) { m.skipImages = v; }},
};

bool isLegalStoreValue(StoreKind kind, GLint value) {
    switch (kind) {
    case StoreKind::Alignment:
        return value == 1 || value == 2 || value == 4 || value == 8;
    case StoreKind::Count:
        return value >= 0;
    default:
        return true;
    }
}

void setPixelStore(GLenum pname, GLint value) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        const StoreParam* param = nullptr;
        for (const StoreParam& candidate : kStoreParams)
            if (candidate.pname == pname) param = &candidate;
        if (!param) return setError(ctx, GL_INVALID_ENUM);
        if (!isLegalStoreValue(param->kind, value)) return setError(ctx, GL_INVALID_VALUE);
        param->store(param->pack ? ctx.pixelStore.pack : ctx.pixelStore.unpack, value);
    });
}

// ---------------------------------------------------------------- glReadPixels formats and types

// A colour component on its way out: `asFloat` is what GL_FLOAT returns, `exact` feeds the integer types.
// Mapped colours (GL_MAP_COLOR) are floats already: Mesa converts them to integers from the float
// product, rounded half to even (measured: map value 0.3 reads as byte 76, 0.9 as 230).
struct Component {
    float asFloat;
    double exact;
    bool mapped = false;
};

// The component scaled to [0, maximum] and rounded, as an integer type stores it.
double scaledComponent(Component c, double maximum) {
    if (c.mapped) return std::nearbyint(c.asFloat * float(maximum));
    return double(std::llround(c.exact * maximum));
}

float depthAsFloat(uint32_t depth24) {
    return static_cast<float>(depth24 / double(0xFFFFFF));
}

// Mesa's signed depth conversions go through the unsigned value: (unsigned - 1) / 2, C division.
int32_t halfBelow(int64_t unsignedValue) {
    return static_cast<int32_t>((unsignedValue - 1) / 2);
}

template <class T> void put(uint8_t* destination, T value) {
    std::memcpy(destination, &value, sizeof value);
}

struct PixelType {
    GLenum type;
    int bytes;
    void (*color)(uint8_t*, Component);
    void (*depth)(uint8_t*, uint32_t depth24);
    void (*stencil)(uint8_t*, uint32_t);
};

const PixelType kTypes[] = {
    {GL_UNSIGNED_BYTE, 1, [](uint8_t* d, Component c) { put<uint8_t>(d, uint8_t(scaledComponent(c, 255))); },
     [](uint8_t* d, uint32_t z) { put<uint8_t>(d, uint8_t(depthAsFloat(z) * 255.0f)); },
     [](uint8_t* d, uint32_t s) { put<uint8_t>(d, uint8_t(s)); }},
    {GL_BYTE, 1, [](uint8_t* d, Component c) { put<int8_t>(d, int8_t(scaledComponent(c, 127))); },
     [](uint8_t* d, uint32_t z) { put<int8_t>(d, int8_t(halfBelow(int64_t(depthAsFloat(z) * 255.0f)))); },
     [](uint8_t* d, uint32_t s) { put<int8_t>(d, int8_t(s & 0x7F)); }},
    {GL_UNSIGNED_SHORT, 2,
     [](uint8_t* d, Component c) { put<uint16_t>(d, uint16_t(scaledComponent(c, 65535))); },
     [](uint8_t* d, uint32_t z) { put<uint16_t>(d, uint16_t(std::nearbyint(depthAsFloat(z) * 65535.0f))); },
     [](uint8_t* d, uint32_t s) { put<uint16_t>(d, uint16_t(s)); }},
    {GL_SHORT, 2, [](uint8_t* d, Component c) { put<int16_t>(d, int16_t(scaledComponent(c, 32767))); },
     [](uint8_t* d, uint32_t z) { put<int16_t>(d, int16_t(halfBelow(int64_t(depthAsFloat(z) * 65535.0f)))); },
     [](uint8_t* d, uint32_t s) { put<int16_t>(d, int16_t(s)); }},
    {GL_UNSIGNED_INT, 4,
     [](uint8_t* d, Component c) { put<uint32_t>(d, uint32_t(scaledComponent(c, 4294967295.0))); },
     [](uint8_t* d, uint32_t z) { put<uint32_t>(d, (z << 8) | (z >> 16)); }, // 24 bits replicated to 32
     [](uint8_t* d, uint32_t s) { put<uint32_t>(d, s); }},
    {GL_INT, 4, [](uint8_t* d, Component c) { put<int32_t>(d, int32_t(scaledComponent(c, 2147483647.0))); },
     [](uint8_t* d, uint32_t z) { put<int32_t>(d, int32_t(double(depthAsFloat(z)) * 2147483647.0)); },
     [](uint8_t* d, uint32_t s) { put<int32_t>(d, int32_t(s)); }},
    {GL_FLOAT, 4, [](uint8_t* d, Component c) { put<float>(d, c.asFloat); },
     [](uint8_t* d, uint32_t z) { put<float>(d, depthAsFloat(z)); },
     [](uint8_t* d, uint32_t s) { put<float>(d, float(int32_t(s))); }},
};

// ---------------------------------------------------------------- glReadPixels

struct ReadRequest {
    const PixelFormat* format;
    const PixelType* type; // one of these two is set
    const PackedType* packed;
    const PixelMaps* colorMaps;   // GL_MAP_COLOR on: the RGBA to RGBA lookup (section 3.6.5)
    const PixelMaps* stencilMaps; // GL_MAP_STENCIL on: the stencil index lookup
    bool luminanceIsRed;          // glGetTexImage: L = R (section 6.1.4), not R + G + B
};

// One framebuffer pixel's colour on its way out.
struct PixelColor {
    Component rgba[4];
};

PixelColor pixelColor(const uint8_t* bytes, const PixelMaps* colorMaps) {
    PixelColor color;
    if (!colorMaps) {
        for (int c = 0; c < 4; ++c)
            color.rgba[c] = {bytes[c] * (1.0f / 255.0f), bytes[c] / 255.0};
        return color;
    }
    float mapped[4];
    for (int c = 0; c < 4; ++c)
        mapped[c] = bytes[c] / 255.0f;
    mapColorForReadOrTexture(*colorMaps, mapped);
    for (int c = 0; c < 4; ++c)
        color.rgba[c] = {mapped[c], double(mapped[c]), true};
    return color;
}

Component colorComponent(const PixelColor& color, Source source, bool luminanceIsRed) {
    switch (source) {
    case Source::Red:
        return color.rgba[0];
    case Source::Green:
        return color.rgba[1];
    case Source::Blue:
        return color.rgba[2];
    case Source::Alpha:
        return color.rgba[3];
    default:
        break;
    }
    if (luminanceIsRed) return color.rgba[0];
    // GL 1.5 section 4.3.2: luminance is R + G + B, clamped to [0, 1].
    const float sum = std::min(1.0f, color.rgba[0].asFloat + color.rgba[1].asFloat + color.rgba[2].asFloat);
    return {sum, sum, color.rgba[0].mapped};
}

void swapElementBytes(uint8_t* element, int bytes) {
    std::reverse(element, element + bytes);
}

void writePackedPixel(const ReadRequest& request, const PixelColor& color, uint8_t* destination) {
    const PackedType& packed = *request.packed;
    uint32_t value = 0;
    for (int i = 0; i < packed.count; ++i) {
        const double maximum = double((1u << packed.bits[i]) - 1);
        const auto component = uint32_t(scaledComponent(
            colorComponent(color, request.format->sources[i], request.luminanceIsRed), maximum));
        value |= component << packed.shifts[i];
    }
    if (packed.bytes == 1)
        put<uint8_t>(destination, uint8_t(value));
    else if (packed.bytes == 2)
        put<uint16_t>(destination, uint16_t(value));
    else
        put<uint32_t>(destination, value);
}

uint32_t stencilValue(const ReadRequest& request, uint8_t stored) {
    return request.stencilMaps ? uint32_t(mapStencilIndex(*request.stencilMaps, stored)) : stored;
}

// A pixel of colour formats only (packed or not), from RGBA8.
void writeColorPixel(const ReadRequest& request, const uint8_t* rgba, uint8_t* destination, bool swapBytes) {
    const PixelColor color = pixelColor(rgba, request.colorMaps);
    if (request.packed) {
        writePackedPixel(request, color, destination);
        if (swapBytes) swapElementBytes(destination, request.packed->bytes);
        return;
    }
    for (int i = 0; i < request.format->count; ++i) {
        uint8_t* element = destination + i * request.type->bytes;
        request.type->color(element,
                            colorComponent(color, request.format->sources[i], request.luminanceIsRed));
        if (swapBytes) swapElementBytes(element, request.type->bytes);
    }
}

void writePixel(const ReadRequest& request, const Framebuffer& fb, ColorBuffer source, int x, int y,
                uint8_t* destination, bool swapBytes) {
    uint8_t rgba[4];
    std::memcpy(rgba, fb.colorRow(source, y) + 4 * x, 4);
    if (fb.alphaBits() == 0) rgba[3] = 255; // an RGB surface stores no alpha: it reads as 1
    if (request.packed) return writeColorPixel(request, rgba, destination, swapBytes);
    const PixelColor color = pixelColor(rgba, request.colorMaps);
    const PixelType& type = *request.type;
    for (int i = 0; i < request.format->count; ++i) {
        uint8_t* element = destination + i * type.bytes;
        const Source source = request.format->sources[i];
        if (source == Source::Depth)
            type.depth(element, fb.depthRow(y)[x] & 0xFFFFFFu);
        else if (source == Source::Stencil)
            type.stencil(element, stencilValue(request, fb.stencilRow(y)[x]));
        else
            type.color(element, colorComponent(color, source, request.luminanceIsRed));
        if (swapBytes) swapElementBytes(element, type.bytes);
    }
}

// Where pixel (i, j) of the rectangle goes in the user's memory (GL 1.5 section 4.3.2, which packs
// with the layout of unpacking, section 3.6.4).
struct PackLayout {
    size_t pixelBytes, rowBytes, firstByte;
};

PackLayout packLayout(const PixelStoreModes& modes, const ReadRequest& request, int width) {
    const size_t elementBytes = request.packed ? request.packed->bytes : request.type->bytes;
    const size_t elementsPerGroup = request.packed ? 1 : request.format->count;
    const size_t groupsPerRow = modes.rowLength > 0 ? modes.rowLength : width;
    const size_t alignment = modes.alignment;
    PackLayout layout;
    layout.pixelBytes = elementBytes * elementsPerGroup;
    const size_t packedRow = layout.pixelBytes * groupsPerRow;
    layout.rowBytes =
        elementBytes >= alignment ? packedRow : (packedRow + alignment - 1) / alignment * alignment;
    layout.firstByte = modes.skipRows * layout.rowBytes + modes.skipPixels * layout.pixelBytes;
    return layout;
}

// Pixels outside the framebuffer are not written: the user's memory there keeps what it held.
void readRectangle(Context& ctx, const ReadRequest& request, int x, int y, int width, int height,
                   uint8_t* pixels) {
    const Framebuffer& fb = *ctx.drawSurface;
    const ColorBuffer source = readColorBuffer(ctx);
    const PixelStoreModes& modes = ctx.pixelStore.pack;
    const PackLayout layout = packLayout(modes, request, width);
    for (int j = 0; j < height; ++j) {
        const int fbY = y + j;
        if (fbY < 0 || fbY >= fb.height()) continue;
        uint8_t* row = pixels + layout.firstByte + j * layout.rowBytes;
        for (int i = 0; i < width; ++i) {
            const int fbX = x + i;
            if (fbX < 0 || fbX >= fb.width()) continue;
            writePixel(request, fb, source, fbX, fbY, row + i * layout.pixelBytes, modes.swapBytes);
        }
    }
}

// GL 1.5 table 6.1: glGetTexImage returns luminance and intensity as red, the other components
// 0 (alpha 1) unless the base format has them; the stored texel has them expanded (texture_objects.h).
std::array<uint8_t, 4> returnedTexel(swgl::raster::TextureBaseFormat base, const uint8_t* stored) {
    using swgl::raster::TextureBaseFormat;
    switch (base) {
    case TextureBaseFormat::Luminance:
    case TextureBaseFormat::Intensity:
        return {stored[0], 0, 0, 255};
    case TextureBaseFormat::LuminanceAlpha:
        return {stored[0], 0, 0, stored[3]};
    default:
        return {stored[0], stored[1], stored[2], stored[3]};
    }
}

// glGetTexImage: the RGBA8 texels of a texture image, packed as glReadPixels packs colours.
void packTexels(const PixelStoreModes& modes, const ReadRequest& request, const TextureImage& image,
                uint8_t* pixels) {
    const PackLayout layout = packLayout(modes, request, image.width);
    for (int j = 0; j < image.height; ++j) {
        uint8_t* row = pixels + layout.firstByte + j * layout.rowBytes;
        for (int i = 0; i < image.width; ++i) {
            const uint8_t* stored = &image.texels[(size_t(j) * size_t(image.width) + size_t(i)) * 4];
            const std::array<uint8_t, 4> texel = returnedTexel(image.baseFormat, stored);
            writeColorPixel(request, texel.data(), row + i * layout.pixelBytes, modes.swapBytes);
        }
    }
}

// Checks in the order Mesa 22 reports them (measured): sizes, format, type, then combinations.
GLenum validateRead(const Context& ctx, GLsizei width, GLsizei height, GLenum format, GLenum type,
                    ReadRequest& request) {
    if (width < 0 || height < 0) return GL_INVALID_VALUE;
    request.type = findByName(kTypes, type, &PixelType::type);
    request.packed = findByName(kPackedTypes, type, &PackedType::type);
    request.format = findByName(kFormats, format, &PixelFormat::format);
    const bool knownType = request.type || request.packed || type == GL_BITMAP;
    if (!request.format && format != GL_COLOR_INDEX) return GL_INVALID_ENUM;
    if (!knownType) return GL_INVALID_ENUM;
    if (type == GL_BITMAP)
        return format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX ? GL_INVALID_OPERATION
                                                                      : GL_INVALID_ENUM;
    if (format == GL_COLOR_INDEX) return GL_INVALID_OPERATION; // an RGBA-mode framebuffer has no indices
    if (request.packed && request.packed->count != request.format->count) return GL_INVALID_OPERATION;
    const Framebuffer* fb = ctx.drawSurface;
    const Source first = request.format->sources[0];
    if (request.packed && (first == Source::Depth || first == Source::Stencil)) return GL_INVALID_OPERATION;
    if (first == Source::Depth && (!fb || fb->depthBits() == 0)) return GL_INVALID_OPERATION;
    if (first == Source::Stencil && (!fb || fb->stencilBits() == 0)) return GL_INVALID_OPERATION;
    return GL_NO_ERROR;
}

} // namespace

extern "C" {

void glPixelStorei(GLenum pname, GLint param) {
    setPixelStore(pname, param);
}

// Rounded to the nearest integer first, booleans included, as Mesa does (measured: 2.6 is alignment
// 3, an error; 0.4 is false).
void glPixelStoref(GLenum pname, GLfloat param) {
    setPixelStore(pname, std::isnan(param) ? 0 : static_cast<GLint>(std::lround(param)));
}

void glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                  GLvoid* pixels) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        ReadRequest request{};
        if (GLenum error = validateRead(ctx, width, height, format, type, request); error != GL_NO_ERROR)
            return setError(ctx, error);
        if (!pixels || !ctx.drawSurface) return;
        if (ctx.pixelTransfer.mapColor) request.colorMaps = &ctx.pixelTransfer.maps;
        if (ctx.pixelTransfer.mapStencil) request.stencilMaps = &ctx.pixelTransfer.maps;
        readRectangle(ctx, request, x, y, width, height, static_cast<uint8_t*>(pixels));
    });
}

// GL 1.5 section 6.1.4: the image at `level` of the bound 2D texture, packed with the pack modes;
// colour formats only (a colour texture has no depth or stencil: GL_INVALID_OPERATION). Not compiled.
void glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLvoid* pixels) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return setError(ctx, GL_INVALID_ENUM);
        if (level < 0 || level >= kMaxTextureLevels) return setError(ctx, GL_INVALID_VALUE);
        ReadRequest request{};
        if (GLenum error = validateRead(ctx, 0, 0, format, type, request); error != GL_NO_ERROR)
            return setError(ctx, error);
        const Source first = request.format->sources[0];
        if (first == Source::Depth || first == Source::Stencil) return setError(ctx, GL_INVALID_OPERATION);
        const TextureObject* texture = findBoundTexture(ctx, target);
        if (!pixels || !texture || !texture->levels[level].defined()) return;
        request.luminanceIsRed = true;
        if (ctx.pixelTransfer.mapColor) request.colorMaps = &ctx.pixelTransfer.maps;
        packTexels(ctx.pixelStore.pack, request, texture->levels[level], static_cast<uint8_t*>(pixels));
    });
}

} // extern "C"
