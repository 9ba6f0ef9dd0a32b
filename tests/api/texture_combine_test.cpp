// GL_COMBINE's parameters through glTexEnv and glGetTexEnv (GL 1.5 section 3.8.13, table 6.19): the
// defaults, what each pname accepts, the errors, display lists and glPushAttrib(GL_TEXTURE_BIT), and one
// fragment of each function computed by hand from the spec's formulas.
#include "gl_context_fixture.h"

#include <GL/glext.h>

#include <string>

namespace {

using swgl::test::GlContextTest;

class TextureCombineTest : public GlContextTest {
  protected:
    GLint envInt(GLenum pname) {
        GLint value = -1;
        glGetTexEnviv(GL_TEXTURE_ENV, pname, &value);
        return value;
    }
    float envFloat(GLenum pname) {
        GLfloat value = -1;
        glGetTexEnvfv(GL_TEXTURE_ENV, pname, &value);
        return value;
    }
    // One pixel: a 1x1 texture of `texel`, primary colour `primary`, under the current environment.
    std::vector<uint8_t> shadePixel(const uint8_t texel[4], const float primary[4]) {
        GLuint texture = 0;
        glGenTextures(1, &texture);
        glBindTexture(GL_TEXTURE_2D, texture);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
        glEnable(GL_TEXTURE_2D);
        glColor4fv(primary);
        glRecti(-1, -1, 1, 1);
        std::vector<uint8_t> pixel(4);
        glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.data());
        glDeleteTextures(1, &texture);
        return pixel;
    }
};

TEST_F(TextureCombineTest, DefaultsAreTheSpecsTable) {
    EXPECT_EQ(envInt(GL_COMBINE_RGB), GL_MODULATE);
    EXPECT_EQ(envInt(GL_COMBINE_ALPHA), GL_MODULATE);
    const GLenum sources[] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
    const GLenum rgbSourceNames[] = {GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB};
    const GLenum alphaSourceNames[] = {GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA};
    const GLenum rgbOperandNames[] = {GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB};
    const GLenum alphaOperandNames[] = {GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA};
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(envInt(rgbSourceNames[i]), GLint(sources[i]));
        EXPECT_EQ(envInt(alphaSourceNames[i]), GLint(sources[i]));
        EXPECT_EQ(envInt(rgbOperandNames[i]), i < 2 ? GL_SRC_COLOR : GL_SRC_ALPHA);
        EXPECT_EQ(envInt(alphaOperandNames[i]), GL_SRC_ALPHA);
    }
    EXPECT_EQ(envFloat(GL_RGB_SCALE), 1.0f);
    EXPECT_EQ(envFloat(GL_ALPHA_SCALE), 1.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(TextureCombineTest, EachPnameTakesItsValuesAndRejectsOthersLeavingTheState) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    EXPECT_EQ(envInt(GL_TEXTURE_ENV_MODE), GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA);
    EXPECT_EQ(envInt(GL_COMBINE_RGB), GL_DOT3_RGBA);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGBA); // the dot products are RGB functions only
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(envInt(GL_COMBINE_ALPHA), GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_TEXTURE0); // the crossbar's name for the only unit
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(envInt(GL_SOURCE1_ALPHA), GL_PRIMARY_COLOR);
    EXPECT_EQ(envInt(GL_SOURCE2_RGB), GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE1); // no second unit
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR); // alpha operands read alpha only
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_ONE_MINUS_SRC_COLOR);
    EXPECT_EQ(envInt(GL_OPERAND2_RGB), GL_ONE_MINUS_SRC_COLOR);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 3.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    EXPECT_EQ(envFloat(GL_RGB_SCALE), 4.0f);
    EXPECT_EQ(envFloat(GL_ALPHA_SCALE), 1.0f);
}

TEST_F(TextureCombineTest, DisplayListsAndTheTextureAttributeGroupCarryTheCombineState) {
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_SUBTRACT);
    glEndList();
    EXPECT_EQ(envInt(GL_COMBINE_RGB), GL_MODULATE);
    glCallList(list);
    EXPECT_EQ(envInt(GL_COMBINE_RGB), GL_SUBTRACT);
    glPushAttrib(GL_TEXTURE_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD_SIGNED);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2.0f);
    glPopAttrib();
    EXPECT_EQ(envInt(GL_COMBINE_RGB), GL_SUBTRACT);
    EXPECT_EQ(envFloat(GL_ALPHA_SCALE), 1.0f);
}

