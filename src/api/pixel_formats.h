#pragma once
// Formats and packed types of client pixel data (GL 1.5 tables 3.5, 3.6 and 3.8), shared by the
// packing of glReadPixels (pixel_api.cpp) and the unpacking of glDrawPixels (pixel_image.cpp).

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstddef>

namespace swgl::api {

// Which framebuffer value an element of a format holds, in the order the elements are stored.
enum class Source { Red, Green, Blue, Alpha, Luminance, Depth, Stencil };

struct PixelFormat {
    GLenum format;
    int count;
    Source sources[4];
};

inline constexpr PixelFormat kFormats[] = {
    {GL_RGBA, 4, {Source::Red, Source::Green, Source::Blue, Source::Alpha}},
    {GL_RGB, 3, {Source::Red, Source::Green, Source::Blue}},
    {GL_BGRA, 4, {Source::Blue, Source::Green, Source::Red, Source::Alpha}},
    {GL_BGR, 3, {Source::Blue, Source::Green, Source::Red}},
    {GL_RED, 1, {Source::Red}},
    {GL_GREEN, 1, {Source::Green}},
    {GL_BLUE, 1, {Source::Blue}},
    {GL_ALPHA, 1, {Source::Alpha}},
    {GL_LUMINANCE, 1, {Source::Luminance}},
    {GL_LUMINANCE_ALPHA, 2, {Source::Luminance, Source::Alpha}},
    {GL_DEPTH_COMPONENT, 1, {Source::Depth}},
    {GL_STENCIL_INDEX, 1, {Source::Stencil}},
};

// Packed types (GL 1.5 table 3.8): all components in one element; `shifts` in format order.
struct PackedType {
    GLenum type;
    int bytes;
    int count;
    int bits[4];
    int shifts[4];
};

inline constexpr PackedType kPackedTypes[] = {
    {GL_UNSIGNED_BYTE_3_3_2, 1, 3, {3, 3, 2}, {5, 2, 0}},
    {GL_UNSIGNED_BYTE_2_3_3_REV, 1, 3, {3, 3, 2}, {0, 3, 6}},
    {GL_UNSIGNED_SHORT_5_6_5, 2, 3, {5, 6, 5}, {11, 5, 0}},
    {GL_UNSIGNED_SHORT_5_6_5_REV, 2, 3, {5, 6, 5}, {0, 5, 11}},
    {GL_UNSIGNED_SHORT_4_4_4_4, 2, 4, {4, 4, 4, 4}, {12, 8, 4, 0}},
    {GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, 4, {4, 4, 4, 4}, {0, 4, 8, 12}},
    {GL_UNSIGNED_SHORT_5_5_5_1, 2, 4, {5, 5, 5, 1}, {11, 6, 1, 0}},
    {GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, 4, {5, 5, 5, 1}, {0, 5, 10, 15}},
    {GL_UNSIGNED_INT_8_8_8_8, 4, 4, {8, 8, 8, 8}, {24, 16, 8, 0}},
    {GL_UNSIGNED_INT_8_8_8_8_REV, 4, 4, {8, 8, 8, 8}, {0, 8, 16, 24}},
    {GL_UNSIGNED_INT_10_10_10_2, 4, 4, {10, 10, 10, 2}, {22, 12, 2, 0}},
    {GL_UNSIGNED_INT_2_10_10_10_REV, 4, 4, {10, 10, 10, 2}, {0, 10, 20, 30}},
};

template <class Row, size_t N>
constexpr const Row* findByName(const Row (&rows)[N], GLenum name, GLenum Row::*field) {
    for (const Row& row : rows)
        if (row.*field == name) return &row;
    return nullptr;
}

} // namespace swgl::api
