// glGet through the exported API: defaults of GL 1.5 tables 6.5-6.30, round trips after each setter,
// and the conversions of section 6.1.2. Values Mesa 22 reports are marked "(Mesa 22)".

#include "gl_context_fixture.h"
#include "state_snapshot.h"

#include <GL/glext.h>

#include <climits>
#include <functional>

namespace swgl::test {
namespace {

using StateTest = GlContextTest;

struct Expected {
    GLenum pname;
    std::vector<double> values;
};

void expectDoubles(const Expected& expected) {
    const GetValues actual = readDoubles(expected.pname);
    for (size_t i = 0; i < expected.values.size(); ++i)
        EXPECT_DOUBLE_EQ(actual[i], expected.values[i])
            << "pname 0x" << std::hex << expected.pname << " value " << i;
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "pname 0x" << std::hex << expected.pname;
}

const double kIdentity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

TEST_F(StateTest, EveryTablePnameAnswersWithoutError) {
    for (GLenum pname : allGetPnames()) {
        readDoubles(pname);
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "pname 0x" << std::hex << pname;
    }
}

TEST_F(StateTest, DefaultsFollowTheSpecTables) {
    const std::vector<double> identity(kIdentity, kIdentity + 16);
    const Expected defaults[] = {
        {GL_CURRENT_COLOR, {1, 1, 1, 1}},
        {GL_CURRENT_NORMAL, {0, 0, 1}},
        {GL_CURRENT_TEXTURE_COORDS, {0, 0, 0, 1}},
        {GL_EDGE_FLAG, {1}},
        {GL_MATRIX_MODE, {GL_MODELVIEW}},
        {GL_MODELVIEW_MATRIX, identity},
        {GL_PROJECTION_MATRIX, identity},
        {GL_TEXTURE_MATRIX, identity},
        {GL_MODELVIEW_STACK_DEPTH, {1}},
        {GL_PROJECTION_STACK_DEPTH, {1}},
        {GL_TEXTURE_STACK_DEPTH, {1}},
        {GL_VIEWPORT, {0, 0, kWidth, kHeight}},
        {GL_DEPTH_RANGE, {0, 1}},
        {GL_SCISSOR_BOX, {0, 0, kWidth, kHeight}},
        {GL_DEPTH_FUNC, {GL_LESS}},
        {GL_DEPTH_WRITEMASK, {1}},
        {GL_DEPTH_CLEAR_VALUE, {1}},
        {GL_COLOR_WRITEMASK, {1, 1, 1, 1}},
        {GL_COLOR_CLEAR_VALUE, {0, 0, 0, 0}},
        {GL_STENCIL_WRITEMASK, {255}},
        {GL_STENCIL_VALUE_MASK, {255}},
        {GL_STENCIL_FUNC, {GL_ALWAYS}},
        {GL_STENCIL_REF, {0}},
        {GL_BLEND_SRC, {GL_ONE}},
        {GL_BLEND_DST, {GL_ZERO}},
        {GL_BLEND_EQUATION, {GL_FUNC_ADD}},
        {GL_LOGIC_OP_MODE, {GL_COPY}},
        {GL_ALPHA_TEST_FUNC, {GL_ALWAYS}},
        {GL_TEXTURE_BINDING_2D, {0}},
        {GL_LIGHT_MODEL_AMBIENT, {0.2f, 0.2f, 0.2f, 1}},
        {GL_COLOR_MATERIAL_FACE, {GL_FRONT_AND_BACK}},
        {GL_COLOR_MATERIAL_PARAMETER, {GL_AMBIENT_AND_DIFFUSE}},
        {GL_FOG_MODE, {GL_EXP}},
        {GL_FOG_DENSITY, {1}},
        {GL_FOG_END, {1}},
        {GL_FOG_COLOR, {0, 0, 0, 0}},
        {GL_LIGHT_MODEL_COLOR_CONTROL, {GL_SINGLE_COLOR}},
        {GL_STENCIL_CLEAR_VALUE, {0}},
        {GL_CULL_FACE_MODE, {GL_BACK}},
        {GL_FRONT_FACE, {GL_CCW}},
        {GL_POLYGON_MODE, {GL_FILL, GL_FILL}},
        {GL_SHADE_MODEL, {GL_SMOOTH}},
        {GL_POINT_SIZE, {1}},
        {GL_LINE_WIDTH, {1}},
        {GL_LINE_STIPPLE_PATTERN, {0xFFFF}},
        {GL_LINE_STIPPLE_REPEAT, {1}},
        {GL_POLYGON_OFFSET_FACTOR, {0}},
        {GL_POLYGON_OFFSET_UNITS, {0}},
        {GL_PERSPECTIVE_CORRECTION_HINT, {GL_DONT_CARE}},
        {GL_FOG_HINT, {GL_DONT_CARE}},
        {GL_LIST_BASE, {0}},
        {GL_LIST_INDEX, {0}},
        {GL_LIST_MODE, {0}},
        {GL_DITHER, {1}},
        {GL_DEPTH_TEST, {0}},
        {GL_CULL_FACE, {0}},
        {GL_CLIP_PLANE0, {0}},
        {GL_LIGHT0, {0}},
        {GL_VERTEX_ARRAY, {0}},
        {GL_VERTEX_ARRAY_SIZE, {4}},
        {GL_VERTEX_ARRAY_TYPE, {GL_FLOAT}},
        {GL_VERTEX_ARRAY_STRIDE, {0}},
        {GL_COLOR_ARRAY_SIZE, {4}},
        {GL_NORMAL_ARRAY_TYPE, {GL_FLOAT}},
        {GL_TEXTURE_COORD_ARRAY_SIZE, {4}},
        {GL_INDEX_ARRAY_TYPE, {GL_FLOAT}},
        {GL_EDGE_FLAG_ARRAY_STRIDE, {0}},
        {GL_CLIENT_ACTIVE_TEXTURE, {GL_TEXTURE0}},
        {GL_PACK_ALIGNMENT, {4}},
        {GL_UNPACK_ALIGNMENT, {4}},
        {GL_PACK_ROW_LENGTH, {0}},
        {GL_UNPACK_SWAP_BYTES, {0}},
        // implementation-dependent values, as Mesa 22's llvmpipe reports them except where noted
        {GL_MAX_LIGHTS, {8}},
        {GL_MAX_CLIP_PLANES, {6}} /* Mesa 22: 8 */,
        {GL_MAX_MODELVIEW_STACK_DEPTH, {32}},
        {GL_MAX_PROJECTION_STACK_DEPTH, {32}},
        {GL_MAX_TEXTURE_STACK_DEPTH, {10}},
        {GL_MAX_LIST_NESTING, {64}},
        {GL_MAX_VIEWPORT_DIMS, {16384, 16384}},
        {GL_MAX_TEXTURE_SIZE, {16384}},
        {GL_MAX_TEXTURE_UNITS, {1}} /* Mesa 22: 8 */,
        {GL_SUBPIXEL_BITS, {8}},
        {GL_POINT_SIZE_RANGE, {1, 255}},
        {GL_LINE_WIDTH_RANGE, {1, 255}},
        {GL_RGBA_MODE, {1}},
        {GL_INDEX_MODE, {0}},
        {GL_DOUBLEBUFFER, {0}},
        {GL_STEREO, {0}},
        {GL_RED_BITS, {8}},
        {GL_GREEN_BITS, {8}},
        {GL_BLUE_BITS, {8}},
        {GL_ALPHA_BITS, {8}},
        {GL_DEPTH_BITS, {24}},
        {GL_STENCIL_BITS, {8}},
        {GL_ACCUM_RED_BITS, {0}},
        {GL_AUX_BUFFERS, {0}},
        {GL_DRAW_BUFFER, {GL_FRONT}},
        {GL_READ_BUFFER, {GL_FRONT}},
    };
    for (const Expected& expected : defaults)
        expectDoubles(expected);
}

struct RoundTrip {
    std::function<void()> set;
    Expected expected;
};

TEST_F(StateTest, EverySetterRoundTrips) {
    static const GLfloat stride[1] = {};
    const RoundTrip trips[] = {
        {[] { glColor4f(0.25f, 0.5f, 0.75f, 1.0f); }, {GL_CURRENT_COLOR, {0.25, 0.5, 0.75, 1}}},
        {[] { glNormal3f(0, 1, 0); }, {GL_CURRENT_NORMAL, {0, 1, 0}}},
        {[] { glTexCoord4f(1, 2, 3, 4); }, {GL_CURRENT_TEXTURE_COORDS, {1, 2, 3, 4}}},
        {[] { glEdgeFlag(GL_FALSE); }, {GL_EDGE_FLAG, {0}}},
        {[] { glMatrixMode(GL_PROJECTION); }, {GL_MATRIX_MODE, {GL_PROJECTION}}},
        {[] { glMatrixMode(GL_TEXTURE); }, {GL_MATRIX_MODE, {GL_TEXTURE}}},
        {[] { glViewport(1, 2, 3, 4); }, {GL_VIEWPORT, {1, 2, 3, 4}}},
        {[] { glViewport(0, 0, 100000, 100000); }, {GL_VIEWPORT, {0, 0, 16384, 16384}}},
        {[] { glDepthRange(0.25, 0.75); }, {GL_DEPTH_RANGE, {0.25, 0.75}}},
        {[] { glDepthRange(-1, 2); }, {GL_DEPTH_RANGE, {0, 1}}},
        {[] { glScissor(1, 2, 3, 4); }, {GL_SCISSOR_BOX, {1, 2, 3, 4}}},
        {[] { glDepthFunc(GL_GEQUAL); }, {GL_DEPTH_FUNC, {GL_GEQUAL}}},
        {[] { glDepthMask(GL_FALSE); }, {GL_DEPTH_WRITEMASK, {0}}},
        {[] { glClearDepth(0.123456); }, {GL_DEPTH_CLEAR_VALUE, {0.123456}}},
        {[] { glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE); }, {GL_COLOR_WRITEMASK, {1, 0, 1, 0}}},
        {[] { glClearColor(0.5f, 0.25f, 2.0f, -1.0f); }, {GL_COLOR_CLEAR_VALUE, {0.5, 0.25, 1, 0}}},
        {[] { glStencilMask(0x1234); }, {GL_STENCIL_WRITEMASK, {0x1234}}},
        {[] { glClearStencil(300); }, {GL_STENCIL_CLEAR_VALUE, {300}}}, // stored unmasked (Mesa 22)
        {[] { glCullFace(GL_FRONT_AND_BACK); }, {GL_CULL_FACE_MODE, {GL_FRONT_AND_BACK}}},
        {[] { glFrontFace(GL_CW); }, {GL_FRONT_FACE, {GL_CW}}},
        {[] { glPolygonMode(GL_BACK, GL_LINE); }, {GL_POLYGON_MODE, {GL_FILL, GL_LINE}}},
        {[] { glPolygonMode(GL_FRONT, GL_POINT); }, {GL_POLYGON_MODE, {GL_POINT, GL_FILL}}},
        {[] { glShadeModel(GL_FLAT); }, {GL_SHADE_MODEL, {GL_FLAT}}},
        {[] { glPointSize(2.5f); }, {GL_POINT_SIZE, {2.5}}},
        {[] { glLineWidth(3.5f); }, {GL_LINE_WIDTH, {3.5}}},
        {[] { glLineStipple(3, 0xAAAA); }, {GL_LINE_STIPPLE_PATTERN, {0xAAAA}}},
        {[] { glLineStipple(1000, 0xAAAA); }, {GL_LINE_STIPPLE_REPEAT, {256}}},
        {[] { glPolygonOffset(1.5f, -2.5f); }, {GL_POLYGON_OFFSET_FACTOR, {1.5}}},
        {[] { glPolygonOffset(1.5f, -2.5f); }, {GL_POLYGON_OFFSET_UNITS, {-2.5}}},
        {[] { glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST); },
         {GL_PERSPECTIVE_CORRECTION_HINT, {GL_NICEST}}},
        {[] { glHint(GL_POINT_SMOOTH_HINT, GL_FASTEST); }, {GL_POINT_SMOOTH_HINT, {GL_FASTEST}}},
        {[] { glHint(GL_LINE_SMOOTH_HINT, GL_NICEST); }, {GL_LINE_SMOOTH_HINT, {GL_NICEST}}},
        {[] { glHint(GL_POLYGON_SMOOTH_HINT, GL_NICEST); }, {GL_POLYGON_SMOOTH_HINT, {GL_NICEST}}},
        {[] { glHint(GL_FOG_HINT, GL_FASTEST); }, {GL_FOG_HINT, {GL_FASTEST}}},
        {[] { glListBase(7); }, {GL_LIST_BASE, {7}}},
        {[] { glEnable(GL_DEPTH_TEST); }, {GL_DEPTH_TEST, {1}}},
        {[] { glDisable(GL_DITHER); }, {GL_DITHER, {0}}},
        {[] { glEnable(GL_CLIP_PLANE5); }, {GL_CLIP_PLANE5, {1}}},
        {[] { glEnable(GL_LIGHT7); }, {GL_LIGHT7, {1}}},
        {[] { glEnable(GL_POLYGON_OFFSET_LINE); }, {GL_POLYGON_OFFSET_LINE, {1}}},
        {[] { glEnableClientState(GL_NORMAL_ARRAY); }, {GL_NORMAL_ARRAY, {1}}},
        {[] { glVertexPointer(3, GL_SHORT, 12, stride); }, {GL_VERTEX_ARRAY_SIZE, {3}}},
        {[] { glVertexPointer(3, GL_SHORT, 12, stride); }, {GL_VERTEX_ARRAY_TYPE, {GL_SHORT}}},
        {[] { glVertexPointer(3, GL_SHORT, 12, stride); }, {GL_VERTEX_ARRAY_STRIDE, {12}}},
        {[] { glColorPointer(3, GL_UNSIGNED_BYTE, 4, stride); }, {GL_COLOR_ARRAY_TYPE, {GL_UNSIGNED_BYTE}}},
        {[] { glNormalPointer(GL_BYTE, 3, stride); }, {GL_NORMAL_ARRAY_STRIDE, {3}}},
        {[] { glTexCoordPointer(2, GL_DOUBLE, 0, stride); }, {GL_TEXTURE_COORD_ARRAY_SIZE, {2}}},
        {[] { glPixelStorei(GL_PACK_ALIGNMENT, 8); }, {GL_PACK_ALIGNMENT, {8}}},
        {[] { glPixelStorei(GL_UNPACK_ALIGNMENT, 1); }, {GL_UNPACK_ALIGNMENT, {1}}},
        {[] { glPixelStorei(GL_PACK_ROW_LENGTH, 9); }, {GL_PACK_ROW_LENGTH, {9}}},
        {[] { glPixelStorei(GL_PACK_SKIP_ROWS, 2); }, {GL_PACK_SKIP_ROWS, {2}}},
        {[] { glPixelStorei(GL_PACK_SKIP_PIXELS, 3); }, {GL_PACK_SKIP_PIXELS, {3}}},
        {[] { glPixelStorei(GL_PACK_SWAP_BYTES, 5); }, {GL_PACK_SWAP_BYTES, {1}}},
        {[] { glPixelStorei(GL_PACK_LSB_FIRST, 1); }, {GL_PACK_LSB_FIRST, {1}}},
        {[] { glPixelStorei(GL_PACK_IMAGE_HEIGHT, 4); }, {GL_PACK_IMAGE_HEIGHT, {4}}},
        {[] { glPixelStorei(GL_PACK_SKIP_IMAGES, 5); }, {GL_PACK_SKIP_IMAGES, {5}}},
        {[] { glPixelStorei(GL_UNPACK_ROW_LENGTH, 11); }, {GL_UNPACK_ROW_LENGTH, {11}}},
        {[] { glPixelStorei(GL_UNPACK_SKIP_ROWS, 12); }, {GL_UNPACK_SKIP_ROWS, {12}}},
        {[] { glPixelStorei(GL_UNPACK_SKIP_PIXELS, 13); }, {GL_UNPACK_SKIP_PIXELS, {13}}},
        {[] { glPixelStorei(GL_UNPACK_SWAP_BYTES, 1); }, {GL_UNPACK_SWAP_BYTES, {1}}},
        {[] { glPixelStorei(GL_UNPACK_LSB_FIRST, 1); }, {GL_UNPACK_LSB_FIRST, {1}}},
        {[] { glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 14); }, {GL_UNPACK_IMAGE_HEIGHT, {14}}},
        {[] { glPixelStorei(GL_UNPACK_SKIP_IMAGES, 15); }, {GL_UNPACK_SKIP_IMAGES, {15}}},
        {[] { glPixelStoref(GL_PACK_ROW_LENGTH, 3.5f); }, {GL_PACK_ROW_LENGTH, {4}}}, // rounded (Mesa 22)
        {[] { glPixelStoref(GL_PACK_SWAP_BYTES, 0.4f); }, {GL_PACK_SWAP_BYTES, {0}}},
        {[] { glStencilFunc(GL_LESS, 300, 0x1FF); }, {GL_STENCIL_FUNC, {GL_LESS}}},
        {[] { glStencilFunc(GL_LESS, 300, 0x1FF); }, {GL_STENCIL_REF, {255}}}, // clamped (Mesa 22)
        {[] { glStencilFunc(GL_LESS, -3, 0x1FF); }, {GL_STENCIL_REF, {0}}},
        {[] { glStencilFunc(GL_LESS, 3, 0x1FF); }, {GL_STENCIL_VALUE_MASK, {0x1FF}}},
        {[] { glStencilOp(GL_ZERO, GL_INCR, GL_INVERT); }, {GL_STENCIL_FAIL, {GL_ZERO}}},
        {[] { glStencilOp(GL_ZERO, GL_INCR, GL_INVERT); }, {GL_STENCIL_PASS_DEPTH_FAIL, {GL_INCR}}},
        {[] { glStencilOp(GL_ZERO, GL_INCR, GL_INVERT); }, {GL_STENCIL_PASS_DEPTH_PASS, {GL_INVERT}}},
        {[] { glAlphaFunc(GL_GEQUAL, 0.5f); }, {GL_ALPHA_TEST_FUNC, {GL_GEQUAL}}},
        {[] { glAlphaFunc(GL_GEQUAL, 0.5f); }, {GL_ALPHA_TEST_REF, {0.5}}},
        {[] { glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); }, {GL_BLEND_SRC, {GL_SRC_ALPHA}}},
        {[] { glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); }, {GL_BLEND_DST, {GL_ONE_MINUS_SRC_ALPHA}}},
        {[] { glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_DST_ALPHA, GL_SRC_COLOR); },
         {GL_BLEND_SRC_ALPHA, {GL_DST_ALPHA}}},
        {[] { glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_DST_ALPHA, GL_SRC_COLOR); },
         {GL_BLEND_DST_ALPHA, {GL_SRC_COLOR}}},
        {[] { glBlendEquation(GL_FUNC_SUBTRACT); }, {GL_BLEND_EQUATION, {GL_FUNC_SUBTRACT}}},
        {[] { glBlendColor(0.5f, 0.25f, 0, 1); }, {GL_BLEND_COLOR, {0.5, 0.25, 0, 1}}},
        {[] { glLogicOp(GL_XOR); }, {GL_LOGIC_OP_MODE, {GL_XOR}}},
        {[] { glColorMaterial(GL_BACK, GL_SPECULAR); }, {GL_COLOR_MATERIAL_FACE, {GL_BACK}}},
        {[] { glColorMaterial(GL_BACK, GL_SPECULAR); }, {GL_COLOR_MATERIAL_PARAMETER, {GL_SPECULAR}}},
        {[] { glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1); }, {GL_LIGHT_MODEL_TWO_SIDE, {1}}},
        {[] { glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR); },
         {GL_LIGHT_MODEL_COLOR_CONTROL, {GL_SEPARATE_SPECULAR_COLOR}}},
        {[] { glFogi(GL_FOG_MODE, GL_LINEAR); }, {GL_FOG_MODE, {GL_LINEAR}}},
        {[] { glFogf(GL_FOG_START, 2.5f); }, {GL_FOG_START, {2.5}}},
        {[] { glFogf(GL_FOG_END, 7.5f); }, {GL_FOG_END, {7.5}}},
        {[] { glFogf(GL_FOG_DENSITY, 0.5f); }, {GL_FOG_DENSITY, {0.5}}},
        {[] { glPushMatrix(); }, {GL_MODELVIEW_STACK_DEPTH, {2}}},
        {[] {
             glMatrixMode(GL_PROJECTION);
             glPushMatrix();
         },
         {GL_PROJECTION_STACK_DEPTH, {2}}},
        {[] {
             glMatrixMode(GL_TEXTURE);
             glPushMatrix();
         },
         {GL_TEXTURE_STACK_DEPTH, {2}}},
    };
    for (const RoundTrip& trip : trips) {
        TearDown();
        SetUp();
        trip.set();
        expectDoubles(trip.expected);
    }
}

