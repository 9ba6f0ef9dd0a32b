#include "api/pixel_image.h"

#include "api/pixel_formats.h"
#include "raster/fixed_point.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace swgl::api {

namespace {

// One component type (table 3.5): its size and its value as a normalised float (colours, depth) and
// as an integer (indices). Signed values map to [-1, 1] as c / (2^(b-1) - 1), clamped.
struct ComponentType {
    GLenum type;
    int bytes;
    double (*normalized)(const uint8_t*);
    int64_t (*integer)(const uint8_t*);
};

template <class T> T load(const uint8_t* source) {
    T value;
    std::memcpy(&value, source, sizeof value);
    return value;
}

template <class T> double unsignedNormalized(const uint8_t* s) {
    return double(load<T>(s)) / double(T(~T(0)));
}

template <class T> double signedNormalized(const uint8_t* s) {
    constexpr double maximum = double((uint64_t(1) << (8 * sizeof(T) - 1)) - 1);
    return std::max(double(load<T>(s)) / maximum, -1.0);
}

template <class T> int64_t asInteger(const uint8_t* s) {
    return int64_t(load<T>(s));
}

const ComponentType kComponentTypes[] = {
    {GL_UNSIGNED_BYTE, 1, unsignedNormalized<uint8_t>, asInteger<uint8_t>},
    {GL_BYTE, 1, signedNormalized<int8_t>, asInteger<int8_t>},
    {GL_UNSIGNED_SHORT, 2, unsignedNormalized<uint16_t>, asInteger<uint16_t>},
    {GL_SHORT, 2, signedNormalized<int16_t>, asInteger<int16_t>},
    {GL_UNSIGNED_INT, 4, unsignedNormalized<uint32_t>, asInteger<uint32_t>},
    {GL_INT, 4, signedNormalized<int32_t>, asInteger<int32_t>},
    {GL_FLOAT, 4, [](const uint8_t* s) { return double(load<float>(s)); },
     [](const uint8_t* s) { return int64_t(load<float>(s)); }},
};

// Where each pixel's bytes start (section 3.6.4): rows of rowLength groups, padded to the alignment
// unless an element is at least as large as it.
struct UnpackLayout {
    size_t groupBytes, rowBytes, firstByte;
};

UnpackLayout unpackLayout(const context::PixelStoreModes& unpack, int width, size_t elementBytes,
                          size_t elementsPerGroup) {
    const size_t groupsPerRow = unpack.rowLength > 0 ? size_t(unpack.rowLength) : size_t(width);
    const size_t alignment = size_t(std::max(unpack.alignment, 1));
    UnpackLayout layout;
    layout.groupBytes = elementBytes * elementsPerGroup;
    const size_t row = layout.groupBytes * groupsPerRow;
    layout.rowBytes = elementBytes >= alignment ? row : (row + alignment - 1) / alignment * alignment;
    layout.firstByte =
        size_t(unpack.skipRows) * layout.rowBytes + size_t(unpack.skipPixels) * layout.groupBytes;
    return layout;
}

// Copies one element, reversing its bytes under GL_UNPACK_SWAP_BYTES.
void fetchElement(const uint8_t* source, size_t bytes, bool swap, uint8_t* out) {
    std::memcpy(out, source, bytes);
    if (swap) std::reverse(out, out + bytes);
}

void storeColorComponent(Source source, float value, float* rgba) {
    switch (source) {
    case Source::Red:
        rgba[0] = value;
        break;
    case Source::Green:
        rgba[1] = value;
        break;
    case Source::Blue:
        rgba[2] = value;
        break;
    case Source::Alpha:
        rgba[3] = value;
        break;
    case Source::Luminance:
        rgba[0] = rgba[1] = rgba[2] = value;
        break;
    default:
        break;
    }
}

// A packed pixel (table 3.8): every component of the group in one element.
void unpackPackedGroup(const PackedType& packed, const PixelFormat& format, const uint8_t* element,
                       float* rgba) {
    uint32_t value = packed.bytes == 1   ? load<uint8_t>(element)
                     : packed.bytes == 2 ? load<uint16_t>(element)
                                         : load<uint32_t>(element);
    for (int i = 0; i < packed.count; ++i) {
        const uint32_t maximum = (1u << packed.bits[i]) - 1;
        storeColorComponent(format.sources[i], float(double((value >> packed.shifts[i]) & maximum) / maximum),
                            rgba);
    }
}

void unpackGroup(const PixelFormat& format, const ComponentType* type, const PackedType* packed,
                 const uint8_t* group, bool swap, UnpackedImage& image, size_t pixel) {
    uint8_t element[4];
    if (packed) {
        fetchElement(group, size_t(packed->bytes), swap, element);
        return unpackPackedGroup(*packed, format, element, &image.values[pixel * 4]);
    }
    for (int i = 0; i < format.count; ++i) {
        fetchElement(group + size_t(i) * size_t(type->bytes), size_t(type->bytes), swap, element);
        if (image.kind == PixelKind::Color)
            storeColorComponent(format.sources[i], float(type->normalized(element)),
                                &image.values[pixel * 4]);
        else if (image.kind == PixelKind::Depth)
            image.values[pixel] = float(type->normalized(element));
        else
            image.indices[pixel] = type->integer(element);
    }
}

void allocate(UnpackedImage& image) {
    const size_t pixels = size_t(image.width) * size_t(image.height);
    if (image.kind == PixelKind::Color) {
        image.values.assign(pixels * 4, 0.0f);
        for (size_t p = 0; p < pixels; ++p)
            image.values[p * 4 + 3] = 1.0f;
    } else if (image.kind == PixelKind::Depth) {
        image.values.assign(pixels, 0.0f);
    } else {
        image.indices.assign(pixels, 0);
    }
}

const PixelFormat kColorIndexFormat = {GL_COLOR_INDEX, 1, {Source::Stencil}};

const PixelFormat* findFormat(GLenum format) {
    return format == GL_COLOR_INDEX ? &kColorIndexFormat : findByName(kFormats, format, &PixelFormat::format);
}

} // namespace

