// GL 1.4 blending state (section 4.1.7) and its EXT names: the blend colour, equations and separate
// functions through glGet, errors, display lists and glPushAttrib(GL_COLOR_BUFFER_BIT), and the
// pixels of the equations. Expected values were read from Mesa 22's OSMesa (llvmpipe) with the same
// calls.
#include "gl_context_fixture.h"

#include <GL/glext.h>

#include <array>
#include <cstring>
#include <string>

namespace {

using BlendTest = swgl::test::SquareGlContextTest<4>;

std::array<float, 4> blendColor() {
    std::array<float, 4> value{};
    glGetFloatv(GL_BLEND_COLOR, value.data());
    return value;
}

GLint integer(GLenum pname) {
    GLint value = -1;
    glGetIntegerv(pname, &value);
    return value;
}

TEST_F(BlendTest, BlendColorIsClampedWhenSpecified) {
    glBlendColor(2.0f, -1.0f, 0.5f, 0.25f);
    EXPECT_EQ(blendColor(), (std::array<float, 4>{1.0f, 0.0f, 0.5f, 0.25f}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(BlendTest, SeparateEquationsReadBackAsRgbAndAlpha) {
    glBlendEquationSeparate(GL_MIN, GL_MAX);
    EXPECT_EQ(integer(GL_BLEND_EQUATION_RGB), GL_MIN);
    EXPECT_EQ(integer(GL_BLEND_EQUATION), GL_MIN); // the same pname as _RGB
    EXPECT_EQ(integer(GL_BLEND_EQUATION_ALPHA), GL_MAX);
}

TEST_F(BlendTest, BadEquationsAndFactorsAreInvalidEnumAndChangeNothing) {
    glBlendEquation(GL_FUNC_SUBTRACT);
    glBlendEquation(GL_LOGIC_OP); // GL 1.1's blend-as-logic-op equation is not a GL 1.4 equation
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glBlendEquationSeparate(GL_MIN, GL_FUNC_ADD + 7);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(integer(GL_BLEND_EQUATION), GL_FUNC_SUBTRACT);
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, 0x1234);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(integer(GL_BLEND_DST_ALPHA), GL_ZERO);
}

TEST_F(BlendTest, SettersInsideBeginEndAreInvalidOperation) {
    glBegin(GL_TRIANGLES);
    glBlendColor(1, 1, 1, 1);
    glBlendEquation(GL_MAX);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(blendColor(), (std::array<float, 4>{0, 0, 0, 0}));
    EXPECT_EQ(integer(GL_BLEND_EQUATION), GL_FUNC_ADD);
}

TEST_F(BlendTest, DisplayListsRecordTheBlendStateAndSetItWhenCalled) {
    glBlendColor(0.1f, 0.2f, 0.3f, 0.4f);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBlendColor(0.9f, 0.8f, 0.7f, 0.6f);
    glBlendEquation(GL_FUNC_SUBTRACT);
    glBlendFuncSeparate(GL_ZERO, GL_ONE, GL_DST_COLOR, GL_SRC_COLOR);
    glEndList();
    EXPECT_EQ(blendColor()[0], 0.1f);
    EXPECT_EQ(integer(GL_BLEND_EQUATION), GL_FUNC_ADD);
    glCallList(list);
    EXPECT_EQ(blendColor(), (std::array<float, 4>{0.9f, 0.8f, 0.7f, 0.6f}));
    EXPECT_EQ(integer(GL_BLEND_EQUATION), GL_FUNC_SUBTRACT);
    EXPECT_EQ(integer(GL_BLEND_SRC_RGB), GL_ZERO);
    EXPECT_EQ(integer(GL_BLEND_DST_RGB), GL_ONE);
    EXPECT_EQ(integer(GL_BLEND_SRC_ALPHA), GL_DST_COLOR);
    EXPECT_EQ(integer(GL_BLEND_DST_ALPHA), GL_SRC_COLOR);
}

TEST_F(BlendTest, ColorBufferBitSavesColourEquationsAndFunctions) {
    glBlendColor(0.9f, 0.8f, 0.7f, 0.6f);
    glBlendEquationSeparate(GL_FUNC_REVERSE_SUBTRACT, GL_MIN);
    glBlendFuncSeparate(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA, GL_CONSTANT_ALPHA, GL_ONE);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glBlendColor(0, 0, 0, 0);
    glBlendEquation(GL_MAX);
    glBlendFunc(GL_ONE, GL_ZERO);
    glPopAttrib();
    EXPECT_EQ(blendColor(), (std::array<float, 4>{0.9f, 0.8f, 0.7f, 0.6f}));
    EXPECT_EQ(integer(GL_BLEND_EQUATION_RGB), GL_FUNC_REVERSE_SUBTRACT);
    EXPECT_EQ(integer(GL_BLEND_EQUATION_ALPHA), GL_MIN);
    EXPECT_EQ(integer(GL_BLEND_SRC_RGB), GL_CONSTANT_COLOR);
    EXPECT_EQ(integer(GL_BLEND_DST_RGB), GL_ONE_MINUS_CONSTANT_ALPHA);
    EXPECT_EQ(integer(GL_BLEND_SRC_ALPHA), GL_CONSTANT_ALPHA);
    EXPECT_EQ(integer(GL_BLEND_DST_ALPHA), GL_ONE);
}

TEST_F(BlendTest, ExtNamesResolveAndSetTheSameState) {
    using BlendColorFn = void (*)(GLfloat, GLfloat, GLfloat, GLfloat);
    using EquationFn = void (*)(GLenum);
    using FuncSeparateFn = void (*)(GLenum, GLenum, GLenum, GLenum);
    auto color = reinterpret_cast<BlendColorFn>(OSMesaGetProcAddress("glBlendColorEXT"));
    auto equation = reinterpret_cast<EquationFn>(OSMesaGetProcAddress("glBlendEquationEXT"));
    auto funcSeparate = reinterpret_cast<FuncSeparateFn>(OSMesaGetProcAddress("glBlendFuncSeparateEXT"));
    ASSERT_TRUE(color && equation && funcSeparate);
    color(0.5f, 0.25f, 0.0f, 1.0f);
    equation(GL_MAX);
    funcSeparate(GL_SRC_ALPHA, GL_ONE, GL_ZERO, GL_DST_ALPHA);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(blendColor(), (std::array<float, 4>{0.5f, 0.25f, 0.0f, 1.0f}));
    EXPECT_EQ(integer(GL_BLEND_EQUATION), GL_MAX);
    EXPECT_EQ(integer(GL_BLEND_DST_ALPHA), GL_DST_ALPHA);
}

TEST_F(BlendTest, ExtensionStringNamesTheBlendExtensions) {
    const std::string extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    for (const char* name : {"GL_EXT_blend_color ", "GL_EXT_blend_minmax ", "GL_EXT_blend_subtract ",
                             "GL_EXT_blend_func_separate "})
        EXPECT_NE(extensions.find(name), std::string::npos) << name;
}

// One pixel: destination (204, 51, 128, 153) under source (102, 153, 128, 76) as unorm8 (Mesa's
// interpolated 0.3 alpha is 76).
std::array<uint8_t, 4> blendOnePixel(GLenum equation, GLenum src, GLenum dst) {
    glDisable(GL_BLEND);
    glClearColor(0.8f, 0.2f, 0.5f, 0.6f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendEquation(equation);
    glBlendFunc(src, dst);
    glBlendColor(0.25f, 0.5f, 0.75f, 1.0f);
    glColor4f(0.4f, 0.6f, 0.5f, 0.3f);
    glRectf(-1, -1, 1, 1);
    std::array<uint8_t, 4> pixel{};
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.data());
    return pixel;
}

TEST_F(BlendTest, EquationsGiveMesasBytes) {
    using Pixel = std::array<uint8_t, 4>;
    EXPECT_EQ(blendOnePixel(GL_MIN, GL_ZERO, GL_ZERO), (Pixel{102, 51, 128, 76}));
    EXPECT_EQ(blendOnePixel(GL_MAX, GL_ZERO, GL_ZERO), (Pixel{204, 153, 128, 153}));
    EXPECT_EQ(blendOnePixel(GL_FUNC_SUBTRACT, GL_ONE, GL_SRC_ALPHA), (Pixel{41, 138, 90, 30}));
    EXPECT_EQ(blendOnePixel(GL_FUNC_REVERSE_SUBTRACT, GL_ONE, GL_ONE), (Pixel{102, 0, 0, 77}));
    EXPECT_EQ(blendOnePixel(GL_FUNC_ADD, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA),
              (Pixel{26, 77, 96, 76}));
}

} // namespace
