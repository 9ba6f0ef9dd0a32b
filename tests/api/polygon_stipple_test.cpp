// Polygon stipple through the exported API (GL 1.5 section 3.5.2): the GL_POLYGON_STIPPLE enable, the
// pattern through the unpack and pack modes, errors, glPushAttrib groups, display lists, and which
// primitives it discards. Expected bytes for the pack and unpack modes were measured on Mesa 22.
#include "gl_context_fixture.h"

#include <array>
#include <cstring>

namespace swgl::test {
namespace {

using PolygonStippleTest = GlContextTest;
using Pattern = std::array<GLubyte, 128>;

// Bytes that differ in every row and are not symmetric under bit reversal.
Pattern distinctPattern() {
    Pattern pattern;
    for (int i = 0; i < 128; ++i)
        pattern[i] = GLubyte((i * 37 + 11) ^ (i >> 2));
    return pattern;
}

Pattern filledPattern(GLubyte value) {
    Pattern pattern;
    pattern.fill(value);
    return pattern;
}

Pattern currentPattern() {
    Pattern pattern = filledPattern(0x55);
    glGetPolygonStipple(pattern.data());
    return pattern;
}

// The pattern's bit for window pixel (x, y) with the default unpack modes: rows bottom-up, the first
// byte's most significant bit leftmost.
bool patternBit(const Pattern& pattern, int x, int y) {
    return (pattern[(y % 32) * 4 + (x % 32) / 8] >> (7 - x % 8)) & 1;
}

class StippledDrawingTest : public PolygonStippleTest {
  protected:
    void SetUp() override {
        PolygonStippleTest::SetUp();
        glMatrixMode(GL_PROJECTION);
        glOrtho(0, kWidth, 0, kHeight, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glPolygonStipple(pattern_.data());
        glEnable(GL_POLYGON_STIPPLE);
    }

    const uint8_t* pixel(int x, int y) {
        glFinish();
        return &buffer_[size_t(y * kWidth + x) * 4];
    }

    // How many pixels are lit, and how many of them disagree with the pattern.
    void countAgainstPattern(int* lit, int* mismatches) {
        *lit = *mismatches = 0;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const bool on = pixel(x, y)[0] != 0;
                *lit += on;
                *mismatches += on != patternBit(pattern_, x, y);
            }
    }

