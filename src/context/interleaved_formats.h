#pragma once
// The fourteen glInterleavedArrays formats (GL 1.5 section 2.8, table 2.5). Offsets and strides are in
// bytes with f = sizeof(GLfloat) = 4 and c = 4 (four unsigned bytes, already a multiple of f).

#include <GL/gl.h>

namespace swgl::context {

struct InterleavedLayout {
    GLenum format;
    int texCoordSize; // st; 0: no texture coordinate array (et false)
    int colorSize;    // sc; 0: no colour array (ec false)
    GLenum colorType; // tc
    bool normal;      // en
    int vertexSize;   // sv
    int colorOffset;  // pc
    int normalOffset; // pn
    int vertexOffset; // pv
    int stride;       // s
};

constexpr int kF = 4, kC = 4;

constexpr InterleavedLayout kInterleavedLayouts[] = {
    {GL_V2F, 0, 0, GL_FLOAT, false, 2, 0, 0, 0, 2 * kF},
    {GL_V3F, 0, 0, GL_FLOAT, false, 3, 0, 0, 0, 3 * kF},
    {GL_C4UB_V2F, 0, 4, GL_UNSIGNED_BYTE, false, 2, 0, 0, kC, kC + 2 * kF},
    {GL_C4UB_V3F, 0, 4, GL_UNSIGNED_BYTE, false, 3, 0, 0, kC, kC + 3 * kF},
    {GL_C3F_V3F, 0, 3, GL_FLOAT, false, 3, 0, 0, 3 * kF, 6 * kF},
    {GL_N3F_V3F, 0, 0, GL_FLOAT, true, 3, 0, 0, 3 * kF, 6 * kF},
    {GL_C4F_N3F_V3F, 0, 4, GL_FLOAT, true, 3, 0, 4 * kF, 7 * kF, 10 * kF},
    {GL_T2F_V3F, 2, 0, GL_FLOAT, false, 3, 0, 0, 2 * kF, 5 * kF},
    {GL_T4F_V4F, 4, 0, GL_FLOAT, false, 4, 0, 0, 4 * kF, 8 * kF},
    {GL_T2F_C4UB_V3F, 2, 4, GL_UNSIGNED_BYTE, false, 3, 2 * kF, 0, kC + 2 * kF, kC + 5 * kF},
    {GL_T2F_C3F_V3F, 2, 3, GL_FLOAT, false, 3, 2 * kF, 0, 5 * kF, 8 * kF},
    {GL_T2F_N3F_V3F, 2, 0, GL_FLOAT, true, 3, 0, 2 * kF, 5 * kF, 8 * kF},
    {GL_T2F_C4F_N3F_V3F, 2, 4, GL_FLOAT, true, 3, 2 * kF, 6 * kF, 9 * kF, 12 * kF},
    {GL_T4F_C4F_N3F_V4F, 4, 4, GL_FLOAT, true, 4, 4 * kF, 8 * kF, 11 * kF, 15 * kF},
};

inline const InterleavedLayout* findInterleavedLayout(GLenum format) {
    for (const InterleavedLayout& layout : kInterleavedLayouts)
        if (layout.format == format) return &layout;
    return nullptr;
}

} // namespace swgl::context
