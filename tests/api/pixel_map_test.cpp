// glPixelMap / glGetPixelMap (GL 1.5 sections 3.6.3, 6.1.3) and the table lookups of the pixel
// transfer (3.6.5) through the exported API. Expected values are Mesa 22's (measured on
// libOSMesa.so.8) unless a comment says otherwise.
#include "gl_context_fixture.h"

#include <GL/glext.h>

#include <array>

namespace {

using PixelMapApi = swgl::test::GlContextTest;

GLint integer(GLenum pname) {
    GLint value = -1;
    glGetIntegerv(pname, &value);
    return value;
}

const float kRed4[4] = {0.1f, 0.4f, 0.6f, 0.9f};

TEST_F(PixelMapApi, DefaultsAndLimits) {
    EXPECT_EQ(integer(GL_MAX_PIXEL_MAP_TABLE), 256);
    for (GLenum size = GL_PIXEL_MAP_I_TO_I_SIZE; size <= GL_PIXEL_MAP_A_TO_A_SIZE; ++size)
        EXPECT_EQ(integer(size), 1) << size;
    float value = -1;
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, &value);
    EXPECT_EQ(value, 0.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(PixelMapApi, StoresClampedColoursRoundedStencilAndRawIndices) {
    const float colors[3] = {-0.5f, 0.3f, 2.0f};
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, colors); // colour maps need no power of two
    EXPECT_EQ(integer(GL_PIXEL_MAP_R_TO_R_SIZE), 3);
    float out[3] = {};
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, out);
    EXPECT_EQ(out[0], 0.0f);
    EXPECT_EQ(out[1], 0.3f);
    EXPECT_EQ(out[2], 1.0f);
    GLushort shorts[3] = {};
    glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R, shorts);
    EXPECT_EQ(shorts[1], 19660); // truncated
    GLuint ints[3] = {};
    glGetPixelMapuiv(GL_PIXEL_MAP_R_TO_R, ints);
    EXPECT_EQ(ints[1], 1288490239u);
    EXPECT_EQ(ints[2], 4294967295u);

    const float indices[2] = {3.6f, -2.4f};
    glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 2, indices);
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 2, indices);
    glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I, out);
    EXPECT_EQ(out[0], 3.6f);
    EXPECT_EQ(out[1], -2.4f);
    glGetPixelMapfv(GL_PIXEL_MAP_S_TO_S, out);
    EXPECT_EQ(out[0], 4.0f);
    EXPECT_EQ(out[1], -2.0f);
    glGetPixelMapusv(GL_PIXEL_MAP_I_TO_I, shorts);
    EXPECT_EQ(shorts[0], 3);
    EXPECT_EQ(shorts[1], 0);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(PixelMapApi, IntegerValuesConvertByTable2_9ForColourMapsOnly) {
    const GLuint ints[2] = {7, 0xFFFFFFFFu};
    glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 2, ints);
    glPixelMapuiv(GL_PIXEL_MAP_G_TO_G, 2, ints);
    const GLushort shorts[2] = {7, 0x8000};
    glPixelMapusv(GL_PIXEL_MAP_B_TO_B, 2, shorts);
    glPixelMapusv(GL_PIXEL_MAP_S_TO_S, 2, shorts);
    float out[2] = {};
    glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I, out);
    EXPECT_EQ(out[0], 7.0f);
    glGetPixelMapfv(GL_PIXEL_MAP_G_TO_G, out);
    EXPECT_FLOAT_EQ(out[0], 7.0f / 4294967295.0f);
    EXPECT_EQ(out[1], 1.0f);
    glGetPixelMapfv(GL_PIXEL_MAP_B_TO_B, out);
    EXPECT_FLOAT_EQ(out[1], 32768.0f / 65535.0f);
    glGetPixelMapfv(GL_PIXEL_MAP_S_TO_S, out);
    EXPECT_EQ(out[1], 32768.0f);
    GLuint back[2] = {};
    glGetPixelMapuiv(GL_PIXEL_MAP_B_TO_B, back);
    EXPECT_EQ(back[0], 458758u);
    EXPECT_EQ(back[1], 2147516415u);
}

