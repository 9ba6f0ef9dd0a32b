// The raster position, glBitmap, glDrawPixels, glCopyPixels, glPixelZoom and glPixelTransfer through
// the exported API (GL 1.5 sections 2.13, 3.6, 3.7, 4.3.3). Expected values were measured on Mesa 22's
// OSMesa (llvmpipe) with the same calls.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES
#endif
#include "gl_context_fixture.h"

#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

namespace swgl::test {
namespace {

class PixelRectTest : public GlContextTest {
  protected:
    void SetUp() override {
        GlContextTest::SetUp();
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, kWidth, 0, kHeight, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    }

    std::array<uint8_t, 4> pixel(int x, int y) {
        std::array<uint8_t, 4> rgba{};
        glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        return rgba;
    }

    bool lit(int x, int y) { return pixel(x, y)[3] != 0; }

    std::array<float, 4> rasterPosition() {
        std::array<float, 4> position{};
        glGetFloatv(GL_CURRENT_RASTER_POSITION, position.data());
        return position;
    }

    bool rasterValid() {
        GLboolean valid = GL_FALSE;
        glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
        return valid == GL_TRUE;
    }

    // A w x h RGBA image whose red channel encodes the column and green the row.
    static std::vector<uint8_t> codedImage(int w, int h) {
        std::vector<uint8_t> image(size_t(w) * h * 4);
        for (int i = 0; i < w * h; ++i) {
            image[i * 4 + 0] = uint8_t((i % w) * 20 + 10);
            image[i * 4 + 1] = uint8_t((i / w) * 20 + 10);
            image[i * 4 + 2] = 0;
            image[i * 4 + 3] = 255;
        }
        return image;
    }
};

// Found by tests/fuzz (UBSan): glBitmap's origin and glWindowPos take any float, and the pixel
// position was converted to int unchecked (undefined past int's range, and for NaN). Such positions
// lie off the window: nothing is drawn, the raster position still moves.
TEST_F(PixelRectTest, BitmapsAndImagesFarOffTheWindowDrawNothing) {
    // Eight rows of one byte at the default GL_UNPACK_ALIGNMENT of 4: GL reads 29 bytes.
    uint8_t ones[32];
    std::fill(std::begin(ones), std::end(ones), uint8_t(0xff));
    const uint8_t white[4] = {255, 255, 255, 255};
    glRasterPos2i(4, 4);
    for (float origin : {-1e30f, 1e30f, -3e9f, std::numeric_limits<float>::quiet_NaN()}) {
        glBitmap(8, 8, origin, origin, 0, 0, ones);
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << origin;
    }
    glBitmap(0, 0, 0, 0, 1, 0, nullptr);
    EXPECT_FLOAT_EQ(rasterPosition()[0], 5.0f);
    glWindowPos2f(3e9f, -3e9f);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            ASSERT_FALSE(lit(x, y)) << x << "," << y;
}

TEST_F(PixelRectTest, RasterPosIsTransformedLikeAVertex) {
    glRasterPos3f(5.25f, 6.5f, 0.5f);
    EXPECT_TRUE(rasterValid());
    const auto position = rasterPosition();
    EXPECT_FLOAT_EQ(position[0], 5.25f);
    EXPECT_FLOAT_EQ(position[1], 6.5f);
    EXPECT_FLOAT_EQ(position[2], 0.25f); // ortho maps z = 0.5 to ndc -0.5
    EXPECT_FLOAT_EQ(position[3], 1.0f);
    float distance = 0;
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &distance);
    EXPECT_NEAR(distance, std::sqrt(5.25 * 5.25 + 6.5 * 6.5 + 0.25), 1e-4);
}

TEST_F(PixelRectTest, RasterPosOutsideTheViewVolumeIsInvalidAndKeepsTheRest) {
    glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
    glRasterPos2f(3, 4);
    glColor4f(1, 0, 0, 1);
    glRasterPos2f(-1, 4);
    EXPECT_FALSE(rasterValid());
    const auto position = rasterPosition();
    EXPECT_FLOAT_EQ(position[0], 3.0f);
    float color[4];
    glGetFloatv(GL_CURRENT_RASTER_COLOR, color);
    EXPECT_NEAR(color[0], 0.2f, 1e-6);
    glRasterPos2f(3, 4);
    EXPECT_TRUE(rasterValid());
    glGetFloatv(GL_CURRENT_RASTER_COLOR, color);
    EXPECT_FLOAT_EQ(color[0], 1.0f);
}

TEST_F(PixelRectTest, UserClipPlaneInvalidatesRasterPos) {
    const double plane[4] = {1, 0, 0, -8}; // keeps x >= 8
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glRasterPos2f(4, 4);
    EXPECT_FALSE(rasterValid());
    glRasterPos2f(9, 4);
    EXPECT_TRUE(rasterValid());
}

TEST_F(PixelRectTest, LitRasterColourAndTransformedTexCoord) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0, 0, 1);
    glRasterPos2f(1, 1);
    float color[4];
    glGetFloatv(GL_CURRENT_RASTER_COLOR, color);
    EXPECT_NEAR(color[0], 0.84f, 1e-6); // ambient 0.2 * 0.2 + diffuse 0.8: measured on Mesa
    EXPECT_FLOAT_EQ(color[3], 1.0f);
    glDisable(GL_LIGHTING);
    glMatrixMode(GL_TEXTURE);
    glScalef(2, 2, 2);
    glTexCoord2f(0.25f, 0.5f);
    glRasterPos2f(1, 1);
    float texCoord[4];
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, texCoord);
    EXPECT_FLOAT_EQ(texCoord[0], 0.5f);
    EXPECT_FLOAT_EQ(texCoord[1], 1.0f);
}