TEST_F(TextureCombineTest, FunctionsComputeTheSpecsFormulas) {
    const uint8_t texel[4] = {204, 51, 153, 102}; // 0.8, 0.2, 0.6, 0.4
    const float primary[4] = {0.4f, 0.6f, 1.0f, 0.8f};
    const float constant[4] = {0.2f, 0.4f, 0.6f, 0.6f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
    // SUBTRACT: texture - primary, clamped at 0; alpha MODULATE 0.4 * 0.8.
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_SUBTRACT);
    EXPECT_EQ(shadePixel(texel, primary), (std::vector<uint8_t>{102, 0, 0, 82}));
    // INTERPOLATE: texture * constant alpha + primary * (1 - constant alpha), scaled by 2.
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    EXPECT_EQ(shadePixel(texel, primary), (std::vector<uint8_t>{255, 184, 255, 82})); // 1.28, 0.72, 1.52
    // DOT3_RGBA: 4 ((0.8-0.5)(0.4-0.5) + (0.2-0.5)(0.6-0.5) + (0.6-0.5)(1.0-0.5)) = -0.04 -> 0 everywhere.
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA);
    EXPECT_EQ(shadePixel(texel, primary), (std::vector<uint8_t>{0, 0, 0, 0}));
    // ONE_MINUS_SRC_COLOR on the texture with ADD: (1 - texture) + primary.
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_COLOR);
    EXPECT_EQ(shadePixel(texel, primary), (std::vector<uint8_t>{153, 255, 255, 82}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(TextureCombineTest, ExtensionStringNamesTheEnvironmentsAndNotEXTDot3) {
    const std::string extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    for (const char* name :
         {"GL_ARB_texture_env_add ", "GL_ARB_texture_env_combine ", "GL_ARB_texture_env_dot3 ",
          "GL_EXT_texture_env_add ", "GL_EXT_texture_env_combine "})
        EXPECT_NE(extensions.find(name), std::string::npos) << name;
    EXPECT_EQ(extensions.find("GL_EXT_texture_env_dot3"), std::string::npos);
}

TEST_F(TextureCombineTest, WrapRIsEveryTexturesStateSinceGL12) {
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    GLint wrap = 0;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, &wrap);
    EXPECT_EQ(wrap, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, &wrap);
    EXPECT_EQ(wrap, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, GL_LINEAR);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glDeleteTextures(1, &texture);
}

// Section 3.8.8: the border colour is converted like a texel of the base format, so an RGB texture's
// border is opaque and a luminance texture's border grey (piglit texwrap bordercolor).
TEST_F(TextureCombineTest, BorderColourTakesTheTexturesBaseFormat) {
    const float border[4] = {0.2f, 0.6f, 1.0f, 0.4f};
    const uint8_t texel[4] = {0, 0, 0, 0};
    const float white[4] = {1, 1, 1, 1};
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    const struct {
        GLenum internalFormat;
        std::vector<uint8_t> expected;
    } cases[] = {{GL_RGB, {51, 153, 255, 255}},
                 {GL_LUMINANCE, {51, 51, 51, 255}},
                 {GL_ALPHA, {255, 255, 255, 102}},
                 {GL_RGBA, {51, 153, 255, 102}}};
    for (const auto& c : cases) {
        glTexImage2D(GL_TEXTURE_2D, 0, c.internalFormat, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
        glColor4fv(white);
        glBegin(GL_QUADS); // texture coordinates far outside [0, 1]: every fragment samples the border
        glTexCoord2f(5, 5), glVertex2f(-1, -1), glVertex2f(1, -1), glVertex2f(1, 1), glVertex2f(-1, 1);
        glEnd();
        std::vector<uint8_t> pixel(4);
        glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.data());
        EXPECT_EQ(pixel, c.expected) << std::hex << c.internalFormat;
    }
    glDeleteTextures(1, &texture);
}

} // namespace
