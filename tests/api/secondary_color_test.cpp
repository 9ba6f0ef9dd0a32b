// GL 1.4 secondary colour and fog coordinate through the exported API (GL 1.5 sections 2.7, 2.8, 3.9,
// 3.10): current values, the two arrays and their queries, GL_COLOR_SUM, push/pop, display lists,
// errors, and the pixels they give. Expected pixels were measured on Mesa 22 OSMesa (llvmpipe).

#include "gl_context_fixture.h"

#include <GL/glext.h>

#include <array>
#include <cstring>

namespace {

using swgl::test::GlContextTest;

class SecondaryColorTest : public GlContextTest {
  protected:
    std::array<float, 4> floats(GLenum pname) {
        std::array<float, 4> values{-9, -9, -9, -9};
        glGetFloatv(pname, values.data());
        return values;
    }
    GLint integer(GLenum pname) {
        GLint value = -9;
        glGetIntegerv(pname, &value);
        return value;
    }
    void fullQuad() {
        glBegin(GL_QUADS);
        glVertex2f(-1, -1);
        glVertex2f(1, -1);
        glVertex2f(1, 1);
        glVertex2f(-1, 1);
        glEnd();
    }
    std::array<int, 4> pixel(int x, int y) {
        glFinish();
        const uint8_t* p = buffer_.data() + (y * kWidth + x) * 4;
        return {p[0], p[1], p[2], p[3]};
    }
};

using Rgba = std::array<float, 4>;
using Bytes = std::array<int, 4>;

TEST_F(SecondaryColorTest, CurrentSecondaryColorStartsBlackWithOpaqueAlpha) {
    EXPECT_EQ(floats(GL_CURRENT_SECONDARY_COLOR), (Rgba{0, 0, 0, 1}));
    glSecondaryColor3f(0.25f, 0.5f, 0.75f);
    EXPECT_EQ(floats(GL_CURRENT_SECONDARY_COLOR), (Rgba{0.25f, 0.5f, 0.75f, 1}));
    // Stored unclamped, like the current colour.
    glSecondaryColor3d(2.0, -1.0, 0.5);
    EXPECT_EQ(floats(GL_CURRENT_SECONDARY_COLOR), (Rgba{2, -1, 0.5f, 1}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(SecondaryColorTest, IntegerSecondaryColorsAreNormalised) {
    glSecondaryColor3ub(255, 0, 51);
    EXPECT_EQ(floats(GL_CURRENT_SECONDARY_COLOR), (Rgba{1, 0, 0.2f, 1}));
    const GLshort shorts[3] = {32767, -32768, 0};
    glSecondaryColor3sv(shorts);
    const Rgba fromShorts = floats(GL_CURRENT_SECONDARY_COLOR);
    EXPECT_FLOAT_EQ(fromShorts[0], 1.0f);
    EXPECT_FLOAT_EQ(fromShorts[1], -1.0f);
    EXPECT_NEAR(fromShorts[2], 1.0 / 65535.0, 1e-9);
    glSecondaryColor3usEXT(65535, 0, 65535);
    EXPECT_EQ(floats(GL_CURRENT_SECONDARY_COLOR), (Rgba{1, 0, 1, 1}));
    const GLuint uints[3] = {0, 0xFFFFFFFFu, 0};
    glSecondaryColor3uivEXT(uints);
    EXPECT_EQ(floats(GL_CURRENT_SECONDARY_COLOR), (Rgba{0, 1, 0, 1}));
    glSecondaryColor3b(127, -128, 127);
    EXPECT_EQ(floats(GL_CURRENT_SECONDARY_COLOR), (Rgba{1, -1, 1, 1}));
}

TEST_F(SecondaryColorTest, CurrentFogCoordinate) {
    EXPECT_EQ(floats(GL_CURRENT_FOG_COORDINATE)[0], 0.0f);
    glFogCoordf(-3.5f);
    EXPECT_EQ(floats(GL_CURRENT_FOG_COORDINATE)[0], -3.5f);
    const GLdouble coordinate = 7.25;
    glFogCoorddvEXT(&coordinate);
    EXPECT_EQ(floats(GL_CURRENT_FOG_COORDINATE)[0], 7.25f);
    glFogCoordfEXT(1.5f);
    EXPECT_EQ(floats(GL_CURRENT_FOG_COORDINATE)[0], 1.5f);
}

TEST_F(SecondaryColorTest, ColorSumEnable) {
    EXPECT_FALSE(glIsEnabled(GL_COLOR_SUM));
    glEnable(GL_COLOR_SUM);
    EXPECT_TRUE(glIsEnabled(GL_COLOR_SUM));
    GLboolean value = GL_FALSE;
    glGetBooleanv(GL_COLOR_SUM, &value);
    EXPECT_EQ(value, GL_TRUE);
    glDisable(GL_COLOR_SUM);
    EXPECT_FALSE(glIsEnabled(GL_COLOR_SUM));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(SecondaryColorTest, FogCoordinateSource) {
    EXPECT_EQ(integer(GL_FOG_COORDINATE_SOURCE), GL_FRAGMENT_DEPTH);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    EXPECT_EQ(integer(GL_FOG_COORDINATE_SOURCE), GL_FOG_COORDINATE);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(integer(GL_FOG_COORDINATE_SOURCE), GL_FOG_COORDINATE);
}

TEST_F(SecondaryColorTest, ArrayStateAndQueries) {
    EXPECT_FALSE(glIsEnabled(GL_SECONDARY_COLOR_ARRAY));
    EXPECT_FALSE(glIsEnabled(GL_FOG_COORDINATE_ARRAY));
    EXPECT_EQ(integer(GL_SECONDARY_COLOR_ARRAY_SIZE), 3);
    EXPECT_EQ(integer(GL_SECONDARY_COLOR_ARRAY_TYPE), GL_FLOAT);
    EXPECT_EQ(integer(GL_SECONDARY_COLOR_ARRAY_STRIDE), 0);
    EXPECT_EQ(integer(GL_FOG_COORDINATE_ARRAY_TYPE), GL_FLOAT);
    EXPECT_EQ(integer(GL_FOG_COORDINATE_ARRAY_STRIDE), 0);

    static const uint8_t colors[16] = {};
    static const double coordinates[4] = {};
    glSecondaryColorPointer(4, GL_UNSIGNED_BYTE, 8, colors); // size 4: Mesa 22 accepts it
    glFogCoordPointerEXT(GL_DOUBLE, 16, coordinates);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_TRUE(glIsEnabled(GL_SECONDARY_COLOR_ARRAY));
    EXPECT_TRUE(glIsEnabled(GL_FOG_COORDINATE_ARRAY));
    EXPECT_EQ(integer(GL_SECONDARY_COLOR_ARRAY_SIZE), 4);
    EXPECT_EQ(integer(GL_SECONDARY_COLOR_ARRAY_TYPE), GL_UNSIGNED_BYTE);
    EXPECT_EQ(integer(GL_SECONDARY_COLOR_ARRAY_STRIDE), 8);
    EXPECT_EQ(integer(GL_FOG_COORDINATE_ARRAY_TYPE), GL_DOUBLE);
    EXPECT_EQ(integer(GL_FOG_COORDINATE_ARRAY_STRIDE), 16);
    void* pointer = nullptr;
    glGetPointerv(GL_SECONDARY_COLOR_ARRAY_POINTER, &pointer);
    EXPECT_EQ(pointer, colors);
    glGetPointerv(GL_FOG_COORDINATE_ARRAY_POINTER, &pointer);
    EXPECT_EQ(pointer, coordinates);
    EXPECT_EQ(integer(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING), 0);
    EXPECT_EQ(integer(GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING), 0);
}

TEST_F(SecondaryColorTest, ArraysRecordTheBoundBuffer) {
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glSecondaryColorPointerEXT(3, GL_FLOAT, 0, reinterpret_cast<const void*>(12));
    glFogCoordPointer(GL_FLOAT, 0, reinterpret_cast<const void*>(4));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    EXPECT_EQ(integer(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING), GLint(buffer));
    EXPECT_EQ(integer(GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING), GLint(buffer));
    void* pointer = nullptr;
    glGetPointerv(GL_FOG_COORDINATE_ARRAY_POINTER, &pointer);
    EXPECT_EQ(pointer, reinterpret_cast<void*>(4));
}

TEST_F(SecondaryColorTest, PointerErrorsLeaveTheStateUnchanged) {
    static const float data[8] = {};
    glSecondaryColorPointer(3, GL_SHORT, 4, data);
    glSecondaryColorPointer(2, GL_FLOAT, 0, nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glSecondaryColorPointer(3, GL_FLOAT, -1, nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glSecondaryColorPointer(3, 0x1234, 0, nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(integer(GL_SECONDARY_COLOR_ARRAY_SIZE), 3);
    EXPECT_EQ(integer(GL_SECONDARY_COLOR_ARRAY_TYPE), GL_SHORT);
    EXPECT_EQ(integer(GL_SECONDARY_COLOR_ARRAY_STRIDE), 4);

    glFogCoordPointer(GL_FLOAT, 4, data);
    glFogCoordPointer(GL_INT, 0, nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glFogCoordPointer(GL_FLOAT, -2, nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    EXPECT_EQ(integer(GL_FOG_COORDINATE_ARRAY_STRIDE), 4);
    void* pointer = nullptr;
    glGetPointerv(GL_FOG_COORDINATE_ARRAY_POINTER, &pointer);
    EXPECT_EQ(pointer, data);

    glBegin(GL_POINTS);
    glFogCoordPointer(GL_FLOAT, 0, nullptr);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}

TEST_F(SecondaryColorTest, CurrentBitSavesSecondaryColorAndFogCoordinate) {
    glSecondaryColor3f(0.1f, 0.2f, 0.3f);
    glFogCoordf(4);
    glPushAttrib(GL_CURRENT_BIT);
    glSecondaryColor3f(0.9f, 0.9f, 0.9f);
    glFogCoordf(-1);
    glPopAttrib();
    EXPECT_EQ(floats(GL_CURRENT_SECONDARY_COLOR), (Rgba{0.1f, 0.2f, 0.3f, 1}));
    EXPECT_EQ(floats(GL_CURRENT_FOG_COORDINATE)[0], 4.0f);
}

// GL 1.5 table 6.11 puts GL_COLOR_SUM in the fog and enable groups. (Mesa 22 restores it with
// neither bit, measured; swgl follows the specification here.)
TEST_F(SecondaryColorTest, FogAndEnableBitsSaveColorSum) {
    for (GLbitfield bit : {GLbitfield(GL_FOG_BIT), GLbitfield(GL_ENABLE_BIT)}) {
        glEnable(GL_COLOR_SUM);
        glPushAttrib(bit);
        glDisable(GL_COLOR_SUM);
        glPopAttrib();
        EXPECT_TRUE(glIsEnabled(GL_COLOR_SUM)) << bit;
    }
    glPushAttrib(GL_LIGHTING_BIT);
    glDisable(GL_COLOR_SUM);
    glPopAttrib();
    EXPECT_FALSE(glIsEnabled(GL_COLOR_SUM));
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glPushAttrib(GL_FOG_BIT);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    glPopAttrib();
    EXPECT_EQ(integer(GL_FOG_COORDINATE_SOURCE), GL_FOG_COORDINATE);
}

TEST_F(SecondaryColorTest, ClientVertexArrayBitSavesTheArrays) {
    static const float data[4] = {};
    glSecondaryColorPointer(3, GL_FLOAT, 12, data);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glSecondaryColorPointer(4, GL_BYTE, 0, nullptr);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);
    glPopClientAttrib();
    EXPECT_EQ(integer(GL_SECONDARY_COLOR_ARRAY_SIZE), 3);
    EXPECT_EQ(integer(GL_SECONDARY_COLOR_ARRAY_STRIDE), 12);
    EXPECT_FALSE(glIsEnabled(GL_SECONDARY_COLOR_ARRAY));
    EXPECT_TRUE(glIsEnabled(GL_FOG_COORDINATE_ARRAY));
}

TEST_F(SecondaryColorTest, InterleavedArraysKeepTheNewArrays) {
    static const float data[24] = {};
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    glInterleavedArrays(GL_C3F_V3F, 0, data);
    // Mesa 22 leaves both enabled (measured).
    EXPECT_TRUE(glIsEnabled(GL_SECONDARY_COLOR_ARRAY));
    EXPECT_TRUE(glIsEnabled(GL_FOG_COORDINATE_ARRAY));
}

TEST_F(SecondaryColorTest, CommandsAreCompiledIntoLists) {
    glNewList(1, GL_COMPILE);
    glSecondaryColor3f(0.5f, 0.25f, 0.125f);
    glFogCoordd(3);
    glEnable(GL_COLOR_SUM);
    glEndList();
    EXPECT_EQ(floats(GL_CURRENT_SECONDARY_COLOR), (Rgba{0, 0, 0, 1}));
    EXPECT_EQ(floats(GL_CURRENT_FOG_COORDINATE)[0], 0.0f);
    EXPECT_FALSE(glIsEnabled(GL_COLOR_SUM));
    glCallList(1);
    EXPECT_EQ(floats(GL_CURRENT_SECONDARY_COLOR), (Rgba{0.5f, 0.25f, 0.125f, 1}));
    EXPECT_EQ(floats(GL_CURRENT_FOG_COORDINATE)[0], 3.0f);
    EXPECT_TRUE(glIsEnabled(GL_COLOR_SUM));
}

TEST_F(SecondaryColorTest, ArrayElementSetsTheCurrentValues) {
    static const GLubyte colors[6] = {255, 0, 0, 0, 255, 51};
    static const float coordinates[2] = {2.5f, -6.0f};
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, colors);
    glFogCoordPointer(GL_FLOAT, 0, coordinates);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    glArrayElement(1);
    EXPECT_EQ(floats(GL_CURRENT_SECONDARY_COLOR), (Rgba{0, 1, 0.2f, 1}));
    EXPECT_EQ(floats(GL_CURRENT_FOG_COORDINATE)[0], -6.0f);
}

TEST_F(SecondaryColorTest, ExtensionsAreListed) {
    const char* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    ASSERT_NE(extensions, nullptr);
    EXPECT_NE(std::strstr(extensions, "GL_EXT_secondary_color "), nullptr);
    EXPECT_NE(std::strstr(extensions, "GL_EXT_fog_coord "), nullptr);
}

// --- pixels (Mesa 22 llvmpipe values) ---

TEST_F(SecondaryColorTest, UnlitColorSumAddsTheSecondaryRgbOnlyWhenEnabled) {
    glColor4f(0.2f, 0.3f, 0.4f, 0.5f);
    glSecondaryColor3f(0.5f, 0.25f, 0.125f);
    fullQuad();
    EXPECT_EQ(pixel(8, 8), (Bytes{51, 76, 102, 128}));
    glEnable(GL_COLOR_SUM);
    fullQuad();
    EXPECT_EQ(pixel(8, 8), (Bytes{178, 140, 134, 128}));
    glSecondaryColor3f(-0.1f, 0.5f, 0.5f); // clamped to [0, 1] before the sum
    fullQuad();
    EXPECT_EQ(pixel(8, 8), (Bytes{51, 204, 230, 128}));
    glSecondaryColor3f(0.9f, 0.9f, 0.9f);
    fullQuad();
    EXPECT_EQ(pixel(8, 8), (Bytes{255, 255, 255, 128}));
}

TEST_F(SecondaryColorTest, LitSingleColorIgnoresTheSecondaryColor) {
    glEnable(GL_COLOR_SUM);
    glSecondaryColor3f(0.5f, 0.25f, 0.125f);
    glEnable(GL_LIGHTING);
    fullQuad();
    EXPECT_EQ(pixel(8, 8), (Bytes{10, 10, 10, 255})); // the default ambient 0.2 * 0.2 only
}

TEST_F(SecondaryColorTest, SecondaryColorArrayDrawsAndListsReplayIt) {
    static const float positions[8] = {-1, -1, 1, -1, 1, 1, -1, 1};
    static const GLubyte colors[12] = {128, 64, 32, 128, 64, 32, 128, 64, 32, 128, 64, 32};
    glColor4ub(50, 80, 100, 128); // byte sums: no rounding ties
    glEnable(GL_COLOR_SUM);
    glVertexPointer(2, GL_FLOAT, 0, positions);
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, colors);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDrawArrays(GL_QUADS, 0, 4);
    const Bytes summed = pixel(8, 8);
    EXPECT_EQ(summed, (Bytes{50 + 128, 80 + 64, 100 + 32, 128}));
    glNewList(1, GL_COMPILE);
    glDrawArrays(GL_QUADS, 0, 4);
    glEndList();
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(1);
    EXPECT_EQ(pixel(8, 8), summed);
    // Without the array the current secondary colour (black) is used.
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_QUADS, 0, 4);
    EXPECT_EQ(pixel(8, 8), (Bytes{50, 80, 100, 128}));
}

TEST_F(SecondaryColorTest, FogCoordinateReplacesTheEyeDistanceAsAnAbsoluteValue) {
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 10);
    const float red[4] = {1, 0, 0, 1};
    glFogfv(GL_FOG_COLOR, red);
    glColor3f(0, 0, 1);
    glFogCoordf(5);
    fullQuad();
    EXPECT_EQ(pixel(8, 8), (Bytes{0, 0, 255, 255})); // fragment depth: z_eye = 0, no fog
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    fullQuad();
    EXPECT_EQ(pixel(8, 8), (Bytes{128, 0, 128, 255}));
    glFogCoordf(-5);
    fullQuad();
    EXPECT_EQ(pixel(8, 8), (Bytes{128, 0, 128, 255}));
    // The absolute value is taken per vertex: a -10 .. 10 ramp fogs fully everywhere.
    glBegin(GL_QUADS);
    glFogCoordf(-10);
    glVertex2f(-1, -1);
    glFogCoordf(10);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glFogCoordf(-10);
    glVertex2f(-1, 1);
    glEnd();
    EXPECT_EQ(pixel(8, 8), (Bytes{255, 0, 0, 255}));
}

TEST_F(SecondaryColorTest, FogCoordinateArray) {
    static const float positions[8] = {-1, -1, 1, -1, 1, 1, -1, 1};
    static const double coordinates[4] = {5, 5, 5, 5};
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_END, 10);
    const float red[4] = {1, 0, 0, 1};
    glFogfv(GL_FOG_COLOR, red);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glColor3f(0, 0, 1);
    glVertexPointer(2, GL_FLOAT, 0, positions);
    glFogCoordPointer(GL_DOUBLE, 0, coordinates);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    static const GLubyte indices[4] = {0, 1, 2, 3};
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, indices);
    EXPECT_EQ(pixel(8, 8), (Bytes{128, 0, 128, 255}));
    glDisableClientState(GL_FOG_COORDINATE_ARRAY); // the current coordinate, 0: no fog
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, indices);
    EXPECT_EQ(pixel(8, 8), (Bytes{0, 0, 255, 255}));
}

} // namespace