TEST_F(PixelMapApi, ErrorsLeaveTheMapsAlone) {
    const float values[4] = {0.5f, 0.5f, 0.5f, 0.5f};
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, values);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE)); // indexed maps need a power of two
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 3, values);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, values);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, values);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glPixelMapfv(0x1234, 0, values);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE)); // the size is checked first
    glPixelMapfv(0x1234, 2, values);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    float out = -1;
    glGetPixelMapfv(GL_TEXTURE_2D, &out);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glBegin(GL_POINTS);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, values);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    for (GLenum size = GL_PIXEL_MAP_I_TO_I_SIZE; size <= GL_PIXEL_MAP_A_TO_A_SIZE; ++size)
        EXPECT_EQ(integer(size), 1) << size;
}

TEST_F(PixelMapApi, DisplayListsCopyTheValuesAndPixelModeBitRestoresThem) {
    float values[2] = {0.25f, 0.75f};
    glNewList(1, GL_COMPILE);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, values);
    glEndList();
    values[0] = 1.0f;
    EXPECT_EQ(integer(GL_PIXEL_MAP_A_TO_A_SIZE), 1); // compiled, not executed
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glCallList(1);
    float out[2] = {};
    glGetPixelMapfv(GL_PIXEL_MAP_A_TO_A, out);
    EXPECT_EQ(out[0], 0.25f);
    EXPECT_EQ(out[1], 0.75f);
    glPopAttrib();
    EXPECT_EQ(integer(GL_PIXEL_MAP_A_TO_A_SIZE), 1);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// Mesa's glReadPixels takes entry round-half-even(c * (size - 1)) and rounds the mapped float to
// bytes half to even: 0.2 picks entry 1 of 4 (0.4 -> 102), 0.9 reads 230, 0.3 reads 76.
TEST_F(PixelMapApi, ReadPixelsAppliesTheColourMaps) {
    const float green[4] = {0.9f, 0.6f, 0.4f, 0.1f}, blue[4] = {0.15f, 0.35f, 0.65f, 0.85f};
    const float alpha[4] = {0.05f, 0.3f, 0.7f, 0.95f};
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, kRed4);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 4, green);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 4, blue);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 4, alpha);
    const uint8_t source[8] = {51, 51, 51, 51, 255, 170, 85, 0};
    glRasterPos2i(-1, -1);
    glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, source);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    uint8_t read[8] = {};
    glReadPixels(0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, read);
    const uint8_t expected[8] = {102, 153, 89, 76, 230, 102, 89, 13};
    for (int i = 0; i < 8; ++i)
        EXPECT_EQ(read[i], expected[i]) << i;
}

TEST_F(PixelMapApi, ReadPixelsAppliesTheStencilMapMaskingTheIndex) {
    const float stencil[4] = {3.6f, 10, 20, 300};
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 4, stencil);
    const uint8_t indices[3] = {0, 3, 6};
    glRasterPos2i(-1, -1);
    glDrawPixels(3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, indices);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    uint8_t read[3] = {};
    glReadPixels(0, 0, 3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, read);
    EXPECT_EQ(read[0], 4);
    EXPECT_EQ(read[1], 44); // 300, low 8 bits
    EXPECT_EQ(read[2], 20); // 6 & 3 = 2
}

// Mesa's glDrawPixels: red and green from a 256-texel table (entry floor(c * 256) * size / 256);
// 0.2 picks entry 0 here, where glReadPixels picks 1.
TEST_F(PixelMapApi, DrawPixelsLooksRedAndGreenUpAsMesaDoes) {
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, kRed4);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 4, kRed4);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    const uint8_t source[8] = {51, 255, 0, 255, 128, 100, 0, 255};
    glRasterPos2i(-1, -1);
    glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, source);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    uint8_t read[8] = {};
    glReadPixels(0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, read);
    EXPECT_EQ(read[0], 26);
    EXPECT_EQ(read[1], 230);
    EXPECT_EQ(read[4], 153);
    EXPECT_EQ(read[5], 102);
}

TEST_F(PixelMapApi, ColourIndexTexturesTakeTheIndexToColourMaps) {
    const float red[2] = {0, 1}, green[2] = {0, 0}, blue[2] = {1, 0}, alpha[2] = {1, 1};
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 2, red);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 2, green);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, blue);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 2, alpha);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const GLubyte bits = 0x80;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_COLOR_INDEX, GL_BITMAP, &bits);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glRectf(-1, -1, 1, 1);
    uint8_t read[4] = {};
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, read);
    EXPECT_EQ(read[0], 255);
    EXPECT_EQ(read[1], 0);
    EXPECT_EQ(read[2], 0);
    EXPECT_EQ(read[3], 255);
}

} // namespace
