// The OSMesa API against Mesa 22's observable behaviour (measured with the same calls on Mesa's
// libOSMesa.so.8): when the user buffer is written, row order, formats, depth buffer access, sizes.
// Where ours differs on purpose, the test says so.

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace {

constexpr int kWidth = 8, kHeight = 4;

// Owns a context made current on `buffer`; unbinds and destroys it at the end of the test.
class CurrentContext {
  public:
    CurrentContext(GLenum format, void* buffer, GLenum type, int width, int height, int depthBits = 24,
                   int stencilBits = 8)
        : context_(OSMesaCreateContextExt(format, depthBits, stencilBits, 0, nullptr)) {
        made_ = context_ && OSMesaMakeCurrent(context_, buffer, type, width, height);
    }
    ~CurrentContext() {
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        if (context_) OSMesaDestroyContext(context_);
    }
    OSMesaContext handle() const { return context_; }
    bool made() const { return made_; }

  private:
    OSMesaContext context_;
    bool made_ = false;
};

// A red triangle covering the lower-left half of the viewport.
void drawLowerLeftTriangle() {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(-1, 1);
    glEnd();
}

TEST(OSMesa, BufferIsWrittenOnFlushAndFinishOnly) {
    std::vector<uint8_t> buffer(kWidth * kHeight * 4, 0x55);
    CurrentContext context(OSMESA_RGBA, buffer.data(), GL_UNSIGNED_BYTE, kWidth, kHeight);
    ASSERT_TRUE(context.made());
    EXPECT_EQ(buffer[0], 0x55) << "making a context current must not touch the buffer";
    drawLowerLeftTriangle();
    EXPECT_EQ(buffer[0], 0x55) << "drawing alone does not write the user buffer (as in Mesa)";
    glFlush();
    const uint8_t red[4] = {255, 0, 0, 255};
    EXPECT_EQ(std::memcmp(buffer.data(), red, 4), 0) << "row 0 is the bottom row (OSMESA_Y_UP)";
    // The top-right pixel was never drawn: the whole buffer is overwritten with the framebuffer, which
    // starts out transparent black, not with what the user's buffer held.
    const uint8_t* topRight = &buffer[(kWidth * kHeight - 1) * 4];
    EXPECT_EQ(topRight[0] | topRight[1] | topRight[2] | topRight[3], 0);
    std::fill(buffer.begin(), buffer.end(), 0x66);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_EQ(buffer[0], 0x66);
    glFinish();
    const uint8_t blue[4] = {0, 0, 255, 255};
    EXPECT_EQ(std::memcmp(buffer.data(), blue, 4), 0);
}

TEST(OSMesa, YUpFalsePutsTheTopRowFirst) {
    std::vector<uint8_t> buffer(kWidth * kHeight * 4, 0);
    CurrentContext context(OSMESA_RGBA, buffer.data(), GL_UNSIGNED_BYTE, kWidth, kHeight);
    ASSERT_TRUE(context.made());
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    GLint yUp = -1;
    OSMesaGetIntegerv(OSMESA_Y_UP, &yUp);
    EXPECT_EQ(yUp, 0);
    drawLowerLeftTriangle();
    glFinish();
    EXPECT_EQ(buffer[(kWidth - 1) * 4], 0) << "the first row is the top row: its right end is outside";
    EXPECT_EQ(buffer[(kHeight - 1) * kWidth * 4], 255) << "the last row is the bottom row";
}

TEST(OSMesa, RowLengthSpacesTheRows) {
    constexpr int kRowLength = 12;
    std::vector<uint8_t> buffer(kRowLength * kHeight * 4, 0x77);
    CurrentContext context(OSMESA_RGBA, buffer.data(), GL_UNSIGNED_BYTE, kWidth, kHeight);
    ASSERT_TRUE(context.made());
    OSMesaPixelStore(OSMESA_ROW_LENGTH, kRowLength);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    EXPECT_EQ(buffer[(kRowLength + 0) * 4 + 1], 255) << "row 1 starts ROW_LENGTH pixels in";
    EXPECT_EQ(buffer[(kWidth)*4], 0x77) << "pixels past the width in a row are left alone";
}

TEST(OSMesa, FormatsPutChannelsInTheirOrder) {
    struct Case {
        GLenum format;
        int bytesPerPixel;
        uint8_t expected[4];
    };
    // A clear to (r, g, b, a) = (10, 20, 30, 40) / 255.
    const Case cases[] = {{OSMESA_RGBA, 4, {10, 20, 30, 40}},
                          {OSMESA_BGRA, 4, {30, 20, 10, 40}},
                          {OSMESA_ARGB, 4, {40, 10, 20, 30}},
                          {OSMESA_RGB, 3, {10, 20, 30, 0}},
                          // Mesa 22 refuses OSMESA_BGR in OSMesaMakeCurrent; we accept it.
                          {OSMESA_BGR, 3, {30, 20, 10, 0}}};
    for (const Case& c : cases) {
        std::vector<uint8_t> buffer(kWidth * kHeight * 4, 0);
        CurrentContext context(c.format, buffer.data(), GL_UNSIGNED_BYTE, kWidth, kHeight);
        ASSERT_TRUE(context.made()) << std::hex << c.format;
        glClearColor(10 / 255.0f, 20 / 255.0f, 30 / 255.0f, 40 / 255.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        for (int i = 0; i < c.bytesPerPixel; ++i)
            EXPECT_EQ(buffer[i], c.expected[i]) << "format " << std::hex << c.format << " byte " << i;
    }
}

TEST(OSMesa, UnsupportedTypesAndSizesAreRefused) {
    std::vector<uint8_t> buffer(64 * 64 * 4, 0);
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(context, nullptr);
    EXPECT_FALSE(OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_SHORT_5_6_5, 8, 8));
    EXPECT_FALSE(OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, 0, 8));
    EXPECT_FALSE(OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, 8, 20000));
    EXPECT_FALSE(OSMesaMakeCurrent(context, nullptr, GL_UNSIGNED_BYTE, 8, 8));
    EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
    EXPECT_EQ(OSMesaCreateContextExt(0x1234, 24, 8, 0, nullptr), nullptr);
    OSMesaDestroyContext(context);
}

