// Texture entry points through the exported API (GL 1.5 sections 3.8, 6.1.4), each test on its own
// OSMesa context: object lifetime, errors, state round trips, and glTexImage2D inside a display list.
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace {

constexpr int kSize = 8;

class TextureApi : public ::testing::Test {
  protected:
    void SetUp() override {
        context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
        ASSERT_NE(context_, nullptr);
        ASSERT_TRUE(OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, kSize, kSize));
    }
    void TearDown() override { OSMesaDestroyContext(context_); }

    // Draws a full-viewport quad textured with REPLACE and returns the pixel at (x, y).
    std::vector<uint8_t> drawAndRead(int x, int y) {
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0), glVertex2f(-1, -1);
        glTexCoord2f(1, 0), glVertex2f(1, -1);
        glTexCoord2f(1, 1), glVertex2f(1, 1);
        glTexCoord2f(0, 1), glVertex2f(-1, 1);
        glEnd();
        glFinish();
        const uint8_t* p = &pixels_[(y * kSize + x) * 4];
        return {p[0], p[1], p[2], p[3]};
    }

    OSMesaContext context_ = nullptr;
    std::vector<uint8_t> pixels_ = std::vector<uint8_t>(kSize * kSize * 4);
};

TEST_F(TextureApi, NamesBecomeTexturesWhenBoundAndGoAwayWhenDeleted) {
    GLuint names[2] = {0, 0};
    glGenTextures(2, names);
    EXPECT_NE(names[0], 0u);
    EXPECT_NE(names[0], names[1]);
    EXPECT_FALSE(glIsTexture(names[0]));
    glBindTexture(GL_TEXTURE_2D, names[0]);
    EXPECT_TRUE(glIsTexture(names[0]));
    GLint binding = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &binding);
    EXPECT_EQ(binding, GLint(names[0]));
    glDeleteTextures(2, names);
    EXPECT_FALSE(glIsTexture(names[0]));
    EXPECT_FALSE(glIsTexture(0));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(TextureApi, ErrorsOfTexImage2D) {
    const uint8_t texels[16 * 4] = {};
    const auto errorOf = [&](GLenum target, GLint level, GLint internalFormat, int w, int h, int border,
                             GLenum format, GLenum type) {
        glTexImage2D(target, level, internalFormat, w, h, border, format, type, texels);
        return glGetError();
    };
    EXPECT_EQ(errorOf(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE), GLenum(GL_NO_ERROR));
    EXPECT_EQ(errorOf(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE),
              GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(errorOf(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE),
              GLenum(GL_INVALID_VALUE));
    EXPECT_EQ(errorOf(GL_TEXTURE_2D, 0, 5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE), GLenum(GL_INVALID_VALUE));
    // GL 1.3's generic compressed formats are valid; the GL may keep them uncompressed (and does).
    for (GLint generic : {GL_COMPRESSED_ALPHA, GL_COMPRESSED_LUMINANCE, GL_COMPRESSED_LUMINANCE_ALPHA,
                          GL_COMPRESSED_INTENSITY, GL_COMPRESSED_RGB, GL_COMPRESSED_RGBA})
        EXPECT_EQ(errorOf(GL_TEXTURE_2D, 0, generic, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE), GLenum(GL_NO_ERROR))
            << std::hex << generic;
    EXPECT_EQ(errorOf(GL_TEXTURE_2D, 0, GL_RGBA, 3, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE),
              GLenum(GL_INVALID_VALUE));
    EXPECT_EQ(errorOf(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE),
              GLenum(GL_INVALID_VALUE));
    // Depth or stencil data for a colour texture (the only kind here), as Mesa answers it.
    EXPECT_EQ(errorOf(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE),
              GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(errorOf(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE),
              GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(errorOf(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_DEPTH_COMPONENT, GL_BITMAP),
              GLenum(GL_INVALID_ENUM));
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glTexSubImage2D(GL_TEXTURE_2D, 3, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glBegin(GL_TRIANGLES);
    glBindTexture(GL_TEXTURE_2D, 1);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}

// Found by tests/fuzz: an image wider or taller than GL_MAX_TEXTURE_SIZE was unpacked before the
// size check refused it, reading width x height texels from a buffer GL never reads (1 << 20 squared
// asked for 4 TiB and died in std::bad_alloc).
TEST_F(TextureApi, ImagesLargerThanAnyTextureAreRefusedUnread) {
    const uint8_t texels[4 * 4 * 4] = {};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 1 << 20, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 1 << 30, 0, GL_RGBA, GL_FLOAT, texels);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1 << 20, 1 << 20, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
}

TEST_F(TextureApi, ParameterAndEnvironmentRoundTrips) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 3.0f);
    const float border[4] = {2.0f, -1.0f, 0.5f, 1.0f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    GLint value = 0;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &value);
    EXPECT_EQ(value, GL_MIRRORED_REPEAT);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &value);
    EXPECT_EQ(value, GL_LINEAR_MIPMAP_NEAREST);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &value);
    EXPECT_EQ(value, GL_LINEAR);
    float values[4] = {};
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, values);
    EXPECT_EQ(values[0], 1.0f); // clamped, as Mesa does
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, values);
    EXPECT_EQ(values[0], 1.0f);
    EXPECT_EQ(values[1], 0.0f);
    EXPECT_EQ(values[2], 0.5f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &value);
    EXPECT_EQ(value, GL_ADD);
    const float envColor[4] = {0.25f, 2.0f, -1.0f, 0.5f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColor);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, values);
    EXPECT_EQ(values[0], 0.25f);
    EXPECT_EQ(values[1], 1.0f);
    EXPECT_EQ(values[2], 0.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    // Two RGB rows at the default GL_UNPACK_ALIGNMENT of 4: the first padded to 8 bytes, 14 read.
    const uint8_t texels[8 + 2 * 3] = {};
    glTexImage2D(GL_TEXTURE_2D, 1, 3, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &value);
    EXPECT_EQ(value, 2);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_INTERNAL_FORMAT, &value);
    EXPECT_EQ(value, 3); // reported as given, as Mesa does
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_ALPHA_SIZE, &value);
    EXPECT_EQ(value, 0);
    // Depth and stencil sizes are answered (0: no such textures), as Mesa answers them; no image is
    // kept compressed.
    for (GLenum pname : {GL_TEXTURE_DEPTH_SIZE, GL_TEXTURE_STENCIL_SIZE, GL_TEXTURE_COMPRESSED}) {
        value = -1;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, pname, &value);
        EXPECT_EQ(value, 0) << std::hex << pname;
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// GL 1.2's level range and lambda clamps and GL 1.4's biases: Mesa's defaults, its rounding of a
// fractional level, GL_INVALID_VALUE for a negative one (the state unchanged), the unit's bias stored
// as given.
TEST_F(TextureApi, LevelRangeLodClampsAndBiases) {
    GLint level = -1;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, &level);
    EXPECT_EQ(level, 0);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &level);
    EXPECT_EQ(level, 1000);
    float value = 0;
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, &value);
    EXPECT_EQ(value, -1000.0f);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, &value);
    EXPECT_EQ(value, 1000.0f);
    glGetFloatv(GL_MAX_TEXTURE_LOD_BIAS, &value);
    EXPECT_EQ(value, 16.0f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1.5f);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, &level);
    EXPECT_EQ(level, 2);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, -1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &level);
    EXPECT_EQ(level, 1000);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 0.25f);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, &value);
    EXPECT_EQ(value, 0.25f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, -2.0f);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, &value);
    EXPECT_EQ(value, -2.0f);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 100.0f);
    glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &value);
    EXPECT_EQ(value, 100.0f);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, GL_ADD);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// The base level decides completeness and what is sampled: a texture whose level 0 is missing is
