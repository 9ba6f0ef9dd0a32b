#include "context/get_table.h"

#include "context/capabilities.h"
#include "context/context.h"
#include "context/point_parameters.h"

#include <GL/glext.h>

#include <algorithm>

namespace swgl::context {

namespace {

// Limits reported as Mesa 22's llvmpipe reports them (measured with glGet on libOSMesa.so.8), except
// where swgl supports less: 6 clip planes (Mesa: 8) and 1 texture unit (Mesa: 8).
constexpr int kMaxTextureSize = 16384;
constexpr int kMaxTextureUnits = 1;
constexpr int kMaxAttribStackDepth = 16;
constexpr int kMaxElementsHint = 3000; // glDrawRangeElements' advice only
constexpr int kSubpixelBits = 8;       // llvmpipe snaps to 1/256 pixel
constexpr double kMaxPointAndLineSize = 255.0;
constexpr double kPointAndLineGranularity = 0.1;

using Reader = void (*)(Context&, double*);

struct GetRow {
    GLenum pname;
    GetKind kind;
    int count;
    Reader read;
};

void readMatrix(const MatrixStack& stack, double* out) {
    for (int i = 0; i < 16; ++i)
        out[i] = stack.top().m[i];
}

// GL 1.3's GL_TRANSPOSE_*_MATRIX: the same matrix, row-major.
void readTransposedMatrix(const MatrixStack& stack, double* out) {
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column)
            out[row * 4 + column] = stack.top().m[column * 4 + row];
}

void readArray(const ArrayBinding& array, int field, double* out) {
    if (field == 0)
        *out = array.size;
    else if (field == 1)
        *out = array.type;
    else
        *out = array.stride;
}

void readStoreModes(const PixelStoreModes& modes, int field, double* out) {
    const int values[] = {modes.swapBytes,  modes.lsbFirst,  modes.rowLength,   modes.skipRows,
                          modes.skipPixels, modes.alignment, modes.imageHeight, modes.skipImages};
    *out = values[field];
}

// A GL 1.4 point parameter, read through its row of point_parameters.cpp's table.
template <GLenum Pname> void pointParameter(Context& ctx, double* v) {
    const PointParameter& parameter = *findPointParameter(Pname);
    const float* values = parameter.values(ctx.pointLine);
    for (int i = 0; i < parameter.count; ++i)
        v[i] = values[i];
}

int surfaceBits(const Context& ctx, int (Framebuffer::*bits)() const) {
    return ctx.drawSurface ? (ctx.drawSurface->*bits)() : 0;
}

// The stencil reference is reported clamped to [0, 2^bits - 1] (Mesa 22: 300 reads 255, -3 reads 0).
int stencilRefAsReported(const Context& ctx) {
    const int maximum = (1 << surfaceBits(ctx, &Framebuffer::stencilBits)) - 1;
    return std::clamp(ctx.stencil.ref, 0, maximum);
}

// GL_PIXEL_MAP_*_SIZE (table 6.20).
double mapSize(const Context& ctx, GLenum map) {
    return double(ctx.pixelTransfer.maps.of(map).size());
}

constexpr GetKind kB = GetKind::Boolean, kI = GetKind::Integer, kE = GetKind::Enum, kF = GetKind::Float,
                  kN = GetKind::Normalized, kM = GetKind::Matrix;

// Tables 6.5 (current values), 6.7 (vertex arrays), 6.8 (transformation), 6.11 (coloring),
// 6.12 (rasterization), 6.15-6.16 (framebuffer control), 6.17 (pixels), 6.26 (hints),
// 6.27-6.29 (implementation limits), 6.30 (framebuffer dependent values).
const GetRow kRows[] = {
    // --- current values (table 6.5) ---
    {GL_CURRENT_COLOR, kN, 4,
     [](Context& c, double* v) {
         for (int i = 0; i < 4; ++i)
             v[i] = c.current.color[i];
     }},
    {GL_CURRENT_NORMAL, kN, 3,
     [](Context& c, double* v) {
         v[0] = c.current.normal.x, v[1] = c.current.normal.y, v[2] = c.current.normal.z;
     }},
    {GL_CURRENT_TEXTURE_COORDS, kF, 4,
     [](Context& c, double* v) {
         for (int i = 0; i < 4; ++i)
             v[i] = c.current.texCoord[i];
     }},
    {GL_CURRENT_SECONDARY_COLOR, kN, 4,
     [](Context& c, double* v) {
         for (int i = 0; i < 4; ++i)
             v[i] = c.current.secondaryColor[i];
     }},
    {GL_CURRENT_FOG_COORDINATE, kF, 1, [](Context& c, double* v) { v[0] = c.current.fogCoord; }},
    {GL_CURRENT_INDEX, kF, 1, [](Context&, double* v) { v[0] = 1.0; }},
    {GL_EDGE_FLAG, kB, 1, [](Context& c, double* v) { v[0] = c.current.edgeFlag; }},
    // --- vertex arrays (table 6.7) ---
    {GL_VERTEX_ARRAY_SIZE, kI, 1, [](Context& c, double* v) { readArray(c.arrays.vertex, 0, v); }},
    {GL_VERTEX_ARRAY_TYPE, kE, 1, [](Context& c, double* v) { readArray(c.arrays.vertex, 1, v); }},
    {GL_VERTEX_ARRAY_STRIDE, kI, 1, [](Context& c, double* v) { readArray(c.arrays.vertex, 2, v); }},
    {GL_NORMAL_ARRAY_TYPE, kE, 1, [](Context& c, double* v) { readArray(c.arrays.normal, 1, v); }},
    {GL_NORMAL_ARRAY_STRIDE, kI, 1, [](Context& c, double* v) { readArray(c.arrays.normal, 2, v); }},
    {GL_COLOR_ARRAY_SIZE, kI, 1, [](Context& c, double* v) { readArray(c.arrays.color, 0, v); }},
    {GL_COLOR_ARRAY_TYPE, kE, 1, [](Context& c, double* v) { readArray(c.arrays.color, 1, v); }},
    {GL_COLOR_ARRAY_STRIDE, kI, 1, [](Context& c, double* v) { readArray(c.arrays.color, 2, v); }},
    {GL_INDEX_ARRAY_TYPE, kE, 1, [](Context& c, double* v) { readArray(c.arrays.index, 1, v); }},
    {GL_INDEX_ARRAY_STRIDE, kI, 1, [](Context& c, double* v) { readArray(c.arrays.index, 2, v); }},
    {GL_TEXTURE_COORD_ARRAY_SIZE, kI, 1, [](Context& c, double* v) { readArray(c.arrays.texCoord, 0, v); }},
    {GL_TEXTURE_COORD_ARRAY_TYPE, kE, 1, [](Context& c, double* v) { readArray(c.arrays.texCoord, 1, v); }},
    {GL_TEXTURE_COORD_ARRAY_STRIDE, kI, 1, [](Context& c, double* v) { readArray(c.arrays.texCoord, 2, v); }},
    {GL_EDGE_FLAG_ARRAY_STRIDE, kI, 1, [](Context& c, double* v) { readArray(c.arrays.edgeFlag, 2, v); }},
    {GL_SECONDARY_COLOR_ARRAY_SIZE, kI, 1, [](Context& c, double* v) { readArray(c.arrays.secondaryColor, 0, v); }},
    {GL_SECONDARY_COLOR_ARRAY_TYPE, kE, 1, [](Context& c, double* v) { readArray(c.arrays.secondaryColor, 1, v); }},
    {GL_SECONDARY_COLOR_ARRAY_STRIDE, kI, 1, [](Context& c, double* v) { readArray(c.arrays.secondaryColor, 2, v); }},
    {GL_FOG_COORDINATE_ARRAY_TYPE, kE, 1, [](Context& c, double* v) { readArray(c.arrays.fogCoord, 1, v); }},
    {GL_FOG_COORDINATE_ARRAY_STRIDE, kI, 1, [](Context& c, double* v) { readArray(c.arrays.fogCoord, 2, v); }},
    // --- buffer object bindings (table 6.8) ---
    {GL_ARRAY_BUFFER_BINDING, kI, 1, [](Context& c, double* v) { *v = c.arrays.arrayBuffer.name; }},
    {GL_ELEMENT_ARRAY_BUFFER_BINDING, kI, 1, [](Context& c, double* v) { *v = c.arrays.elementArrayBuffer.name; }},
    {GL_VERTEX_ARRAY_BUFFER_BINDING, kI, 1, [](Context& c, double* v) { *v = c.arrays.vertex.buffer.name; }},
    {GL_NORMAL_ARRAY_BUFFER_BINDING, kI, 1, [](Context& c, double* v) { *v = c.arrays.normal.buffer.name; }},
    {GL_COLOR_ARRAY_BUFFER_BINDING, kI, 1, [](Context& c, double* v) { *v = c.arrays.color.buffer.name; }},
    {GL_INDEX_ARRAY_BUFFER_BINDING, kI, 1, [](Context& c, double* v) { *v = c.arrays.index.buffer.name; }},
    {GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, kI, 1,
     [](Context& c, double* v) { *v = c.arrays.texCoord.buffer.name; }},
    {GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, kI, 1, [](Context& c, double* v) { *v = c.arrays.edgeFlag.buffer.name; }},
    {GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, kI, 1,
     [](Context& c, double* v) { *v = c.arrays.secondaryColor.buffer.name; }},
    {GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING, kI, 1, [](Context& c, double* v) { *v = c.arrays.fogCoord.buffer.name; }},
    {GL_CLIENT_ACTIVE_TEXTURE, kE, 1, [](Context&, double* v) { v[0] = GL_TEXTURE0; }},
    {GL_ACTIVE_TEXTURE, kE, 1, [](Context&, double* v) { v[0] = GL_TEXTURE0; }},
    // --- transformation (table 6.8) ---
    {GL_MODELVIEW_MATRIX, kM, 16, [](Context& c, double* v) { readMatrix(c.modelview, v); }},
    {GL_PROJECTION_MATRIX, kM, 16, [](Context& c, double* v) { readMatrix(c.projection, v); }},
    {GL_TEXTURE_MATRIX, kM, 16, [](Context& c, double* v) { readMatrix(c.textureMatrix, v); }},
    {GL_TRANSPOSE_MODELVIEW_MATRIX, kM, 16, [](Context& c, double* v) { readTransposedMatrix(c.modelview, v); }},
    {GL_TRANSPOSE_PROJECTION_MATRIX, kM, 16, [](Context& c, double* v) { readTransposedMatrix(c.projection, v); }},
    {GL_TRANSPOSE_TEXTURE_MATRIX, kM, 16, [](Context& c, double* v) { readTransposedMatrix(c.textureMatrix, v); }},
    {GL_MODELVIEW_STACK_DEPTH, kI, 1, [](Context& c, double* v) { v[0] = c.modelview.depth(); }},
    {GL_PROJECTION_STACK_DEPTH, kI, 1, [](Context& c, double* v) { v[0] = c.projection.depth(); }},
    {GL_TEXTURE_STACK_DEPTH, kI, 1, [](Context& c, double* v) { v[0] = c.textureMatrix.depth(); }},
    {GL_MATRIX_MODE, kE, 1, [](Context& c, double* v) { v[0] = c.transform.matrixMode; }},
    {GL_VIEWPORT, kI, 4,
     [](Context& c, double* v) {
         v[0] = c.viewport.x, v[1] = c.viewport.y, v[2] = c.viewport.width, v[3] = c.viewport.height;
     }},
    {GL_DEPTH_RANGE, kN, 2, [](Context& c, double* v) { v[0] = c.viewport.zNear, v[1] = c.viewport.zFar; }},
    // --- lighting and fog (tables 6.9-6.10) ---
    {GL_COLOR_MATERIAL_FACE, kE, 1, [](Context& c, double* v) { v[0] = c.lighting.colorMaterialFace; }},
    {GL_COLOR_MATERIAL_PARAMETER, kE, 1, [](Context& c, double* v) { v[0] = c.lighting.colorMaterialMode; }},
    {GL_LIGHT_MODEL_AMBIENT, kN, 4, [](Context& c, double* v) { for (int i = 0; i < 4; ++i) v[i] = c.lighting.model.ambient[i]; }},
    {GL_LIGHT_MODEL_LOCAL_VIEWER, kB, 1, [](Context& c, double* v) { v[0] = c.lighting.model.localViewer; }},
    {GL_LIGHT_MODEL_TWO_SIDE, kB, 1, [](Context& c, double* v) { v[0] = c.lighting.model.twoSide; }},
    {GL_LIGHT_MODEL_COLOR_CONTROL, kE, 1, [](Context& c, double* v) {
         v[0] = c.lighting.model.separateSpecular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR;
     }},
    // GL_SWGL_reflection_specular: which specular model lights use.
    {GL_LIGHT_MODEL_SPECULAR_MODEL_SWGL, kE, 1, [](Context& c, double* v) {
         v[0] = c.lighting.model.specularModel == lighting::SpecularModel::ReflectionVector ? GL_REFLECTION_VECTOR_SWGL
                                                                                           : GL_HALF_VECTOR_SWGL;
     }},
    {GL_FOG_MODE, kE, 1, [](Context& c, double* v) { v[0] = c.fog.mode; }},
    {GL_FOG_DENSITY, kF, 1, [](Context& c, double* v) { v[0] = c.fog.density; }},
    {GL_FOG_START, kF, 1, [](Context& c, double* v) { v[0] = c.fog.start; }},
    {GL_FOG_END, kF, 1, [](Context& c, double* v) { v[0] = c.fog.end; }},
    {GL_FOG_INDEX, kF, 1, [](Context& c, double* v) { v[0] = c.fog.index; }},
    {GL_FOG_COLOR, kN, 4, [](Context& c, double* v) { for (int i = 0; i < 4; ++i) v[i] = c.fog.color[i]; }},
    {GL_FOG_COORDINATE_SOURCE, kE, 1, [](Context& c, double* v) { v[0] = c.fog.coordinateSource; }},
    // --- coloring and rasterization (tables 6.11-6.12) ---
    {GL_SHADE_MODEL, kE, 1, [](Context& c, double* v) { v[0] = c.lighting.shadeModel; }},
    {GL_POINT_SIZE, kF, 1, [](Context& c, double* v) { v[0] = c.pointLine.pointSize; }},
    {GL_POINT_SIZE_MIN, kF, 1, pointParameter<GL_POINT_SIZE_MIN>},
    {GL_POINT_SIZE_MAX, kF, 1, pointParameter<GL_POINT_SIZE_MAX>},
    {GL_POINT_FADE_THRESHOLD_SIZE, kF, 1, pointParameter<GL_POINT_FADE_THRESHOLD_SIZE>},
    {GL_POINT_DISTANCE_ATTENUATION, kF, 3, pointParameter<GL_POINT_DISTANCE_ATTENUATION>},
    {GL_LINE_WIDTH, kF, 1, [](Context& c, double* v) { v[0] = c.pointLine.lineWidth; }},
    {GL_LINE_STIPPLE_PATTERN, kI, 1, [](Context& c, double* v) { v[0] = c.pointLine.lineStipplePattern; }},
    {GL_LINE_STIPPLE_REPEAT, kI, 1, [](Context& c, double* v) { v[0] = c.pointLine.lineStippleFactor; }},
    {GL_CULL_FACE_MODE, kE, 1, [](Context& c, double* v) { v[0] = c.polygon.cullFaceMode; }},
    {GL_FRONT_FACE, kE, 1, [](Context& c, double* v) { v[0] = c.polygon.frontFace; }},
    {GL_POLYGON_MODE, kE, 2,
     [](Context& c, double* v) { v[0] = c.polygon.frontMode, v[1] = c.polygon.backMode; }},
    {GL_POLYGON_OFFSET_FACTOR, kF, 1, [](Context& c, double* v) { v[0] = c.polygon.offsetFactor; }},
    {GL_POLYGON_OFFSET_UNITS, kF, 1, [](Context& c, double* v) { v[0] = c.polygon.offsetUnits; }},
    // --- pixel operations and framebuffer control (tables 6.14-6.16) ---
    {GL_SCISSOR_BOX, kI, 4,
     [](Context& c, double* v) {
         v[0] = c.scissor.x, v[1] = c.scissor.y, v[2] = c.scissor.width, v[3] = c.scissor.height;
     }},
    {GL_DEPTH_FUNC, kE, 1, [](Context& c, double* v) { v[0] = c.depth.func; }},
    {GL_DEPTH_WRITEMASK, kB, 1, [](Context& c, double* v) { v[0] = c.depth.writeMask; }},
    {GL_DEPTH_CLEAR_VALUE, kN, 1, [](Context& c, double* v) { v[0] = c.depth.clearValue; }},
    {GL_COLOR_WRITEMASK, kB, 4,
     [](Context& c, double* v) {
         for (int i = 0; i < 4; ++i)
             v[i] = c.colorBuffer.writeMask[i];
     }},
    {GL_COLOR_CLEAR_VALUE, kN, 4,
     [](Context& c, double* v) {
         for (int i = 0; i < 4; ++i)
             v[i] = c.colorBuffer.clearColor[i];
     }},
    {GL_ACCUM_CLEAR_VALUE, kN, 4,
     [](Context& c, double* v) {
         for (int i = 0; i < 4; ++i)
             v[i] = c.accum.clearValue[i];
     }},
    {GL_STENCIL_WRITEMASK, kI, 1, [](Context& c, double* v) { v[0] = c.stencil.writeMask; }},
    {GL_STENCIL_CLEAR_VALUE, kI, 1, [](Context& c, double* v) { v[0] = c.stencil.clearValue; }},
    {GL_STENCIL_FUNC, kE, 1, [](Context& c, double* v) { v[0] = c.stencil.func; }},
    {GL_STENCIL_REF, kI, 1, [](Context& c, double* v) { v[0] = stencilRefAsReported(c); }},
    {GL_STENCIL_VALUE_MASK, kI, 1, [](Context& c, double* v) { v[0] = c.stencil.valueMask; }},
    {GL_STENCIL_FAIL, kE, 1, [](Context& c, double* v) { v[0] = c.stencil.fail; }},
    {GL_STENCIL_PASS_DEPTH_FAIL, kE, 1, [](Context& c, double* v) { v[0] = c.stencil.depthFail; }},
    {GL_STENCIL_PASS_DEPTH_PASS, kE, 1, [](Context& c, double* v) { v[0] = c.stencil.depthPass; }},
    {GL_ALPHA_TEST_FUNC, kE, 1, [](Context& c, double* v) { v[0] = c.colorBuffer.alphaFunc; }},
    {GL_ALPHA_TEST_REF, kN, 1, [](Context& c, double* v) { v[0] = c.colorBuffer.alphaRef; }},
    {GL_BLEND_SRC, kE, 1, [](Context& c, double* v) { v[0] = c.colorBuffer.blendSrcRGB; }},
    {GL_BLEND_DST, kE, 1, [](Context& c, double* v) { v[0] = c.colorBuffer.blendDstRGB; }},
    {GL_BLEND_SRC_RGB, kE, 1, [](Context& c, double* v) { v[0] = c.colorBuffer.blendSrcRGB; }},
    {GL_BLEND_DST_RGB, kE, 1, [](Context& c, double* v) { v[0] = c.colorBuffer.blendDstRGB; }},
    {GL_BLEND_SRC_ALPHA, kE, 1, [](Context& c, double* v) { v[0] = c.colorBuffer.blendSrcAlpha; }},
    {GL_BLEND_DST_ALPHA, kE, 1, [](Context& c, double* v) { v[0] = c.colorBuffer.blendDstAlpha; }},
    {GL_BLEND_EQUATION, kE, 1, [](Context& c, double* v) { v[0] = c.colorBuffer.blendEquationRGB; }},
    {GL_BLEND_EQUATION_ALPHA, kE, 1, [](Context& c, double* v) { v[0] = c.colorBuffer.blendEquationAlpha; }},
    {GL_BLEND_COLOR, kN, 4, [](Context& c, double* v) { for (int i = 0; i < 4; ++i) v[i] = c.colorBuffer.blendColor[i]; }},
    {GL_LOGIC_OP_MODE, kE, 1, [](Context& c, double* v) { v[0] = c.colorBuffer.logicOp; }},
    {GL_TEXTURE_BINDING_1D, kI, 1, [](Context& c, double* v) { v[0] = c.texture.binding1D; }},
    {GL_TEXTURE_BINDING_2D, kI, 1, [](Context& c, double* v) { v[0] = c.texture.binding2D; }},
    {GL_DRAW_BUFFER, kE, 1, [](Context& c, double* v) { v[0] = c.colorBuffer.drawBuffer; }},
    {GL_READ_BUFFER, kE, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.readBuffer; }},
    // --- pixel store (table 6.17) ---
    {GL_UNPACK_SWAP_BYTES, kB, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.unpack, 0, v); }},
    {GL_UNPACK_LSB_FIRST, kB, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.unpack, 1, v); }},
    {GL_UNPACK_ROW_LENGTH, kI, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.unpack, 2, v); }},
    {GL_UNPACK_SKIP_ROWS, kI, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.unpack, 3, v); }},
    {GL_UNPACK_SKIP_PIXELS, kI, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.unpack, 4, v); }},
    {GL_UNPACK_ALIGNMENT, kI, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.unpack, 5, v); }},
    {GL_UNPACK_IMAGE_HEIGHT, kI, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.unpack, 6, v); }},
    {GL_UNPACK_SKIP_IMAGES, kI, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.unpack, 7, v); }},
    {GL_PACK_SWAP_BYTES, kB, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.pack, 0, v); }},
    {GL_PACK_LSB_FIRST, kB, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.pack, 1, v); }},
    {GL_PACK_ROW_LENGTH, kI, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.pack, 2, v); }},
    {GL_PACK_SKIP_ROWS, kI, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.pack, 3, v); }},
    {GL_PACK_SKIP_PIXELS, kI, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.pack, 4, v); }},
    {GL_PACK_ALIGNMENT, kI, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.pack, 5, v); }},
    {GL_PACK_IMAGE_HEIGHT, kI, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.pack, 6, v); }},
    {GL_PACK_SKIP_IMAGES, kI, 1, [](Context& c, double* v) { readStoreModes(c.pixelStore.pack, 7, v); }},
    // --- hints (table 6.26) ---
    {GL_PERSPECTIVE_CORRECTION_HINT, kE, 1,
     [](Context& c, double* v) { v[0] = c.hints.perspectiveCorrection; }},
    {GL_POINT_SMOOTH_HINT, kE, 1, [](Context& c, double* v) { v[0] = c.hints.pointSmooth; }},
    {GL_LINE_SMOOTH_HINT, kE, 1, [](Context& c, double* v) { v[0] = c.hints.lineSmooth; }},
    {GL_POLYGON_SMOOTH_HINT, kE, 1, [](Context& c, double* v) { v[0] = c.hints.polygonSmooth; }},
    {GL_FOG_HINT, kE, 1, [](Context& c, double* v) { v[0] = c.hints.fog; }},
    {GL_PHONG_HINT_WIN, kE, 1, [](Context& c, double* v) { v[0] = c.hints.phong; }},
    // --- display lists (table 6.31) ---
    {GL_LIST_BASE, kI, 1, [](Context& c, double* v) { v[0] = c.lists.listBase; }},
    {GL_LIST_INDEX, kI, 1, [](Context& c, double* v) { v[0] = c.lists.compilingName(); }},
    {GL_LIST_MODE, kE, 1,
     [](Context& c, double* v) { v[0] = c.lists.compiling() ? c.lists.compileMode() : 0; }},
    // --- evaluators (table 6.28; the maps themselves are read by glGetMap) ---
    {GL_MAP1_GRID_DOMAIN, kF, 2, [](Context& c, double* v) { v[0] = c.eval.grid1U1, v[1] = c.eval.grid1U2; }},
    {GL_MAP1_GRID_SEGMENTS, kI, 1, [](Context& c, double* v) { v[0] = c.eval.grid1Segments; }},
    {GL_MAP2_GRID_DOMAIN, kF, 4,
     [](Context& c, double* v) {
         v[0] = c.eval.grid2U1, v[1] = c.eval.grid2U2, v[2] = c.eval.grid2V1, v[3] = c.eval.grid2V2;
     }},
    {GL_MAP2_GRID_SEGMENTS, kI, 2,
     [](Context& c, double* v) { v[0] = c.eval.grid2USegments, v[1] = c.eval.grid2VSegments; }},
    // --- implementation limits (tables 6.27-6.29) ---
    {GL_MAX_LIGHTS, kI, 1, [](Context&, double* v) { v[0] = kMaxLights; }},
    {GL_MAX_CLIP_PLANES, kI, 1, [](Context&, double* v) { v[0] = kMaxClipPlanes; }},
    {GL_MAX_MODELVIEW_STACK_DEPTH, kI, 1, [](Context& c, double* v) { v[0] = c.modelview.maxDepth(); }},
    {GL_MAX_PROJECTION_STACK_DEPTH, kI, 1, [](Context& c, double* v) { v[0] = c.projection.maxDepth(); }},
    {GL_MAX_TEXTURE_STACK_DEPTH, kI, 1, [](Context& c, double* v) { v[0] = c.textureMatrix.maxDepth(); }},
    {GL_MAX_ATTRIB_STACK_DEPTH, kI, 1, [](Context&, double* v) { v[0] = kMaxAttribStackDepth; }},
    {GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, kI, 1, [](Context&, double* v) { v[0] = kMaxAttribStackDepth; }},
    {GL_MAX_LIST_NESTING, kI, 1, [](Context&, double* v) { v[0] = kMaxListNesting; }},
    {GL_MAX_NAME_STACK_DEPTH, kI, 1, [](Context&, double* v) { v[0] = kMaxNameStackDepth; }},
    // --- selection and feedback (table 6.31) ---
    {GL_RENDER_MODE, kE, 1, [](Context& c, double* v) { v[0] = c.renderMode.mode; }},
    {GL_NAME_STACK_DEPTH, kI, 1, [](Context& c, double* v) { v[0] = double(c.renderMode.selection.names.size()); }},
    {GL_SELECTION_BUFFER_SIZE, kI, 1, [](Context& c, double* v) { v[0] = c.renderMode.selection.size; }},
    {GL_FEEDBACK_BUFFER_SIZE, kI, 1, [](Context& c, double* v) { v[0] = c.renderMode.feedback.size; }},
    {GL_FEEDBACK_BUFFER_TYPE, kE, 1, [](Context& c, double* v) { v[0] = c.renderMode.feedback.type; }},
    {GL_MAX_PIXEL_MAP_TABLE, kI, 1, [](Context&, double* v) { v[0] = kMaxPixelMapTable; }},
    {GL_MAX_EVAL_ORDER, kI, 1, [](Context&, double* v) { v[0] = kMaxEvalOrder; }},
    {GL_MAX_VIEWPORT_DIMS, kI, 2, [](Context&, double* v) { v[0] = v[1] = kMaxViewportSize; }},
    {GL_MAX_TEXTURE_SIZE, kI, 1, [](Context&, double* v) { v[0] = kMaxTextureSize; }},
    {GL_MAX_TEXTURE_LOD_BIAS, kF, 1, [](Context&, double* v) { v[0] = raster::kMaxTextureLodBias; }},
    {GL_MAX_TEXTURE_UNITS, kI, 1, [](Context&, double* v) { v[0] = kMaxTextureUnits; }},
    {GL_MAX_ELEMENTS_VERTICES, kI, 1, [](Context&, double* v) { v[0] = kMaxElementsHint; }},
    {GL_MAX_ELEMENTS_INDICES, kI, 1, [](Context&, double* v) { v[0] = kMaxElementsHint; }},
    {GL_SUBPIXEL_BITS, kI, 1, [](Context&, double* v) { v[0] = kSubpixelBits; }},
    {GL_POINT_SIZE_RANGE, kF, 2, [](Context&, double* v) { v[0] = 1.0, v[1] = kMaxPointAndLineSize; }},
    {GL_POINT_SIZE_GRANULARITY, kF, 1,
     [](Context&, double* v) { v[0] = static_cast<float>(kPointAndLineGranularity); }},
    {GL_LINE_WIDTH_RANGE, kF, 2, [](Context&, double* v) { v[0] = 1.0, v[1] = kMaxPointAndLineSize; }},
    {GL_LINE_WIDTH_GRANULARITY, kF, 1,
     [](Context&, double* v) { v[0] = static_cast<float>(kPointAndLineGranularity); }},
    {GL_ALIASED_POINT_SIZE_RANGE, kF, 2,
     [](Context&, double* v) { v[0] = 1.0, v[1] = kMaxPointAndLineSize; }},
    {GL_ALIASED_LINE_WIDTH_RANGE, kF, 2,
     [](Context&, double* v) { v[0] = 1.0, v[1] = kMaxPointAndLineSize; }},
    // --- framebuffer dependent values (table 6.30) ---
    {GL_RGBA_MODE, kB, 1, [](Context&, double* v) { v[0] = 1; }},
    {GL_INDEX_MODE, kB, 1, [](Context&, double* v) { v[0] = 0; }},
    {GL_DOUBLEBUFFER, kB, 1,
     [](Context& c, double* v) { v[0] = c.drawSurface && c.drawSurface->doubleBuffered(); }},
    {GL_STEREO, kB, 1, [](Context&, double* v) { v[0] = 0; }},
    {GL_AUX_BUFFERS, kI, 1, [](Context&, double* v) { v[0] = 0; }},
    {GL_SAMPLE_BUFFERS, kI, 1, [](Context&, double* v) { v[0] = 0; }},
    {GL_SAMPLES, kI, 1, [](Context&, double* v) { v[0] = 0; }},
    {GL_RED_BITS, kI, 1, [](Context& c, double* v) { v[0] = c.drawSurface ? 8 : 0; }},
    {GL_GREEN_BITS, kI, 1, [](Context& c, double* v) { v[0] = c.drawSurface ? 8 : 0; }},
    {GL_BLUE_BITS, kI, 1, [](Context& c, double* v) { v[0] = c.drawSurface ? 8 : 0; }},
    {GL_ALPHA_BITS, kI, 1, [](Context& c, double* v) { v[0] = surfaceBits(c, &Framebuffer::alphaBits); }},
    {GL_DEPTH_BITS, kI, 1, [](Context& c, double* v) { v[0] = surfaceBits(c, &Framebuffer::depthBits); }},
    {GL_STENCIL_BITS, kI, 1, [](Context& c, double* v) { v[0] = surfaceBits(c, &Framebuffer::stencilBits); }},
    {GL_INDEX_BITS, kI, 1, [](Context&, double* v) { v[0] = 0; }},
    {GL_ACCUM_RED_BITS, kI, 1, [](Context& c, double* v) { v[0] = surfaceBits(c, &Framebuffer::accumBits); }},
    {GL_ACCUM_GREEN_BITS, kI, 1, [](Context& c, double* v) { v[0] = surfaceBits(c, &Framebuffer::accumBits); }},
    {GL_ACCUM_BLUE_BITS, kI, 1, [](Context& c, double* v) { v[0] = surfaceBits(c, &Framebuffer::accumBits); }},
    {GL_ACCUM_ALPHA_BITS, kI, 1, [](Context& c, double* v) { v[0] = surfaceBits(c, &Framebuffer::accumBits); }},
    // --- attribute stacks (table 6.33; helper "attrib", attrib_stack.h) ---
    {GL_ATTRIB_STACK_DEPTH, kI, 1, [](Context& c, double* v) { v[0] = c.attribStack.depth(); }},
    {GL_CLIENT_ATTRIB_STACK_DEPTH, kI, 1, [](Context& c, double* v) { v[0] = c.attribStack.clientDepth(); }},
    // --- end of attribute stacks ---
    // --- raster position, pixel transfer and zoom (tables 6.5, 6.18; helper "pixels") ---
    {GL_CURRENT_RASTER_POSITION, kF, 4,
     [](Context& c, double* v) {
         for (int i = 0; i < 4; ++i)
             v[i] = c.rasterPos.windowPos[i];
     }},
    {GL_CURRENT_RASTER_POSITION_VALID, kB, 1, [](Context& c, double* v) { v[0] = c.rasterPos.valid; }},
    {GL_CURRENT_RASTER_DISTANCE, kF, 1, [](Context& c, double* v) { v[0] = c.rasterPos.distance; }},
    {GL_CURRENT_RASTER_COLOR, kN, 4,
     [](Context& c, double* v) {
         for (int i = 0; i < 4; ++i)
             v[i] = c.rasterPos.color[i];
     }},
    {GL_CURRENT_RASTER_TEXTURE_COORDS, kF, 4,
     [](Context& c, double* v) {
         for (int i = 0; i < 4; ++i)
             v[i] = c.rasterPos.texCoord[i];
     }},
    {GL_ZOOM_X, kF, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.zoomX; }},
    {GL_ZOOM_Y, kF, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.zoomY; }},
    {GL_PIXEL_MAP_I_TO_I_SIZE, kI, 1, [](Context& c, double* v) { v[0] = mapSize(c, GL_PIXEL_MAP_I_TO_I); }},
    {GL_PIXEL_MAP_S_TO_S_SIZE, kI, 1, [](Context& c, double* v) { v[0] = mapSize(c, GL_PIXEL_MAP_S_TO_S); }},
    {GL_PIXEL_MAP_I_TO_R_SIZE, kI, 1, [](Context& c, double* v) { v[0] = mapSize(c, GL_PIXEL_MAP_I_TO_R); }},
    {GL_PIXEL_MAP_I_TO_G_SIZE, kI, 1, [](Context& c, double* v) { v[0] = mapSize(c, GL_PIXEL_MAP_I_TO_G); }},
    {GL_PIXEL_MAP_I_TO_B_SIZE, kI, 1, [](Context& c, double* v) { v[0] = mapSize(c, GL_PIXEL_MAP_I_TO_B); }},
    {GL_PIXEL_MAP_I_TO_A_SIZE, kI, 1, [](Context& c, double* v) { v[0] = mapSize(c, GL_PIXEL_MAP_I_TO_A); }},
    {GL_PIXEL_MAP_R_TO_R_SIZE, kI, 1, [](Context& c, double* v) { v[0] = mapSize(c, GL_PIXEL_MAP_R_TO_R); }},
    {GL_PIXEL_MAP_G_TO_G_SIZE, kI, 1, [](Context& c, double* v) { v[0] = mapSize(c, GL_PIXEL_MAP_G_TO_G); }},
    {GL_PIXEL_MAP_B_TO_B_SIZE, kI, 1, [](Context& c, double* v) { v[0] = mapSize(c, GL_PIXEL_MAP_B_TO_B); }},
    {GL_PIXEL_MAP_A_TO_A_SIZE, kI, 1, [](Context& c, double* v) { v[0] = mapSize(c, GL_PIXEL_MAP_A_TO_A); }},
    {GL_MAP_COLOR, kB, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.mapColor; }},
    {GL_MAP_STENCIL, kB, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.mapStencil; }},
    {GL_INDEX_SHIFT, kI, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.indexShift; }},
    {GL_INDEX_OFFSET, kI, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.indexOffset; }},
    {GL_RED_SCALE, kF, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.colorScale[0]; }},
    {GL_GREEN_SCALE, kF, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.colorScale[1]; }},
    {GL_BLUE_SCALE, kF, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.colorScale[2]; }},
    {GL_ALPHA_SCALE, kF, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.colorScale[3]; }},
    {GL_RED_BIAS, kF, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.colorBias[0]; }},
    {GL_GREEN_BIAS, kF, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.colorBias[1]; }},
    {GL_BLUE_BIAS, kF, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.colorBias[2]; }},
    {GL_ALPHA_BIAS, kF, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.colorBias[3]; }},
    {GL_DEPTH_SCALE, kF, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.depthScale; }},
    {GL_DEPTH_BIAS, kF, 1, [](Context& c, double* v) { v[0] = c.pixelTransfer.depthBias; }},
    // --- end of raster position, pixel transfer and zoom ---
};

const GetRow* findRow(GLenum pname) {
    for (const GetRow& row : kRows)
        if (row.pname == pname) return &row;
    return nullptr;
}

} // namespace

bool readState(Context& ctx, GLenum pname, GetValues& out) {
    if (const GetRow* row = findRow(pname)) {
        out.kind = row->kind;
        out.count = row->count;
        row->read(ctx, out.values);
        return true;
    }
    bool* flag = nullptr;
    if (const Capability* capability = findCapability(pname))
        flag = &capability->flag(ctx);
    else
        flag = findClientArrayFlag(ctx, pname);
    if (!flag) return false;
    out.kind = GetKind::Boolean;
    out.count = 1;
    out.values[0] = *flag ? 1.0 : 0.0;
    return true;
}

} // namespace swgl::context