TEST(OSMesa, DepthBufferIsPackedZ24S8) {
    std::vector<uint8_t> buffer(kWidth * kHeight * 4, 0);
    CurrentContext context(OSMESA_RGBA, buffer.data(), GL_UNSIGNED_BYTE, kWidth, kHeight);
    ASSERT_TRUE(context.made());
    glClearDepth(0.5);
    glClearStencil(3);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    GLint width = 0, height = 0, bytesPerValue = 0;
    void* depth = nullptr;
    ASSERT_TRUE(OSMesaGetDepthBuffer(context.handle(), &width, &height, &bytesPerValue, &depth));
    EXPECT_EQ(width, kWidth);
    EXPECT_EQ(height, kHeight);
    EXPECT_EQ(bytesPerValue, 4);
    // Measured on Mesa: 0x03800000 — stencil in the high byte, depth 0.5 as 0x800000 in the low 24 bits.
    EXPECT_EQ(static_cast<const uint32_t*>(depth)[0], 0x03800000u);
}

TEST(OSMesa, DepthBitsFollowMesasChoice) {
    struct Case {
        int depthBits, stencilBits, expectedDepth, expectedStencil, bytesPerValue;
    };
    // Measured on Mesa 22 with OSMesaCreateContextExt.
    const Case cases[] = {{0, 0, 0, 0, 0},   {16, 0, 16, 0, 2}, {24, 0, 24, 0, 4},
                          {32, 0, 24, 0, 4}, {16, 8, 24, 8, 4}, {0, 8, 0, 8, 0}};
    std::vector<uint8_t> buffer(kWidth * kHeight * 4, 0);
    for (const Case& c : cases) {
        CurrentContext context(OSMESA_RGBA, buffer.data(), GL_UNSIGNED_BYTE, kWidth, kHeight, c.depthBits,
                               c.stencilBits);
        ASSERT_TRUE(context.made());
        GLint depthBits = -1, stencilBits = -1;
        glGetIntegerv(GL_DEPTH_BITS, &depthBits);
        glGetIntegerv(GL_STENCIL_BITS, &stencilBits);
        EXPECT_EQ(depthBits, c.expectedDepth) << c.depthBits << "/" << c.stencilBits;
        EXPECT_EQ(stencilBits, c.expectedStencil) << c.depthBits << "/" << c.stencilBits;
        GLint width, height, bytesPerValue = -1;
        void* depth;
        const bool haveDepth =
            OSMesaGetDepthBuffer(context.handle(), &width, &height, &bytesPerValue, &depth);
        EXPECT_EQ(haveDepth, c.expectedDepth > 0);
        EXPECT_EQ(bytesPerValue, c.bytesPerValue);
    }
}