TEST_F(PixelRectTest, WindowPosSetsWindowCoordinatesDirectly) {
    glDepthRange(0.2, 0.6);
    glWindowPos3f(-5, 100, 0.5f);
    EXPECT_TRUE(rasterValid());
    const auto position = rasterPosition();
    EXPECT_FLOAT_EQ(position[0], -5.0f);
    EXPECT_FLOAT_EQ(position[1], 100.0f);
    EXPECT_FLOAT_EQ(position[2], 0.4f);
}

// ARB_window_pos: listed, and its names are the GL 1.4 commands.
TEST_F(PixelRectTest, ArbWindowPosNamesAreTheSameCommands) {
    const auto* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    EXPECT_NE(std::strstr(extensions, "GL_ARB_window_pos "), nullptr);
    glDepthRange(0.2, 0.6);
    glWindowPos3fARB(7, 9, 0.5f);
    auto position = rasterPosition();
    EXPECT_FLOAT_EQ(position[0], 7.0f);
    EXPECT_FLOAT_EQ(position[1], 9.0f);
    EXPECT_FLOAT_EQ(position[2], 0.4f);
    const GLshort xy[2] = {3, 4};
    glWindowPos2svARB(xy);
    position = rasterPosition();
    EXPECT_FLOAT_EQ(position[0], 3.0f);
    EXPECT_FLOAT_EQ(position[1], 4.0f);
    EXPECT_FLOAT_EQ(position[2], 0.2f);
}

TEST_F(PixelRectTest, BitmapDrawsSetBitsAndAdvances) {
    const uint8_t bits[8] = {0x81, 0, 0, 0, 0x42, 0, 0, 0}; // two rows, 4-byte aligned
    glColor3f(1, 0, 0);
    glWindowPos2i(2, 3);
    glColor3f(0, 0, 1); // the raster colour was taken at glWindowPos
    glBitmap(8, 2, 0, 0, 5, 1, bits);
    EXPECT_EQ(pixel(2, 3)[0], 255);
    EXPECT_EQ(pixel(2, 3)[2], 0);
    EXPECT_TRUE(lit(9, 3));
    EXPECT_FALSE(lit(3, 3));
    EXPECT_TRUE(lit(3, 4));
    EXPECT_TRUE(lit(8, 4));
    EXPECT_FALSE(lit(2, 4));
    const auto position = rasterPosition();
    EXPECT_FLOAT_EQ(position[0], 7.0f);
    EXPECT_FLOAT_EQ(position[1], 4.0f);
}

