#pragma once
// Every pname the glGet table answers, read with glGetDoublev: tests compare snapshots to show that a
// failing call changed nothing.

#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cmath>
#include <vector>

namespace swgl::test {

inline const std::vector<GLenum>& allGetPnames() {
    static const std::vector<GLenum> pnames = {
        GL_CURRENT_COLOR,
        GL_CURRENT_NORMAL,
        GL_CURRENT_TEXTURE_COORDS,
        GL_CURRENT_INDEX,
        GL_EDGE_FLAG,
        GL_VERTEX_ARRAY,
        GL_VERTEX_ARRAY_SIZE,
        GL_VERTEX_ARRAY_TYPE,
        GL_VERTEX_ARRAY_STRIDE,
        GL_NORMAL_ARRAY,
        GL_NORMAL_ARRAY_TYPE,
        GL_NORMAL_ARRAY_STRIDE,
        GL_COLOR_ARRAY,
        GL_COLOR_ARRAY_SIZE,
        GL_COLOR_ARRAY_TYPE,
        GL_COLOR_ARRAY_STRIDE,
        GL_INDEX_ARRAY,
        GL_INDEX_ARRAY_TYPE,
        GL_INDEX_ARRAY_STRIDE,
        GL_TEXTURE_COORD_ARRAY,
        GL_TEXTURE_COORD_ARRAY_SIZE,
        GL_TEXTURE_COORD_ARRAY_TYPE,
        GL_TEXTURE_COORD_ARRAY_STRIDE,
        GL_EDGE_FLAG_ARRAY,
        GL_EDGE_FLAG_ARRAY_STRIDE,
        GL_CLIENT_ACTIVE_TEXTURE,
        GL_ACTIVE_TEXTURE,
        GL_MODELVIEW_MATRIX,
        GL_PROJECTION_MATRIX,
        GL_TEXTURE_MATRIX,
        GL_MODELVIEW_STACK_DEPTH,
        GL_PROJECTION_STACK_DEPTH,
        GL_TEXTURE_STACK_DEPTH,
        GL_MATRIX_MODE,
        GL_NORMALIZE,
        GL_RESCALE_NORMAL,
        GL_CLIP_PLANE0,
        GL_CLIP_PLANE5,
        GL_VIEWPORT,
        GL_DEPTH_RANGE,
        GL_SHADE_MODEL,
        GL_LIGHTING,
        GL_COLOR_MATERIAL,
        GL_LIGHT0,
        GL_LIGHT7,
        GL_FOG,
        GL_POINT_SIZE,
        GL_POINT_SMOOTH,
        GL_LINE_WIDTH,
        GL_LINE_SMOOTH,
        GL_LINE_STIPPLE,
        GL_LINE_STIPPLE_PATTERN,
        GL_LINE_STIPPLE_REPEAT,
        GL_CULL_FACE,
        GL_CULL_FACE_MODE,
        GL_FRONT_FACE,
        GL_POLYGON_MODE,
        GL_POLYGON_SMOOTH,
        GL_POLYGON_OFFSET_FACTOR,
        GL_POLYGON_OFFSET_UNITS,
        GL_POLYGON_OFFSET_FILL,
        GL_POLYGON_OFFSET_LINE,
        GL_POLYGON_OFFSET_POINT,
        GL_TEXTURE_1D,
        GL_TEXTURE_2D,
        GL_SCISSOR_TEST,
        GL_SCISSOR_BOX,
        GL_ALPHA_TEST,
        GL_STENCIL_TEST,
        GL_DEPTH_TEST,
        GL_DEPTH_FUNC,
        GL_BLEND,
        GL_DITHER,
        GL_COLOR_LOGIC_OP,
        GL_DRAW_BUFFER,
        GL_READ_BUFFER,
        GL_COLOR_WRITEMASK,
        GL_DEPTH_WRITEMASK,
        GL_STENCIL_WRITEMASK,
        GL_COLOR_CLEAR_VALUE,
        GL_DEPTH_CLEAR_VALUE,
        GL_STENCIL_CLEAR_VALUE,
        GL_UNPACK_SWAP_BYTES,
        GL_UNPACK_LSB_FIRST,
        GL_UNPACK_ROW_LENGTH,
        GL_UNPACK_SKIP_ROWS,
        GL_UNPACK_SKIP_PIXELS,
        GL_UNPACK_ALIGNMENT,
        GL_UNPACK_IMAGE_HEIGHT,
        GL_UNPACK_SKIP_IMAGES,
        GL_PACK_SWAP_BYTES,
        GL_PACK_LSB_FIRST,
        GL_PACK_ROW_LENGTH,
        GL_PACK_SKIP_ROWS,
        GL_PACK_SKIP_PIXELS,
        GL_PACK_ALIGNMENT,
        GL_PACK_IMAGE_HEIGHT,
        GL_PACK_SKIP_IMAGES,
        GL_PERSPECTIVE_CORRECTION_HINT,
        GL_POINT_SMOOTH_HINT,
        GL_LINE_SMOOTH_HINT,
        GL_POLYGON_SMOOTH_HINT,
        GL_FOG_HINT,
        GL_LIST_BASE,
        GL_LIST_INDEX,
        GL_LIST_MODE,
        GL_MAX_LIGHTS,
        GL_MAX_CLIP_PLANES,
        GL_MAX_MODELVIEW_STACK_DEPTH,
        GL_MAX_PROJECTION_STACK_DEPTH,
        GL_MAX_TEXTURE_STACK_DEPTH,
        GL_MAX_ATTRIB_STACK_DEPTH,
        GL_MAX_CLIENT_ATTRIB_STACK_DEPTH,
        GL_MAX_LIST_NESTING,
        GL_MAX_VIEWPORT_DIMS,
        GL_MAX_TEXTURE_SIZE,
        GL_MAX_TEXTURE_UNITS,
        GL_MAX_ELEMENTS_VERTICES,
        GL_MAX_ELEMENTS_INDICES,
        GL_SUBPIXEL_BITS,
        GL_POINT_SIZE_RANGE,
        GL_POINT_SIZE_GRANULARITY,
        GL_LINE_WIDTH_RANGE,
        GL_LINE_WIDTH_GRANULARITY,
        GL_ALIASED_POINT_SIZE_RANGE,
        GL_ALIASED_LINE_WIDTH_RANGE,
        GL_RGBA_MODE,
        GL_INDEX_MODE,
        GL_DOUBLEBUFFER,
        GL_STEREO,
        GL_AUX_BUFFERS,
        GL_SAMPLE_BUFFERS,
        GL_SAMPLES,
        GL_RED_BITS,
        GL_GREEN_BITS,
        GL_BLUE_BITS,
        GL_ALPHA_BITS,
        GL_DEPTH_BITS,
        GL_STENCIL_BITS,
        GL_INDEX_BITS,
        GL_ACCUM_RED_BITS,
        GL_ACCUM_GREEN_BITS,
        GL_ACCUM_BLUE_BITS,
        GL_ACCUM_ALPHA_BITS,
    };
    return pnames;
}

using GetValues = std::array<double, 16>;

// Unwritten slots keep a marker, so a pname that answers with fewer values still compares exactly.
inline GetValues readDoubles(GLenum pname) {
    GetValues values;
    values.fill(-12345.0);
    glGetDoublev(pname, values.data());
    return values;
}

inline std::vector<GetValues> snapshotState() {
    std::vector<GetValues> snapshot;
    for (GLenum pname : allGetPnames())
        snapshot.push_back(readDoubles(pname));
    return snapshot;
}

} // namespace swgl::test
