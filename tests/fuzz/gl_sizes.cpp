#include "gl_sizes.h"

#include "fuzz_session.h"

#include <algorithm>
#include <cstdint>

namespace swgl::fuzz {

namespace {

struct NameCount {
    GLenum name;
    int count;
};

template <size_t N> int findCount(const NameCount (&rows)[N], GLenum name, int otherwise) {
    for (const NameCount& row : rows)
        if (row.name == name) return row.count;
    return otherwise;
}

// Components per group of a client pixel format (GL 1.5 table 3.6).
constexpr NameCount kFormatComponents[] = {
    {GL_RGBA, 4},
    {GL_BGRA, 4},
    {GL_RGB, 3},
    {GL_BGR, 3},
    {GL_RED, 1},
    {GL_GREEN, 1},
    {GL_BLUE, 1},
    {GL_ALPHA, 1},
    {GL_LUMINANCE, 1},
    {GL_LUMINANCE_ALPHA, 2},
    {GL_DEPTH_COMPONENT, 1},
    {GL_COLOR_INDEX, 1},
    {GL_STENCIL_INDEX, 1},
    {GL_ABGR_EXT, 4},
};

// Bytes per component of the unpacked types (GL 1.5 table 3.5).
constexpr NameCount kComponentBytes[] = {
    {GL_UNSIGNED_BYTE, 1}, {GL_BYTE, 1}, {GL_UNSIGNED_SHORT, 2}, {GL_SHORT, 2},
    {GL_UNSIGNED_INT, 4},  {GL_INT, 4},  {GL_FLOAT, 4},
};

// The packed types (GL 1.5 table 3.8): bytes of the element, and how many components it holds.
struct PackedType {
    GLenum type;
    int bytes, components;
};
constexpr PackedType kPackedTypes[] = {
    {GL_UNSIGNED_BYTE_3_3_2, 1, 3},     {GL_UNSIGNED_BYTE_2_3_3_REV, 1, 3},
    {GL_UNSIGNED_SHORT_5_6_5, 2, 3},    {GL_UNSIGNED_SHORT_5_6_5_REV, 2, 3},
    {GL_UNSIGNED_SHORT_4_4_4_4, 2, 4},  {GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, 4},
    {GL_UNSIGNED_SHORT_5_5_5_1, 2, 4},  {GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, 4},
    {GL_UNSIGNED_INT_8_8_8_8, 4, 4},    {GL_UNSIGNED_INT_8_8_8_8_REV, 4, 4},
    {GL_UNSIGNED_INT_10_10_10_2, 4, 4}, {GL_UNSIGNED_INT_2_10_10_10_REV, 4, 4},
};

const PackedType* findPacked(GLenum type) {
    for (const PackedType& packed : kPackedTypes)
        if (packed.type == type) return &packed;
    return nullptr;
}

int64_t ceilDivide(int64_t value, int64_t divisor) {
    return (value + divisor - 1) / divisor;
}

// GL_BITMAP: one bit per group, rows padded to the alignment (GL 1.5 section 3.6.4, "Unpacking").
size_t bitmapBytes(const PixelStoreModes& modes, int64_t rowLength, int width, int height) {
    const int64_t rowBytes = modes.alignment * ceilDivide(rowLength, 8 * int64_t(modes.alignment));
    const int64_t lastRowBytes = (modes.skipPixels + int64_t(width) - 1) / 8 + 1;
    return size_t((modes.skipRows + int64_t(height) - 1) * rowBytes + lastRowBytes);
}

} // namespace

bool queryPixelStore(bool pack, PixelStoreModes& modes) {
    glGetIntegerv(pack ? GL_PACK_ROW_LENGTH : GL_UNPACK_ROW_LENGTH, &modes.rowLength);
    glGetIntegerv(pack ? GL_PACK_SKIP_ROWS : GL_UNPACK_SKIP_ROWS, &modes.skipRows);
    glGetIntegerv(pack ? GL_PACK_SKIP_PIXELS : GL_UNPACK_SKIP_PIXELS, &modes.skipPixels);
    glGetIntegerv(pack ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT, &modes.alignment);
    const bool ok = queriesAnswer();
    if (modes.alignment < 1) modes.alignment = 1; // never accepted by GL; keeps the arithmetic sane
    return ok;
}

size_t imageBytes(const PixelStoreModes& modes, int width, int height, GLenum format, GLenum type) {
    const int components = findCount(kFormatComponents, format, 0);
    if (width <= 0 || height <= 0 || components == 0) return 0;
    const int64_t rowLength = modes.rowLength > 0 ? modes.rowLength : width;
    if (type == GL_BITMAP) {
        const bool indexFormat = format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX;
        return indexFormat ? bitmapBytes(modes, rowLength, width, height) : 0;
    }
    int64_t elementBytes = findCount(kComponentBytes, type, 0), elementsPerGroup = components;
    if (const PackedType* packed = findPacked(type)) {
        if (packed->components != components) return 0; // GL_INVALID_OPERATION
        elementBytes = packed->bytes;
        elementsPerGroup = 1;
    }
    if (elementBytes == 0) return 0;
    const int64_t alignment = modes.alignment;
    const int64_t rowElements =
        elementBytes >= alignment
            ? elementsPerGroup * rowLength
            : alignment / elementBytes * ceilDivide(elementBytes * elementsPerGroup * rowLength, alignment);
    const int64_t rowBytes = rowElements * elementBytes, groupBytes = elementsPerGroup * elementBytes;
    const int64_t start = modes.skipPixels * groupBytes + modes.skipRows * rowBytes;
    return size_t(start + (height - 1) * rowBytes + width * groupBytes);
}

size_t arrayTypeBytes(GLenum type) {
    return size_t(findCount(kComponentBytes, type, type == GL_DOUBLE ? 8 : 0));
}

int getValueCount(GLenum pname) {
    // Every pname not listed has one value.
    static constexpr NameCount kCounts[] = {
        {GL_CURRENT_COLOR, 4},
        {GL_CURRENT_SECONDARY_COLOR, 4},
        {GL_CURRENT_NORMAL, 3},
        {GL_CURRENT_TEXTURE_COORDS, 4},
        {GL_CURRENT_RASTER_POSITION, 4},
        {GL_CURRENT_RASTER_COLOR, 4},
        {GL_CURRENT_RASTER_TEXTURE_COORDS, 4},
        {GL_CURRENT_RASTER_SECONDARY_COLOR, 4},
        {GL_MODELVIEW_MATRIX, 16},
        {GL_PROJECTION_MATRIX, 16},
        {GL_TEXTURE_MATRIX, 16},
        {GL_COLOR_MATRIX, 16},
        {GL_TRANSPOSE_MODELVIEW_MATRIX, 16},
        {GL_TRANSPOSE_PROJECTION_MATRIX, 16},
        {GL_TRANSPOSE_TEXTURE_MATRIX, 16},
        {GL_TRANSPOSE_COLOR_MATRIX, 16},
        {GL_VIEWPORT, 4},
        {GL_DEPTH_RANGE, 2},
        {GL_SCISSOR_BOX, 4},
        {GL_COLOR_CLEAR_VALUE, 4},
        {GL_ACCUM_CLEAR_VALUE, 4},
        {GL_COLOR_WRITEMASK, 4},
        {GL_FOG_COLOR, 4},
        {GL_LIGHT_MODEL_AMBIENT, 4},
        {GL_BLEND_COLOR, 4},
        {GL_POLYGON_MODE, 2},
        {GL_MAX_VIEWPORT_DIMS, 2},
        {GL_POINT_SIZE_RANGE, 2},
        {GL_LINE_WIDTH_RANGE, 2},
        {GL_ALIASED_POINT_SIZE_RANGE, 2},
        {GL_ALIASED_LINE_WIDTH_RANGE, 2},
        {GL_MAP1_GRID_DOMAIN, 2},
        {GL_MAP2_GRID_DOMAIN, 4},
        {GL_MAP2_GRID_SEGMENTS, 2},
        {GL_POINT_DISTANCE_ATTENUATION, 3},
    };
    if (pname == GL_COMPRESSED_TEXTURE_FORMATS) {
        GLint formats = 0;
        glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &formats);
        return std::max(formats, 0);
    }
    return findCount(kCounts, pname, 1);
}

