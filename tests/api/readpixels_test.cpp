// glReadPixels through the exported API: every format and type against what was cleared, the pack
// layout (alignment, row length, skips, swap bytes), clipping at the edges and the errors. Expected
// conversions are those measured on Mesa 22's libOSMesa.so.8 (see src/api/pixel_api.cpp).

#include "gl_context_fixture.h"

#include <GL/glext.h>

#include <array>
#include <cstring>

namespace swgl::test {
namespace {

using ReadPixelsTest = GlContextTest;

constexpr uint8_t kR = 51, kG = 102, kB = 153, kA = 204; // glClearColor(0.2, 0.4, 0.6, 0.8)

void clearToTestColor() {
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
}

template <class T, size_t N> std::array<T, N> readOne(GLenum format, GLenum type, GLint x = 0, GLint y = 0) {
    std::array<T, N> values;
    std::memset(values.data(), 0xCD, sizeof(values));
    glReadPixels(x, y, 1, 1, format, type, values.data());
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    return values;
}

TEST_F(ReadPixelsTest, ColorFormatsAsUnsignedBytes) {
    clearToTestColor();
    EXPECT_EQ((readOne<uint8_t, 4>(GL_RGBA, GL_UNSIGNED_BYTE)), (std::array<uint8_t, 4>{kR, kG, kB, kA}));
    EXPECT_EQ((readOne<uint8_t, 3>(GL_RGB, GL_UNSIGNED_BYTE)), (std::array<uint8_t, 3>{kR, kG, kB}));
    EXPECT_EQ((readOne<uint8_t, 4>(GL_BGRA, GL_UNSIGNED_BYTE)), (std::array<uint8_t, 4>{kB, kG, kR, kA}));
    EXPECT_EQ((readOne<uint8_t, 3>(GL_BGR, GL_UNSIGNED_BYTE)), (std::array<uint8_t, 3>{kB, kG, kR}));
    EXPECT_EQ((readOne<uint8_t, 1>(GL_RED, GL_UNSIGNED_BYTE))[0], kR);
    EXPECT_EQ((readOne<uint8_t, 1>(GL_GREEN, GL_UNSIGNED_BYTE))[0], kG);
    EXPECT_EQ((readOne<uint8_t, 1>(GL_BLUE, GL_UNSIGNED_BYTE))[0], kB);
    EXPECT_EQ((readOne<uint8_t, 1>(GL_ALPHA, GL_UNSIGNED_BYTE))[0], kA);
    // Luminance is R + G + B clamped to 1 (GL 1.5 section 4.3.2): 51 + 102 + 153 > 255.
    EXPECT_EQ((readOne<uint8_t, 1>(GL_LUMINANCE, GL_UNSIGNED_BYTE))[0], 255);
    glClearColor(0.1f, 0.1f, 0.1f, 0.8f); // bytes 26 each
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_EQ((readOne<uint8_t, 2>(GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE)), (std::array<uint8_t, 2>{78, kA}));
    EXPECT_EQ((readOne<uint16_t, 1>(GL_LUMINANCE, GL_UNSIGNED_SHORT))[0], 78 * 257);
    EXPECT_FLOAT_EQ((readOne<float, 1>(GL_LUMINANCE, GL_FLOAT))[0], 78 / 255.0f);
}

TEST_F(ReadPixelsTest, ColorAsEveryType) {
    clearToTestColor();
    const auto asFloat = readOne<float, 4>(GL_RGBA, GL_FLOAT);
    EXPECT_EQ(asFloat[0], kR * (1.0f / 255.0f)); // 0.200000018 (Mesa 22), not the float nearest 0.2
    EXPECT_EQ(asFloat[3], kA * (1.0f / 255.0f));
    EXPECT_EQ((readOne<uint16_t, 4>(GL_RGBA, GL_UNSIGNED_SHORT)),
              (std::array<uint16_t, 4>{13107, 26214, 39321, 52428}));
    EXPECT_EQ((readOne<uint32_t, 4>(GL_RGBA, GL_UNSIGNED_INT)),
              (std::array<uint32_t, 4>{858993459u, 1717986918u, 2576980377u, 3435973836u}));
    EXPECT_EQ((readOne<int8_t, 4>(GL_RGBA, GL_BYTE)), (std::array<int8_t, 4>{25, 51, 76, 102}));
    EXPECT_EQ((readOne<int16_t, 4>(GL_RGBA, GL_SHORT)), (std::array<int16_t, 4>{6553, 13107, 19660, 26214}));
    EXPECT_EQ((readOne<int32_t, 4>(GL_RGBA, GL_INT)),
              (std::array<int32_t, 4>{429496729, 858993459, 1288490188, 1717986918}));
}

TEST_F(ReadPixelsTest, PackedTypes) {
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_EQ((readOne<uint32_t, 1>(GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV))[0], 0xFFFF0000u);
    EXPECT_EQ((readOne<uint32_t, 1>(GL_RGBA, GL_UNSIGNED_INT_8_8_8_8))[0], 0xFF0000FFu);
    EXPECT_EQ((readOne<uint16_t, 1>(GL_RGB, GL_UNSIGNED_SHORT_5_6_5))[0], 0xF800);
}

TEST_F(ReadPixelsTest, DepthAsEveryType) {
    glClearDepth(0.5); // depth24 0x800000
    glClear(GL_DEPTH_BUFFER_BIT);
    EXPECT_EQ((readOne<float, 1>(GL_DEPTH_COMPONENT, GL_FLOAT))[0], float(0x800000 / double(0xFFFFFF)));
    EXPECT_EQ((readOne<uint32_t, 1>(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT))[0], 0x80000080u);
    EXPECT_EQ((readOne<uint16_t, 1>(GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT))[0], 32768);
    EXPECT_EQ((readOne<uint8_t, 1>(GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE))[0], 127);
    EXPECT_EQ((readOne<int32_t, 1>(GL_DEPTH_COMPONENT, GL_INT))[0], 1073741951);
    EXPECT_EQ((readOne<int16_t, 1>(GL_DEPTH_COMPONENT, GL_SHORT))[0], 16383);
    EXPECT_EQ((readOne<int8_t, 1>(GL_DEPTH_COMPONENT, GL_BYTE))[0], 63);
    glClearDepth(0.001); // depth24 16777: Mesa gives 66 as unsigned short, not 16777 >> 8 = 65
    glClear(GL_DEPTH_BUFFER_BIT);
    EXPECT_EQ((readOne<uint16_t, 1>(GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT))[0], 66);
    EXPECT_EQ((readOne<uint32_t, 1>(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT))[0], 4294912u);
    glClearDepth(0.9); // Mesa clears to 15099494 (the double 0.9, rounded)
    glClear(GL_DEPTH_BUFFER_BIT);
    EXPECT_EQ((readOne<uint32_t, 1>(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT))[0], 3865470694u);
}

TEST_F(ReadPixelsTest, StencilAsEveryType) {
    glClearStencil(153);
    glClear(GL_STENCIL_BUFFER_BIT);
    EXPECT_EQ((readOne<uint8_t, 1>(GL_STENCIL_INDEX, GL_UNSIGNED_BYTE))[0], 153);
    EXPECT_EQ((readOne<int8_t, 1>(GL_STENCIL_INDEX, GL_BYTE))[0], 25); // masked to 7 bits
    EXPECT_EQ((readOne<float, 1>(GL_STENCIL_INDEX, GL_FLOAT))[0], 153.0f);
    EXPECT_EQ((readOne<uint32_t, 1>(GL_STENCIL_INDEX, GL_UNSIGNED_INT))[0], 153u);
    EXPECT_EQ((readOne<int16_t, 1>(GL_STENCIL_INDEX, GL_SHORT))[0], 153);
}

TEST_F(ReadPixelsTest, RowsComeBottomUp) {
    clearToTestColor();
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, kWidth, 1);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    std::vector<uint8_t> pixels(2 * 4);
    glReadPixels(0, 0, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    EXPECT_EQ(pixels[0], 255); // row 0 is the bottom row
    EXPECT_EQ(pixels[4], kR);
}

TEST_F(ReadPixelsTest, AlignmentPadsEachRow) {
    clearToTestColor();
    std::vector<uint8_t> pixels(64, 0xCD);
    glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, pixels.data()); // 9 bytes a row, padded to 12
    EXPECT_EQ(pixels[8], kB);
    EXPECT_EQ(pixels[9], 0xCD);
    EXPECT_EQ(pixels[12], kR);
    EXPECT_EQ(pixels[21], 0xCD);
    std::fill(pixels.begin(), pixels.end(), 0xCD);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
    EXPECT_EQ(pixels[9], kR);
    EXPECT_EQ(pixels[17], kB);
    EXPECT_EQ(pixels[18], 0xCD);
    std::fill(pixels.begin(), pixels.end(), 0xCD);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glReadPixels(0, 0, 1, 2, GL_RGB, GL_UNSIGNED_SHORT, pixels.data()); // 6 bytes a row, padded to 8
    EXPECT_EQ(pixels[6], 0xCD);
    EXPECT_EQ(pixels[8], kR);
}

TEST_F(ReadPixelsTest, RowLengthAndSkips) {
    clearToTestColor();
    std::vector<uint8_t> pixels(10 * 4 * 4, 0xCD);
    glPixelStorei(GL_PACK_ROW_LENGTH, 10);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 2);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    auto at = [&](int row, int pixel) { return pixels[(row * 10 + pixel) * 4]; };
    EXPECT_EQ(at(0, 2), 0xCD); // the skipped row
    EXPECT_EQ(at(1, 1), 0xCD); // a skipped pixel
    EXPECT_EQ(at(1, 2), kR);
    EXPECT_EQ(at(1, 3), kR);
    EXPECT_EQ(at(1, 4), 0xCD);
    EXPECT_EQ(at(2, 2), kR);
    EXPECT_EQ(at(3, 2), 0xCD);
}