TEST_F(StateTest, ListIndexAndModeWhileCompiling) {
    glNewList(5, GL_COMPILE_AND_EXECUTE);
    expectDoubles({GL_LIST_INDEX, {5}});
    expectDoubles({GL_LIST_MODE, {GL_COMPILE_AND_EXECUTE}});
    glEndList();
    expectDoubles({GL_LIST_INDEX, {0}});
}

TEST_F(StateTest, MatricesAfterTransforms) {
    glRotatef(90, 0, 0, 1);
    glTranslatef(1, 2, 3);
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    // Column-major: x' = -y - 2, y' = x + 1, z' = z + 3.
    const float expected[16] = {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, -2, 1, 3, 1};
    for (int i = 0; i < 16; ++i)
        EXPECT_NEAR(m[i], expected[i], 1e-6f) << i;
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 2, 0, 4, -1, 1);
    expectDoubles({GL_PROJECTION_MATRIX, {1, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, -1, 0, -1, -1, 0, 1}});
    glMatrixMode(GL_TEXTURE);
    glScalef(2, 3, 4);
    expectDoubles({GL_TEXTURE_MATRIX, {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 0, 0, 0, 1}});
}

// GL 1.5 section 6.1.2: colours, normals, the depth range and clear depth map [-1, 1] to the integer
// range; Mesa truncates the product (measured values below).
TEST_F(StateTest, NormalizedValuesMapToTheFullIntegerRange) {
    glColor4f(0.5f, -1.0f, 1.0f, 0.25f);
    GLint color[4];
    glGetIntegerv(GL_CURRENT_COLOR, color);
    EXPECT_EQ(color[0], 1073741823);
    EXPECT_EQ(color[1], -2147483647);
    EXPECT_EQ(color[2], 2147483647);
    EXPECT_EQ(color[3], 536870911);
    glNormal3f(0.5f, -1.0f, 0.3f);
    GLint normal[3];
    glGetIntegerv(GL_CURRENT_NORMAL, normal);
    EXPECT_EQ(normal[2], 644245119);
    glDepthRange(0.25, 0.75);
    GLint range[2];
    glGetIntegerv(GL_DEPTH_RANGE, range);
    EXPECT_EQ(range[0], 536870911);
    EXPECT_EQ(range[1], 1610612735);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glGetIntegerv(GL_COLOR_CLEAR_VALUE, color);
    EXPECT_EQ(color[0], 429496735);
    glClearDepth(1.0 / 3.0);
    GLint depth;
    glGetIntegerv(GL_DEPTH_CLEAR_VALUE, &depth);
    EXPECT_EQ(depth, 715827882);
}