    Pattern pattern_ = distinctPattern();
};

TEST_F(PolygonStippleTest, StartsDisabledWithAnAllOnesPattern) {
    EXPECT_EQ(glIsEnabled(GL_POLYGON_STIPPLE), GL_FALSE);
    GLboolean enabled = GL_TRUE;
    glGetBooleanv(GL_POLYGON_STIPPLE, &enabled);
    EXPECT_EQ(enabled, GL_FALSE);
    EXPECT_EQ(currentPattern(), filledPattern(0xFF));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(PolygonStippleTest, EnableIsReportedByIsEnabledAndGet) {
    glEnable(GL_POLYGON_STIPPLE);
    EXPECT_EQ(glIsEnabled(GL_POLYGON_STIPPLE), GL_TRUE);
    GLint enabled = 0;
    glGetIntegerv(GL_POLYGON_STIPPLE, &enabled);
    EXPECT_EQ(enabled, 1);
    glDisable(GL_POLYGON_STIPPLE);
    EXPECT_EQ(glIsEnabled(GL_POLYGON_STIPPLE), GL_FALSE);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(PolygonStippleTest, PatternRoundTripsWithTheDefaultModes) {
    const Pattern pattern = distinctPattern();
    glPolygonStipple(pattern.data());
    EXPECT_EQ(currentPattern(), pattern);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(PolygonStippleTest, UnpackLsbFirstReversesTheBitsOfEachByte) {
    const Pattern pattern = distinctPattern(); // first byte 0x0B
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPolygonStipple(pattern.data());
    EXPECT_EQ(currentPattern()[0], 0xD0);
}

TEST_F(PolygonStippleTest, UnpackSkipsPixelsAndRowsWithinARowLength) {
    // 32 rows of 6 bytes padded to 8 (GL_UNPACK_ALIGNMENT 4) after 2 skipped rows: the last row's
    // 5 bytes (skip 5 bits + 32) end at byte 2 * 8 + 31 * 8 + 5 = 269.
    GLubyte source[272];
    for (int i = 0; i < 272; ++i)
        source[i] = GLubyte(i * 29 + 3);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 48);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glPolygonStipple(source);
    const Pattern got = currentPattern();
    const GLubyte expected[5] = {0x7E, 0x01, 0xA5, 0x48, 0x7B}; // measured on Mesa 22
    EXPECT_EQ(std::memcmp(got.data(), expected, 5), 0);
}

TEST_F(PolygonStippleTest, PackSkipPixelsOverwritesTheBytesARowTouches) {
    glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_PACK_ROW_LENGTH, 48); // 6 bytes, aligned to 8
    GLubyte got[300];
    std::memset(got, 0xAA, sizeof got);
    glGetPolygonStipple(got);
    const GLubyte firstRow[8] = {0x1F, 0xFF, 0xFF, 0xFF, 0xE0, 0xAA, 0xAA, 0xAA};
    EXPECT_EQ(std::memcmp(got, firstRow, 8), 0);
    EXPECT_EQ(got[31 * 8 + 4], 0xE0);
    EXPECT_EQ(got[31 * 8 + 5], 0xAA);

    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    std::memset(got, 0xAA, sizeof got);
    glGetPolygonStipple(got);
    const GLubyte lsbFirstRow[8] = {0xF8, 0xFF, 0xFF, 0xFF, 0x07, 0xAA, 0xAA, 0xAA};
    EXPECT_EQ(std::memcmp(got, lsbFirstRow, 8), 0);
}

TEST_F(PolygonStippleTest, PackAlignmentRowLengthAndSkipRows) {
    const Pattern pattern = distinctPattern();
    glPolygonStipple(pattern.data());
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 40); // 5 bytes, aligned to 8
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    GLubyte got[300];
    std::memset(got, 0xAA, sizeof got);
    glGetPolygonStipple(got);
    for (int i = 0; i < 8; ++i)
        EXPECT_EQ(got[i], 0xAA) << i;
    for (int row = 0; row < 32; ++row) {
        EXPECT_EQ(std::memcmp(&got[(row + 1) * 8], &pattern[row * 4], 4), 0) << row;
        EXPECT_EQ(got[(row + 1) * 8 + 4], 0xAA) << row;
    }
    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glGetPolygonStipple(got);
    EXPECT_EQ(got[0], 0xD0);
}

TEST_F(PolygonStippleTest, InsideBeginEndIsAnInvalidOperationAndChangesNothing) {
    const Pattern zeros = filledPattern(0);
    glBegin(GL_TRIANGLES);
    glPolygonStipple(zeros.data());
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(currentPattern(), filledPattern(0xFF));

    Pattern got = filledPattern(0x55);
    glBegin(GL_TRIANGLES);
    glGetPolygonStipple(got.data());
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(got, filledPattern(0x55));
}

TEST_F(PolygonStippleTest, NullPointersAreIgnoredWithoutAnError) {
    const Pattern pattern = distinctPattern();
    glPolygonStipple(pattern.data());
    glPolygonStipple(nullptr);
    glGetPolygonStipple(nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(currentPattern(), pattern);
}

TEST_F(PolygonStippleTest, PolygonStippleBitRestoresThePattern) {
    const Pattern pattern = distinctPattern(), zeros = filledPattern(0);
    glPolygonStipple(pattern.data());
    glPushAttrib(GL_POLYGON_STIPPLE_BIT);
    glPolygonStipple(zeros.data());
    glEnable(GL_POLYGON_STIPPLE);
    glPopAttrib();
    EXPECT_EQ(currentPattern(), pattern);
    EXPECT_EQ(glIsEnabled(GL_POLYGON_STIPPLE), GL_TRUE); // the enable is not in this group
}

TEST_F(PolygonStippleTest, PolygonAndEnableBitsRestoreTheEnableOnly) {
    const Pattern zeros = filledPattern(0);
    for (GLbitfield bit : {GLbitfield(GL_POLYGON_BIT), GLbitfield(GL_ENABLE_BIT)}) {
        glDisable(GL_POLYGON_STIPPLE);
        glPushAttrib(bit);
        glEnable(GL_POLYGON_STIPPLE);
        glPolygonStipple(zeros.data());
        glPopAttrib();
        EXPECT_EQ(glIsEnabled(GL_POLYGON_STIPPLE), GL_FALSE) << bit;
        EXPECT_EQ(currentPattern(), zeros) << bit;
        const Pattern ones = filledPattern(0xFF);
        glPolygonStipple(ones.data());
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(PolygonStippleTest, DisplayListKeepsThePatternAsUnpackedAtCompileTime) {
    Pattern pattern = distinctPattern();
    const Pattern original = pattern;
    const GLuint list = glGenLists(1);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glNewList(list, GL_COMPILE);
    glPolygonStipple(pattern.data());
    glEnable(GL_POLYGON_STIPPLE);
    glEndList();
    EXPECT_EQ(currentPattern(), filledPattern(0xFF)); // GL_COMPILE only records
    EXPECT_EQ(glIsEnabled(GL_POLYGON_STIPPLE), GL_FALSE);

    pattern.fill(0);                              // the list holds its own copy
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE); // and the modes of compile time
    glCallList(list);
    EXPECT_EQ(glIsEnabled(GL_POLYGON_STIPPLE), GL_TRUE);
    const Pattern got = currentPattern();
    EXPECT_EQ(got[0], 0xD0);
    EXPECT_NE(got, original);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(PolygonStippleTest, GetIsNotCompiledIntoAList) {
    const Pattern pattern = distinctPattern();
    glPolygonStipple(pattern.data());
    Pattern got = filledPattern(0x55);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glGetPolygonStipple(got.data()); // runs at once
    glEndList();
    EXPECT_EQ(got, pattern);
    got.fill(0x55);
    glCallList(list);
    EXPECT_EQ(got, filledPattern(0x55));
}

TEST_F(StippledDrawingTest, FilledPolygonKeepsOnlyPixelsWhoseBitIsSet) {
    glColor3f(1, 1, 1);
    glRectf(0, 0, kWidth, kHeight);
    int lit = 0, mismatches = 0;
    countAgainstPattern(&lit, &mismatches);
    EXPECT_GT(lit, 0);
    EXPECT_LT(lit, kWidth * kHeight);
    EXPECT_EQ(mismatches, 0);
}

TEST_F(StippledDrawingTest, DisabledStippleFillsEverything) {
    glDisable(GL_POLYGON_STIPPLE);
    glColor3f(1, 1, 1);
    glRectf(0, 0, kWidth, kHeight);
    int lit = 0, mismatches = 0;
    countAgainstPattern(&lit, &mismatches);
    EXPECT_EQ(lit, kWidth * kHeight);
}

TEST_F(StippledDrawingTest, SmoothBlendedPolygonIsStippledToo) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(1, 0, 0);
    glVertex2f(0, 0);
    glColor3f(1, 1, 0);
    glVertex2f(kWidth, 0);
    glColor3f(1, 0, 1);
    glVertex2f(0, kHeight);
    glColor3f(1, 1, 1);
    glVertex2f(kWidth, kHeight);
    glEnd();
    int lit = 0, mismatches = 0;
    countAgainstPattern(&lit, &mismatches);
    EXPECT_GT(lit, 0);
    EXPECT_EQ(mismatches, 0);
}

TEST_F(StippledDrawingTest, DiscardedFragmentsLeaveTheDepthBuffer) {
    glEnable(GL_DEPTH_TEST);
    glColor3f(1, 0, 0);
    glBegin(GL_QUADS); // in front
    glVertex3f(0, 0, 0.5f);
    glVertex3f(kWidth, 0, 0.5f);
    glVertex3f(kWidth, kHeight, 0.5f);
    glVertex3f(0, kHeight, 0.5f);
    glEnd();
    glDisable(GL_POLYGON_STIPPLE);
    glColor3f(0, 1, 0);
    glRectf(0, 0, kWidth, kHeight); // behind, at z = 0
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const bool front = patternBit(pattern_, x, y);
            ASSERT_EQ(pixel(x, y)[0], front ? 255 : 0) << x << "," << y;
            ASSERT_EQ(pixel(x, y)[1], front ? 0 : 255) << x << "," << y;
        }
}

TEST_F(StippledDrawingTest, LinesPointsAndOutlinedPolygonsAreNotStippled) {
    glColor3f(1, 1, 1);
    glBegin(GL_LINES);
    for (int y = 0; y < kHeight; ++y) {
        glVertex2f(0, y + 0.5f);
        glVertex2f(kWidth, y + 0.5f);
    }
    glEnd();
    int lit = 0, mismatches = 0;
    countAgainstPattern(&lit, &mismatches);
    EXPECT_EQ(lit, kWidth * kHeight);

    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(4);
    glBegin(GL_POINTS);
    for (int y = 2; y < kHeight; y += 4)
        for (int x = 2; x < kWidth; x += 4)
            glVertex2f(x, y);
    glEnd();
    countAgainstPattern(&lit, &mismatches);
    EXPECT_EQ(lit, kWidth * kHeight);

    glClear(GL_COLOR_BUFFER_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glRectf(0.5f, 0.5f, kWidth - 0.5f, kHeight - 0.5f);
    countAgainstPattern(&lit, &mismatches);
    EXPECT_GE(lit, 4 * (kWidth - 1) - 1); // the whole outline
}

} // namespace
} // namespace swgl::test