int lightValueCount(GLenum pname) {
    static constexpr NameCount kCounts[] = {
        {GL_AMBIENT, 4}, {GL_DIFFUSE, 4}, {GL_SPECULAR, 4}, {GL_POSITION, 4}, {GL_SPOT_DIRECTION, 3}};
    return findCount(kCounts, pname, 1);
}

int lightModelValueCount(GLenum pname) {
    return pname == GL_LIGHT_MODEL_AMBIENT ? 4 : 1;
}

int materialValueCount(GLenum pname) {
    static constexpr NameCount kCounts[] = {{GL_AMBIENT, 4},
                                            {GL_DIFFUSE, 4},
                                            {GL_SPECULAR, 4},
                                            {GL_EMISSION, 4},
                                            {GL_AMBIENT_AND_DIFFUSE, 4},
                                            {GL_COLOR_INDEXES, 3}};
    return findCount(kCounts, pname, 1);
}

int fogValueCount(GLenum pname) {
    return pname == GL_FOG_COLOR ? 4 : 1;
}
int texParameterValueCount(GLenum pname) {
    return pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1;
}
int texEnvValueCount(GLenum pname) {
    return pname == GL_TEXTURE_ENV_COLOR ? 4 : 1;
}
int texGenValueCount(GLenum pname) {
    return pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE ? 4 : 1;
}
int pointParameterValueCount(GLenum pname) {
    return pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1;
}

int mapComponents(GLenum target) {
    static constexpr NameCount kCounts[] = {
        {GL_MAP1_VERTEX_3, 3},        {GL_MAP1_VERTEX_4, 4},        {GL_MAP1_INDEX, 1},
        {GL_MAP1_COLOR_4, 4},         {GL_MAP1_NORMAL, 3},          {GL_MAP1_TEXTURE_COORD_1, 1},
        {GL_MAP1_TEXTURE_COORD_2, 2}, {GL_MAP1_TEXTURE_COORD_3, 3}, {GL_MAP1_TEXTURE_COORD_4, 4},
        {GL_MAP2_VERTEX_3, 3},        {GL_MAP2_VERTEX_4, 4},        {GL_MAP2_INDEX, 1},
        {GL_MAP2_COLOR_4, 4},         {GL_MAP2_NORMAL, 3},          {GL_MAP2_TEXTURE_COORD_1, 1},
        {GL_MAP2_TEXTURE_COORD_2, 2}, {GL_MAP2_TEXTURE_COORD_3, 3}, {GL_MAP2_TEXTURE_COORD_4, 4},
    };
    return findCount(kCounts, target, 0);
}

size_t listNameBytes(GLenum type) {
    static constexpr NameCount kBytes[] = {
        {GL_BYTE, 1},         {GL_UNSIGNED_BYTE, 1}, {GL_SHORT, 2},   {GL_UNSIGNED_SHORT, 2}, {GL_INT, 4},
        {GL_UNSIGNED_INT, 4}, {GL_FLOAT, 4},         {GL_2_BYTES, 2}, {GL_3_BYTES, 3},        {GL_4_BYTES, 4},
    };
    return size_t(findCount(kBytes, type, 0));
}

} // namespace swgl::fuzz
