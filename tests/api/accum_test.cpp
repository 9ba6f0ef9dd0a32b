// The accumulation buffer through the exported API (GL 1.5 section 4.2.4): OSMesa's accumBits, the
// queries, glAccum's errors, glClearAccum, display lists, glPushAttrib(GL_ACCUM_BUFFER_BIT) and the
// values Mesa 22 stores (16-bit signed normalized, truncated, wrapping). Every expectation was measured
// on Mesa 22's OSMesa (llvmpipe); this file also builds and passes against Mesa's libOSMesa.so.8.

#include "gl_context_fixture.h"

#include <array>

namespace {

using swgl::test::GlContextTest;

class AccumTest : public GlContextTest {
  protected:
    void SetUp() override { makeContext(OSMESA_RGBA, 24, 8, 16); }

    GLint integer(GLenum pname) {
        GLint value = -9;
        glGetIntegerv(pname, &value);
        return value;
    }
    std::array<float, 4> clearValue() {
        std::array<float, 4> values{-9, -9, -9, -9};
        glGetFloatv(GL_ACCUM_CLEAR_VALUE, values.data());
        return values;
    }
    // Fills the colour buffer with one colour (glClear), the scissor box aside.
    void fillColor(float r, float g, float b, float a) {
        glClearColor(r, g, b, a);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    std::array<int, 4> pixel(int x, int y) {
        std::array<uint8_t, 4> p{};
        glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
        return {p[0], p[1], p[2], p[3]};
    }
};

// Any accumBits above 0 gives 16 bits a channel; 0 gives none.
TEST_F(AccumTest, OSMesaAccumBitsGiveSixteenBitsAChannel) {
    for (int asked : {1, 8, 16, 32, 64}) {
        makeContext(OSMESA_RGBA, 24, 8, asked);
        for (GLenum pname : {GL_ACCUM_RED_BITS, GL_ACCUM_GREEN_BITS, GL_ACCUM_BLUE_BITS, GL_ACCUM_ALPHA_BITS})
            EXPECT_EQ(integer(pname), 16) << "accumBits " << asked;
    }
    makeContext(OSMESA_RGBA, 24, 8, 0);
    EXPECT_EQ(integer(GL_ACCUM_RED_BITS), 0);
}

TEST_F(AccumTest, ErrorsComeInMesaOrder) {
    glAccum(GL_RETURN + 100, 1.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glBegin(GL_POINTS);
    glAccum(GL_LOAD, 1.0f);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    makeContext(OSMESA_RGBA, 24, 8, 0);
    glAccum(GL_LOAD, 1.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glAccum(0x1234, 1.0f); // the op is checked before the buffer
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glClearAccum(0.5f, 0.5f, 0.5f, 0.5f); // still legal, and so is clearing a buffer that is not there
    glClear(GL_ACCUM_BUFFER_BIT);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(AccumTest, ClearValueIsClampedToMinusOneOne) {
    EXPECT_EQ(clearValue(), (std::array<float, 4>{0, 0, 0, 0}));
    glClearAccum(2.0f, -3.0f, 0.5f, -0.25f);
    EXPECT_EQ(clearValue(), (std::array<float, 4>{1, -1, 0.5f, -0.25f}));
}

// Reading the buffer back: GL_RETURN at 32767/255 turns a stored n in [0, 255] into the byte n.
constexpr float kOneStepABytes = 32767.0f / 255.0f;

// Mesa stores a clear value c as (int(65535 c) - 1) / 2: -1.0 is -32768, one below -32767.
TEST_F(AccumTest, ClearMinusOneStoresMinus32768) {
    glClearAccum(-1, -1, -1, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_ADD, 1.0f); // + 32767
    glAccum(GL_RETURN, -kOneStepABytes);
    EXPECT_EQ(pixel(3, 3), (std::array<int, 4>{1, 1, 1, 0}));
}

// Each product is truncated toward zero: GL_ACCUM 0.7 of the byte 1 stores 89 (of 89.95), so two of
// them read back 178, where rounding would give 180.
TEST_F(AccumTest, AccumulateTruncatesEachProduct) {
    glClear(GL_ACCUM_BUFFER_BIT);
    fillColor(1 / 255.0f, 1 / 255.0f, 1 / 255.0f, 0);
    glAccum(GL_ACCUM, 0.7f);
    glAccum(GL_ACCUM, 0.7f);
    glAccum(GL_RETURN, kOneStepABytes);
    EXPECT_EQ(pixel(0, 0), (std::array<int, 4>{178, 178, 178, 0}));
}

// No clamping in the 16-bit store: GL_LOAD 2.0 of 1.0 stores 65534, which wraps to -2, and returns 0.
TEST_F(AccumTest, LoadPastOneWrapsAround) {
    fillColor(1, 0.25f, 1, 1);
    glAccum(GL_LOAD, 2.0f);
    glAccum(GL_RETURN, 1.0f);
    EXPECT_EQ(pixel(5, 5), (std::array<int, 4>{0, 128, 0, 0}));
}

// GL_RETURN clamps to [0, 1] and honours glColorMask; the scissor box limits every operation.
TEST_F(AccumTest, ReturnClampsMasksAndScissors) {
    fillColor(0.6f, 0.2f, 0.4f, 1.0f);
    glAccum(GL_LOAD, 1.0f);
    fillColor(0, 0, 0, 0);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 4, 4);
    glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE);
    glAccum(GL_RETURN, 2.0f);
    EXPECT_EQ(pixel(1, 1), (std::array<int, 4>{255, 102, 0, 255}));
    EXPECT_EQ(pixel(8, 8), (std::array<int, 4>{0, 0, 0, 0}));
}

// glAccum and glClearAccum are compiled into lists (GL_COMPILE runs nothing); the attribute stack
// saves the clear value.
TEST_F(AccumTest, ListsAndAttribStackKeepAccumState) {
    fillColor(0.5f, 0.5f, 0.5f, 0.5f);
    glClear(GL_ACCUM_BUFFER_BIT);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glAccum(GL_LOAD, 1.0f);
    glClearAccum(0.25f, 0.25f, 0.25f, 0.25f);
    glEndList();
    EXPECT_EQ(clearValue(), (std::array<float, 4>{0, 0, 0, 0}));
    glAccum(GL_RETURN, 1.0f);
    EXPECT_EQ(pixel(0, 0), (std::array<int, 4>{0, 0, 0, 0}));
    fillColor(0.5f, 0.5f, 0.5f, 0.5f);
    glCallList(list);
    EXPECT_EQ(clearValue(), (std::array<float, 4>{0.25f, 0.25f, 0.25f, 0.25f}));
    glPushAttrib(GL_ACCUM_BUFFER_BIT);
    glClearAccum(1, 1, 1, 1);
    glPopAttrib();
    EXPECT_EQ(clearValue(), (std::array<float, 4>{0.25f, 0.25f, 0.25f, 0.25f}));
    fillColor(0, 0, 0, 0);
    glAccum(GL_RETURN, 1.0f);
    EXPECT_EQ(pixel(0, 0), (std::array<int, 4>{128, 128, 128, 128}));
    glDeleteLists(list, 1);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

} // namespace