PixelKind kindOfFormat(GLenum format) {
    if (format == GL_DEPTH_COMPONENT) return PixelKind::Depth;
    if (format == GL_STENCIL_INDEX) return PixelKind::Stencil;
    if (format == GL_COLOR_INDEX) return PixelKind::ColorIndex;
    return PixelKind::Color;
}

// Measured on Mesa 22: an unknown format or type and GL_BITMAP with a non-index format are
// GL_INVALID_ENUM; GL_BITMAP with an index format is accepted (one bit per index); a packed type whose
// component count differs from the format's is GL_INVALID_OPERATION; GL_COLOR_INDEX with a component type is
// accepted.
GLenum validateDrawFormat(GLenum format, GLenum type) {
    const PixelFormat* pixelFormat = findFormat(format);
    const PackedType* packed = findByName(kPackedTypes, type, &PackedType::type);
    const bool knownType =
        packed || findByName(kComponentTypes, type, &ComponentType::type) || type == GL_BITMAP;
    if (!pixelFormat || !knownType) return GL_INVALID_ENUM;
    const PixelKind kind = kindOfFormat(format);
    if (type == GL_BITMAP)
        return kind == PixelKind::Color || kind == PixelKind::Depth ? GL_INVALID_ENUM : GL_NO_ERROR;
    if (packed && (kind != PixelKind::Color || packed->count != pixelFormat->count))
        return GL_INVALID_OPERATION;
    return GL_NO_ERROR;
}

UnpackedImage unpackImage(const void* pixels, int width, int height, GLenum format, GLenum type,
                          const context::PixelStoreModes& unpack) {
    UnpackedImage image;
    image.kind = kindOfFormat(format);
    image.width = width;
    image.height = height;
    allocate(image);
    const PixelFormat& pixelFormat = *findFormat(format);
    const PackedType* packed = findByName(kPackedTypes, type, &PackedType::type);
    const ComponentType* componentType = findByName(kComponentTypes, type, &ComponentType::type);
    if (pixels && type == GL_BITMAP) {
        const std::vector<uint8_t> bits =
            unpackBitmap(static_cast<const GLubyte*>(pixels), width, height, unpack);
        image.indices.assign(bits.begin(), bits.end());
        return image;
    }
    if (!pixels || (!packed && !componentType)) return image;
    const UnpackLayout layout =
        packed ? unpackLayout(unpack, width, size_t(packed->bytes), 1)
               : unpackLayout(unpack, width, size_t(componentType->bytes), size_t(pixelFormat.count));
    const auto* bytes = static_cast<const uint8_t*>(pixels);
    for (int row = 0; row < height; ++row) {
        const uint8_t* rowStart = bytes + layout.firstByte + size_t(row) * layout.rowBytes;
        for (int column = 0; column < width; ++column)
            unpackGroup(pixelFormat, componentType, packed, rowStart + size_t(column) * layout.groupBytes,
                        unpack.swapBytes, image, size_t(row) * size_t(width) + size_t(column));
    }
    return image;
}

namespace {

// Section 3.7: a bitmap row is rowLength (or width) bits, padded to the alignment in bytes; skipPixels
// skips bits, skipRows whole rows. Packing (section 4.3.2) lays bitmaps out the same way.
size_t bitmapRowBytes(int width, const context::PixelStoreModes& modes) {
    const size_t bitsPerRow = modes.rowLength > 0 ? size_t(modes.rowLength) : size_t(width);
    const size_t alignment = size_t(std::max(modes.alignment, 1));
    return ((bitsPerRow + 7) / 8 + alignment - 1) / alignment * alignment;
}

} // namespace