TEST(OSMesa, ColorBufferAndIntegerQueries) {
    std::vector<uint8_t> buffer(kWidth * kHeight * 4, 0);
    CurrentContext context(OSMESA_RGBA, buffer.data(), GL_UNSIGNED_BYTE, kWidth, kHeight);
    ASSERT_TRUE(context.made());
    EXPECT_EQ(OSMesaGetCurrentContext(), context.handle());
    GLint width, height, format;
    void* color = nullptr;
    ASSERT_TRUE(OSMesaGetColorBuffer(context.handle(), &width, &height, &format, &color));
    EXPECT_EQ(color, buffer.data());
    EXPECT_EQ(format, GLint(OSMESA_RGBA));
    GLint value = 0;
    OSMesaGetIntegerv(OSMESA_WIDTH, &value);
    EXPECT_EQ(value, kWidth);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &value);
    EXPECT_EQ(value, kHeight);
    OSMesaGetIntegerv(OSMESA_TYPE, &value);
    EXPECT_EQ(value, GLint(GL_UNSIGNED_BYTE));
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &value);
    EXPECT_EQ(value, 16384);
}

TEST(OSMesa, ViewportIsSetOnlyByTheFirstMakeCurrent) {
    std::vector<uint8_t> small(kWidth * kHeight * 4, 0), large(16 * 16 * 4, 0);
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(context, small.data(), GL_UNSIGNED_BYTE, kWidth, kHeight));
    GLint viewport[4];
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(viewport[2], kWidth);
    EXPECT_EQ(viewport[3], kHeight);
    ASSERT_TRUE(OSMesaMakeCurrent(context, large.data(), GL_UNSIGNED_BYTE, 16, 16));
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(viewport[2], kWidth) << "Mesa keeps the first viewport";
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context);
}

TEST(OSMesa, ProcAddressCoversGlAndOSMesa) {
    EXPECT_NE(OSMesaGetProcAddress("glBegin"), nullptr);
    EXPECT_NE(OSMesaGetProcAddress("OSMesaCreateContext"), nullptr);
    EXPECT_EQ(OSMesaGetProcAddress("glNotAFunctionAtAll"), nullptr)
        << "Mesa returns a dynamic stub; we do not";
    EXPECT_EQ(OSMesaGetProcAddress(nullptr), nullptr);
}

TEST(OSMesa, CreateContextAttribsRefusesWhatWeCannotBe) {
    const int core[] = {OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
    EXPECT_EQ(OSMesaCreateContextAttribs(core, nullptr), nullptr);
    const int gl3[] = {OSMESA_CONTEXT_MAJOR_VERSION, 3, 0};
    EXPECT_EQ(OSMesaCreateContextAttribs(gl3, nullptr), nullptr);
    const int compat[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 16, 0};
    OSMesaContext context = OSMesaCreateContextAttribs(compat, nullptr);
    EXPECT_NE(context, nullptr);
    OSMesaDestroyContext(context);
}

TEST(OSMesa, CallsWithoutAContextDoNothing) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    GLint value = 42;
    OSMesaGetIntegerv(OSMESA_WIDTH, &value);
    EXPECT_EQ(value, 42);
    glClear(GL_COLOR_BUFFER_BIT);
    drawLowerLeftTriangle();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

} // namespace