// complete from level 1 on.
TEST_F(TextureApi, BaseLevelIsTheImageSampled) {
    const uint8_t red[2 * 2 * 3] = {255, 0, 0, 255, 0, 0, 255, 0, 0, 255, 0, 0};
    const uint8_t blue[3] = {0, 0, 255};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, red);
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, blue);
    glColor3f(0.5f, 0.5f, 0.5f);
    EXPECT_EQ(drawAndRead(1, 1), (std::vector<uint8_t>{128, 128, 128, 255})); // level 0 undefined
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    EXPECT_EQ(drawAndRead(1, 1), (std::vector<uint8_t>{255, 0, 0, 255})); // levels 1 and 2, magnified
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    EXPECT_EQ(drawAndRead(1, 1), (std::vector<uint8_t>{128, 128, 128, 255})); // base past max: incomplete
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1000);
    EXPECT_EQ(drawAndRead(1, 1), (std::vector<uint8_t>{0, 0, 255, 255}));
}

// GL_PROXY_TEXTURE_2D (GL 1.5 section 3.8.11): a supported image sets the proxy's size and format, a
// too large one zeroes them without an error, a wrong argument is the texture's error and leaves
// them; the bound texture never changes, and a display list does not keep the command.
TEST_F(TextureApi, ProxyTextureAnswersWithoutATexture) {
    const auto proxyWidth = [] {
        GLint width = -1;
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
        return width;
    };
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(proxyWidth(), 64);
    GLint value = 0;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &value);
    EXPECT_EQ(value, GL_RGBA);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &value);
    EXPECT_EQ(value, 0); // the bound texture is untouched
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, -8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT_8_8_8_8,
                 nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(proxyWidth(), 64);
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, maxSize * 2, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(proxyWidth(), 0);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glEndList();
    EXPECT_EQ(proxyWidth(), 16); // run at once, not compiled
    glTexParameteri(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM)); // proxies have no parameters
    glDeleteLists(list, 1);
}