TEST_F(StateTest, FloatsRoundToNearestAsIntegers) {
    GLint value;
    glPointSize(2.5f);
    glGetIntegerv(GL_POINT_SIZE, &value);
    EXPECT_EQ(value, 3);
    glLineWidth(1.49f);
    glGetIntegerv(GL_LINE_WIDTH, &value);
    EXPECT_EQ(value, 1);
    glPolygonOffset(1.5f, -2.5f);
    glGetIntegerv(GL_POLYGON_OFFSET_UNITS, &value);
    EXPECT_EQ(value, -3);
    glTexCoord4f(0.5f, 1.5f, -1.5f, 3.49f);
    GLint coords[4];
    glGetIntegerv(GL_CURRENT_TEXTURE_COORDS, coords);
    EXPECT_EQ(coords[0], 1);
    EXPECT_EQ(coords[1], 2);
    EXPECT_EQ(coords[2], -2);
    EXPECT_EQ(coords[3], 3);
    glTranslatef(2.6f, 0, 0);
    GLint matrix[16];
    glGetIntegerv(GL_MODELVIEW_MATRIX, matrix);
    EXPECT_EQ(matrix[0], 1);
    EXPECT_EQ(matrix[12], 3);
}

TEST_F(StateTest, BooleanConversions) {
    GLboolean flag;
    glPointSize(0.3f);
    glGetBooleanv(GL_POINT_SIZE, &flag);
    EXPECT_EQ(flag, GL_TRUE);
    glColor4f(0, 0.5f, -1, 0);
    GLboolean color[4];
    glGetBooleanv(GL_CURRENT_COLOR, color);
    EXPECT_EQ(color[0], GL_FALSE);
    EXPECT_EQ(color[1], GL_TRUE);
    EXPECT_EQ(color[2], GL_TRUE);
    EXPECT_EQ(color[3], GL_FALSE);
    glGetBooleanv(GL_DEPTH_FUNC, &flag);
    EXPECT_EQ(flag, GL_TRUE);
    GLfloat asFloat;
    GLint asInt;
    glEnable(GL_CULL_FACE);
    glGetFloatv(GL_CULL_FACE, &asFloat);
    glGetIntegerv(GL_CULL_FACE, &asInt);
    EXPECT_EQ(asFloat, 1.0f);
    EXPECT_EQ(asInt, 1);
}