TEST_F(PixelRectTest, BitmapHonoursLsbFirstAndOrigin) {
    const uint8_t bits[4] = {0x03, 0, 0, 0};
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glWindowPos2f(8, 8);
    glBitmap(3, 1, 2.5f, 1.5f, 0, 0, bits); // corner floor(8 - 2.5 + 0.0001) = 5, floor(6.5) = 6
    EXPECT_TRUE(lit(5, 6));
    EXPECT_TRUE(lit(6, 6));
    EXPECT_FALSE(lit(7, 6));
    EXPECT_FALSE(lit(4, 6));
}

TEST_F(PixelRectTest, BitmapAtInvalidPositionNeitherDrawsNorAdvances) {
    const uint8_t bits[4] = {0xFF, 0, 0, 0};
    glWindowPos2i(1, 1);
    glRasterPos2f(-3, 1);
    glBitmap(8, 1, 0, 0, 5, 5, bits);
    EXPECT_FALSE(lit(1, 1));
    EXPECT_FLOAT_EQ(rasterPosition()[0], 1.0f);
}

TEST_F(PixelRectTest, DrawPixelsRoundTripsThroughReadPixels) {
    const auto image = codedImage(3, 2);
    glWindowPos2f(4.5f, 4.49f); // rounds to (5, 4)
    glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
    std::vector<uint8_t> read(3 * 2 * 4);
    glReadPixels(5, 4, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, read.data());
    EXPECT_EQ(read, image);
    EXPECT_FALSE(lit(4, 4));
    EXPECT_FALSE(lit(8, 4));
}

TEST_F(PixelRectTest, DrawPixelsFormatsAndFloat) {
    const uint8_t luminanceAlpha[4] = {10, 200, 30, 40};
    glWindowPos2i(0, 0);
    glDrawPixels(2, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, luminanceAlpha);
    EXPECT_EQ(pixel(0, 0), (std::array<uint8_t, 4>{10, 10, 10, 200}));
    const float rgba[8] = {0.5f, 0.25f, 1.5f, -1, 0.1f, 0.2f, 0.3f, 0.4f};
    glWindowPos2i(0, 1);
    glDrawPixels(2, 1, GL_RGBA, GL_FLOAT, rgba);
    EXPECT_EQ(pixel(0, 1), (std::array<uint8_t, 4>{128, 64, 255, 0}));
    EXPECT_EQ(pixel(1, 1), (std::array<uint8_t, 4>{26, 51, 76, 102}));
    const uint8_t bgr[3] = {1, 2, 3};
    glWindowPos2i(0, 2);
    glDrawPixels(1, 1, GL_BGR, GL_UNSIGNED_BYTE, bgr);
    EXPECT_EQ(pixel(0, 2), (std::array<uint8_t, 4>{3, 2, 1, 255}));
    const uint16_t packed = 0xF800; // 5_6_5: full red
    glWindowPos2i(0, 3);
    glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &packed);
    EXPECT_EQ(pixel(0, 3), (std::array<uint8_t, 4>{255, 0, 0, 255}));
}

TEST_F(PixelRectTest, ZoomCoversPixelCentresInTheZoomedRectangle) {
    const auto image = codedImage(3, 2);
    glPixelZoom(2, 2);
    glWindowPos2i(4, 4);
    glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
    EXPECT_TRUE(lit(9, 7));
    EXPECT_FALSE(lit(10, 4));
    EXPECT_FALSE(lit(4, 8));
    EXPECT_EQ(pixel(7, 6)[0], 30); // column 1
    EXPECT_EQ(pixel(7, 6)[1], 30); // row 1
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelZoom(-1, -1);
    glWindowPos2i(10, 10);
    glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
    EXPECT_EQ(pixel(9, 9)[0], 10); // column 0 lands just left of and below the corner
    EXPECT_EQ(pixel(7, 8)[0], 50);
    EXPECT_FALSE(lit(10, 9));
    EXPECT_FALSE(lit(6, 9));
}

TEST_F(PixelRectTest, ColourImagesTakeTheRasterDepth) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    const uint8_t rgba[4] = {1, 2, 3, 4};
    glWindowPos3f(0, 0, 0.3f);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    uint32_t depth = 0;
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &depth);
    EXPECT_EQ(depth >> 8, 0x4CCCCCu); // float(0.3f * 0xFFFFFF) rounded to even, as Mesa
    glDepthFunc(GL_LESS);
    const uint8_t other[4] = {200, 200, 200, 255};
    glWindowPos3f(0, 0, 0.5f);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, other);
    EXPECT_EQ(pixel(0, 0)[0], 1); // failed the depth test
}