// GL_TEXTURE_1D: its own binding and default texture, a name keeps its first target, an image one
// row high sampled along s alone, and GL_TEXTURE_2D first where its texture is complete.
TEST_F(TextureApi, OneDimensionalTextures) {
    GLuint names[2] = {0, 0};
    glGenTextures(2, names);
    glBindTexture(GL_TEXTURE_1D, names[0]);
    GLint value = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_1D, &value);
    EXPECT_EQ(GLuint(value), names[0]);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION)); // a 1D texture now
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &value);
    EXPECT_EQ(value, 0);
    // Red, blue (and a third texel for the 3-wide image, which is read though refused).
    const uint8_t texels[3 * 3] = {255, 0, 0, 0, 0, 255, 0, 0, 0};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 3, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE)); // not a power of two
    glTexImage1D(GL_TEXTURE_2D, 0, GL_RGB, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH, &value);
    EXPECT_EQ(value, 2);
    glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_HEIGHT, &value);
    EXPECT_EQ(value, 1);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_1D);
    EXPECT_EQ(drawAndRead(1, 6), (std::vector<uint8_t>{255, 0, 0, 255})); // s < 0.5, any t
    EXPECT_EQ(drawAndRead(6, 1), (std::vector<uint8_t>{0, 0, 255, 255}));
    // The 2D default texture: complete once its min filter needs no mipmaps; then it is used.
    const uint8_t green[2 * 2 * 3] = {0, 255, 0, 0, 255, 0, 0, 255, 0, 0, 255, 0};
    glBindTexture(GL_TEXTURE_2D, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, green); // no level 1
    glEnable(GL_TEXTURE_2D);
    EXPECT_EQ(drawAndRead(1, 6), (std::vector<uint8_t>{255, 0, 0, 255})); // incomplete: the 1D texture
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    EXPECT_EQ(drawAndRead(1, 6), (std::vector<uint8_t>{0, 255, 0, 255}));
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &names[0]);
    glGetIntegerv(GL_TEXTURE_BINDING_1D, &value);
    EXPECT_EQ(value, 0); // deleting the bound texture binds 0
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(TextureApi, TexturedQuadShowsTheTexelsAndIncompleteTexturesAreIgnored) {
    const uint8_t texels[2 * 2 * 3] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glColor3f(0.5f, 0.5f, 0.5f);
    // The default min filter needs mipmaps this texture lacks: incomplete, the quad stays grey.
    EXPECT_EQ(drawAndRead(1, 1), (std::vector<uint8_t>{128, 128, 128, 255}));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    EXPECT_EQ(drawAndRead(1, 1), (std::vector<uint8_t>{255, 0, 0, 255}));
    EXPECT_EQ(drawAndRead(6, 6), (std::vector<uint8_t>{255, 255, 0, 255}));
}

TEST_F(TextureApi, DisplayListKeepsTheImageAsCompiled) {
    uint8_t texel[4] = {10, 20, 30, 255};
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    glEndList();
    texel[0] = 99; // the list copied the pixels when it was compiled
    GLint width = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
    EXPECT_EQ(width, 0); // GL_COMPILE did not execute
    glCallList(list);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
    EXPECT_EQ(width, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    EXPECT_EQ(drawAndRead(3, 3), (std::vector<uint8_t>{10, 20, 30, 255}));
}

} // namespace

namespace {

// Colour sources of other types than GL_UNSIGNED_BYTE are rounded to 8 bits (piglit's checkerboard
// textures come as GL_FLOAT); a packed type of another component count is GL_INVALID_OPERATION.
TEST_F(TextureApi, FloatAndShortSourcesAreRoundedToTexels) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    const float texels[4] = {0.25f, 1.0f, 0.0f, 1.0f};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_FLOAT, texels);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(drawAndRead(3, 3), (std::vector<uint8_t>{64, 255, 0, 255}));
    const GLushort luminance[1] = {0x8000};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_LUMINANCE, GL_UNSIGNED_SHORT, luminance);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(drawAndRead(3, 3), (std::vector<uint8_t>{128, 128, 128, 255}));
    const GLushort packed[1] = {0};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, packed);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}

} // namespace