std::vector<uint8_t> unpackBitmap(const GLubyte* bitmap, int width, int height,
                                  const context::PixelStoreModes& unpack) {
    std::vector<uint8_t> coverage(size_t(width) * size_t(height), 0);
    if (!bitmap) return coverage;
    const size_t rowBytes = bitmapRowBytes(width, unpack);
    for (int row = 0; row < height; ++row) {
        const GLubyte* rowStart = bitmap + (size_t(unpack.skipRows) + size_t(row)) * rowBytes;
        for (int column = 0; column < width; ++column) {
            const size_t bit = size_t(unpack.skipPixels) + size_t(column);
            const int shift = unpack.lsbFirst ? int(bit % 8) : 7 - int(bit % 8);
            coverage[size_t(row) * size_t(width) + size_t(column)] = (rowStart[bit / 8] >> shift) & 1;
        }
    }
    return coverage;
}

void packBitmap(const std::vector<uint8_t>& coverage, int width, int height,
                const context::PixelStoreModes& pack, GLubyte* bitmap) {
    if (width <= 0) return;
    const size_t rowBytes = bitmapRowBytes(width, pack);
    const size_t firstBit = size_t(std::max(pack.skipPixels, 0));
    const size_t firstByte = firstBit / 8, endByte = (firstBit + size_t(width) + 7) / 8;
    for (int row = 0; row < height; ++row) {
        GLubyte* rowStart = bitmap + (size_t(pack.skipRows) + size_t(row)) * rowBytes;
        std::fill(rowStart + firstByte, rowStart + endByte, GLubyte(0));
        for (int column = 0; column < width; ++column) {
            if (!coverage[size_t(row) * size_t(width) + size_t(column)]) continue;
            const size_t bit = firstBit + size_t(column);
            const int shift = pack.lsbFirst ? int(bit % 8) : 7 - int(bit % 8);
            rowStart[bit / 8] |= GLubyte(1u << shift);
        }
    }
}

namespace {

float scaleAndBias(float value, float scale, float bias) {
    const float result = value * scale + bias;
    return result > 0.0f ? std::min(result, 1.0f) : 0.0f; // NaN -> 0
}

} // namespace

// Mesa 22 applies the scale and bias twice to glDrawPixels and glCopyPixels data: once when it loads
// the image into an 8-bit texture and again in the fragment shader that draws it (measured: red bias
// 0.25 on 0 gives 128; green scale 0.5, bias 0.1 on 100 gives 64, the value the 8-bit intermediate
// 76 leads to). Reproduced, since swgl must give Mesa's pixels; an identity transfer is unaffected.
std::vector<float> transferColors(const std::vector<float>& rgba,
                                  const context::PixelTransferState& transfer) {
    std::vector<float> out(rgba.size());
    for (size_t i = 0; i < rgba.size(); ++i) {
        const float scale = transfer.colorScale[i % 4], bias = transfer.colorBias[i % 4];
        const float once = scaleAndBias(rgba[i], scale, bias);
        const bool identity = scale == 1.0f && bias == 0.0f;
        out[i] = identity ? once : scaleAndBias(raster::floatToUnorm8(once) / 255.0f, scale, bias);
    }
    return out;
}

std::vector<float> loadedTexels(const std::vector<float>& rgba, const context::PixelTransferState& transfer) {
    std::vector<float> out(rgba.size());
    for (size_t i = 0; i < rgba.size(); ++i)
        out[i] = scaleAndBias(rgba[i], transfer.colorScale[i % 4], transfer.colorBias[i % 4]);
    return out;
}

// Applied twice as well (measured: depth scale 0.5, bias 0.1 on 0.5 gives 0.275).
std::vector<uint32_t> transferDepths(const std::vector<float>& depths,
                                     const context::PixelTransferState& transfer) {
    std::vector<uint32_t> out(depths.size());
    for (size_t i = 0; i < depths.size(); ++i)
        out[i] = raster::depthToUnorm24(
            scaleAndBias(scaleAndBias(depths[i], transfer.depthScale, transfer.depthBias),
                         transfer.depthScale, transfer.depthBias));
    return out;
}

int64_t shiftedIndex(int64_t index, const context::PixelTransferState& transfer) {
    const int shift = std::clamp(transfer.indexShift, -31, 31);
    const int64_t shifted = shift >= 0 ? index * (int64_t(1) << shift) : index >> -shift;
    return shifted + transfer.indexOffset;
}

// The stencil buffer keeps the low 8 bits of the shifted index. Mesa 22's glDrawPixels does not apply
// GL_MAP_STENCIL (measured: S_TO_S {4, 10, 20, 44} leaves indices 0..3 as they are), nor does this.
std::vector<uint8_t> transferStencil(const std::vector<int64_t>& indices,
                                     const context::PixelTransferState& transfer) {
    std::vector<uint8_t> out(indices.size());
    for (size_t i = 0; i < indices.size(); ++i)
        out[i] = uint8_t(shiftedIndex(indices[i], transfer) & 0xFF);
    return out;
}

} // namespace swgl::api