TEST_F(ReadPixelsTest, SwapBytes) {
    clearToTestColor();
    glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
    const auto swapped = readOne<uint16_t, 1>(GL_RED, GL_UNSIGNED_SHORT);
    EXPECT_EQ(swapped[0], 0x3333); // 51 * 257 = 0x3333 reads the same either way
    glClearColor(0, 0, 0, 1.0f / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_EQ((readOne<uint32_t, 1>(GL_ALPHA, GL_UNSIGNED_INT))[0], 0x01010101u);
    EXPECT_EQ((readOne<float, 1>(GL_ALPHA, GL_FLOAT))[0], [] {
        float value = 1.0f / 255.0f;
        uint8_t bytes[4];
        std::memcpy(bytes, &value, 4);
        std::swap(bytes[0], bytes[3]);
        std::swap(bytes[1], bytes[2]);
        std::memcpy(&value, bytes, 4);
        return value;
    }());
}

TEST_F(ReadPixelsTest, PixelsOutsideTheFramebufferAreLeftUntouched) {
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    std::vector<uint32_t> pixels(4 * 4, 0xCDCDCDCDu);
    glReadPixels(-2, -2, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column) {
            const bool inside = row >= 2 && column >= 2;
            EXPECT_EQ(pixels[row * 4 + column] == 0xCDCDCDCDu, !inside) << row << "," << column;
        }
    std::fill(pixels.begin(), pixels.end(), 0xCDCDCDCDu);
    glReadPixels(kWidth - 1, kHeight - 1, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    EXPECT_NE(pixels[0], 0xCDCDCDCDu);
    EXPECT_EQ(pixels[1], 0xCDCDCDCDu);
    EXPECT_EQ(pixels[4], 0xCDCDCDCDu);
}

TEST_F(ReadPixelsTest, RgbSurfaceAlphaReadsAsOne) {
    makeContext(OSMESA_RGB, 24, 8);
    clearToTestColor();
    EXPECT_EQ((readOne<uint8_t, 4>(GL_RGBA, GL_UNSIGNED_BYTE)), (std::array<uint8_t, 4>{kR, kG, kB, 255}));
}

TEST_F(ReadPixelsTest, Errors) {
    GLubyte pixels[16] = {};
    glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glReadPixels(0, 0, 1, -1, 0x1234, GL_UNSIGNED_BYTE, pixels); // the size is checked first
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, pixels);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT_8_8_8_8, pixels);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glBegin(GL_POINTS);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(ReadPixelsTest, DepthOrStencilWithoutTheBufferIsInvalidOperation) {
    makeContext(OSMESA_RGBA, 0, 0);
    GLfloat value = 7;
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &value);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &value);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(value, 7);
}

} // namespace
} // namespace swgl::test