TEST_F(StateTest, IntegersConvertExactlyAndSaturate) {
    GLfloat asFloat;
    glGetFloatv(GL_DEPTH_FUNC, &asFloat);
    EXPECT_EQ(asFloat, float(GL_LESS));
    glStencilMask(0xFFFFFFFFu);
    GLint asInt;
    glGetIntegerv(GL_STENCIL_WRITEMASK, &asInt);
    EXPECT_EQ(asInt, INT_MAX); // Mesa 22: 2147483647
    GLdouble asDouble;
    glGetDoublev(GL_STENCIL_WRITEMASK, &asDouble);
    EXPECT_EQ(asDouble, 4294967295.0);
}

TEST_F(StateTest, RgbSurfaceHasNoAlphaBits) {
    makeContext(OSMESA_RGB, 16, 0);
    expectDoubles({GL_ALPHA_BITS, {0}});
    expectDoubles({GL_RED_BITS, {8}});
    expectDoubles({GL_DEPTH_BITS, {16}});
    expectDoubles({GL_STENCIL_BITS, {0}});
}

TEST_F(StateTest, UnknownPnameIsInvalidEnumAndWritesNothing) {
    GLint value = 77;
    glGetIntegerv(0x1234, &value);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(value, 77);
    GLfloat asFloat = 7.0f;
    glGetFloatv(GL_TEXTURE_ENV, &asFloat);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(StateTest, InsideBeginEndIsInvalidOperation) {
    GLint value = 77;
    glBegin(GL_POINTS);
    glGetIntegerv(GL_VIEWPORT, &value);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(value, 77);
}

TEST_F(StateTest, NullParamsDoNotCrash) {
    glGetBooleanv(GL_VIEWPORT, nullptr);
    glGetIntegerv(GL_MODELVIEW_MATRIX, nullptr);
    glGetFloatv(GL_CURRENT_COLOR, nullptr);
    glGetDoublev(GL_DEPTH_RANGE, nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// Our extensions' state is queryable like the rest (GL_WIN_phong_shading, GL_SWGL_reflection_specular).
TEST_F(StateTest, ExtensionStateRoundTrips) {
    GLint value = 0;
    glGetIntegerv(GL_LIGHT_MODEL_SPECULAR_MODEL_SWGL, &value);
    EXPECT_EQ(value, GLint(GL_HALF_VECTOR_SWGL));
    glLightModeli(GL_LIGHT_MODEL_SPECULAR_MODEL_SWGL, GL_REFLECTION_VECTOR_SWGL);
    glGetIntegerv(GL_LIGHT_MODEL_SPECULAR_MODEL_SWGL, &value);
    EXPECT_EQ(value, GLint(GL_REFLECTION_VECTOR_SWGL));
    glGetIntegerv(GL_PHONG_HINT_WIN, &value);
    EXPECT_EQ(value, GLint(GL_DONT_CARE));
    glHint(GL_PHONG_HINT_WIN, GL_NICEST);
    glGetIntegerv(GL_PHONG_HINT_WIN, &value);
    EXPECT_EQ(value, GLint(GL_NICEST));
    glShadeModel(GL_PHONG_WIN);
    glGetIntegerv(GL_SHADE_MODEL, &value);
    EXPECT_EQ(value, GLint(GL_PHONG_WIN));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

} // namespace
} // namespace swgl::test