TEST_F(PixelRectTest, DepthAndStencilImages) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
    glWindowPos2i(0, 1);
    const float depths[2] = {0.1f, 0.75f};
    glDrawPixels(2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    uint32_t read[2] = {};
    glReadPixels(0, 1, 2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, read);
    EXPECT_EQ(read[0] >> 8, 0x19999Au);
    EXPECT_EQ(read[1] >> 8, 0xBFFFFFu);
    EXPECT_EQ(pixel(0, 1), (std::array<uint8_t, 4>{51, 102, 153, 204})); // the raster colour
    const uint8_t stencil[3] = {7, 200, 255};
    glWindowPos2i(0, 2);
    glDrawPixels(3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, stencil);
    uint8_t readStencil[3] = {};
    glReadPixels(0, 2, 3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, readStencil);
    EXPECT_EQ(readStencil[1], 200);
    EXPECT_EQ(readStencil[2], 255);
}

TEST_F(PixelRectTest, PixelTransferScaleAndBiasAsMesaAppliesThem) {
    glPixelTransferf(GL_RED_BIAS, 0.25f);
    glPixelTransferf(GL_GREEN_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.1f);
    glPixelTransferf(GL_ALPHA_SCALE, 0.5f);
    float scale = 0;
    glGetFloatv(GL_GREEN_SCALE, &scale);
    EXPECT_FLOAT_EQ(scale, 0.5f);
    const uint8_t rgba[4] = {0, 100, 200, 255};
    glWindowPos2i(0, 0);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    EXPECT_EQ(pixel(0, 0), (std::array<uint8_t, 4>{128, 64, 200, 64})); // Mesa 22's twice-applied transfer
}

TEST_F(PixelRectTest, CopyPixelsHandlesOverlap) {
    auto image = codedImage(4, 4);
    glWindowPos2i(2, 2);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
    glWindowPos2i(3, 3);
    glCopyPixels(2, 2, 4, 4, GL_COLOR);
    std::vector<uint8_t> read(4 * 4 * 4);
    glReadPixels(3, 3, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, read.data());
    EXPECT_EQ(read, image);
    EXPECT_EQ(pixel(2, 2)[0], 10); // the source corner outside the copy stays
}

TEST_F(PixelRectTest, CopyPixelsDepth) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    const float depth = 0.625f;
    glWindowPos2i(1, 1);
    glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
    glWindowPos2i(5, 5);
    glCopyPixels(1, 1, 1, 1, GL_DEPTH);
    float read = 0;
    glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &read);
    EXPECT_NEAR(read, 0.625f, 1e-6);
}

TEST_F(PixelRectTest, DisplayListsKeepTheImageAsItWas) {
    auto image = codedImage(2, 1);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glWindowPos2i(6, 6);
    glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
    glEndList();
    image[0] = 99;
    EXPECT_FALSE(lit(6, 6));
    glCallList(list);
    EXPECT_EQ(pixel(6, 6)[0], 10);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(PixelRectTest, Errors) {
    const uint8_t data[16] = {};
    glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, data);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, data);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glDrawPixels(1, 1, 0x1234, GL_UNSIGNED_BYTE, data);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glDrawPixels(1, 1, GL_RGBA, 0x1234, data);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, data);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glCopyPixels(0, 0, 1, 1, 0x1234);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glCopyPixels(0, 0, -1, 1, GL_COLOR);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glBitmap(-1, 1, 0, 0, 0, 0, data);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glPixelTransferf(0x1234, 1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glPixelZoom(0, 0);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glBegin(GL_POINTS);
    glRasterPos2f(1, 1);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}

TEST_F(PixelRectTest, NoDepthOrStencilBufferIsInvalidOperation) {
    makeContext(OSMESA_RGBA, 0, 0);
    const float data[4] = {};
    glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, data);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, data);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glCopyPixels(0, 0, 1, 1, GL_DEPTH);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glCopyPixels(0, 0, 1, 1, GL_STENCIL);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}

} // namespace
} // namespace swgl::test
