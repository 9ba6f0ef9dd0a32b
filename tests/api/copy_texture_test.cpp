// glCopyTexImage2D, glCopyTexSubImage2D (GL 1.5 section 3.8.2) and glGetTexImage (6.1.4) through the
// exported API.
#include "gl_context_fixture.h"

#include <GL/glext.h>

namespace {

using CopyTextureApi = swgl::test::GlContextTest;

void fillLeftRed() {
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1, 0, 0, 0.5f);
    glRectf(-1, -1, 0, 1); // left half of the 16 x 16 surface
}

TEST_F(CopyTextureApi, CopyTexImageReadsTheFramebufferAndGetTexImageReturnsIt) {
    fillLeftRed();
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 0, 4, 2, 0);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    uint8_t texels[4 * 2 * 4] = {};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    EXPECT_EQ(texels[0], 255);
    EXPECT_EQ(texels[3], 128);
    EXPECT_EQ(texels[2 * 4 + 2], 255); // x = 8: blue
    EXPECT_EQ(texels[2 * 4 + 0], 0);
    GLint width = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
    EXPECT_EQ(width, 4);
}

TEST_F(CopyTextureApi, CopyTexSubImageReplacesARegion) {
    fillLeftRed();
    const uint8_t green[4 * 4 * 4] = {};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, green);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, 0, 0, 2, 1);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    uint8_t texels[4 * 4 * 3] = {};
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    EXPECT_EQ(texels[(2 * 4 + 1) * 3], 255);
    EXPECT_EQ(texels[(2 * 4 + 0) * 3], 0);
    EXPECT_EQ(texels[(1 * 4 + 1) * 3], 0);
}

TEST_F(CopyTextureApi, Errors) {
    glCopyTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glCopyTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 0, 0, 4, 4, 0);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glCopyTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 0, 0, 4, 4, 0);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1); // no image yet
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 3, 0, 0, 0, 2, 1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    uint8_t out[64] = {};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_BITMAP, out);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM)); // proxies have no texels
}

TEST_F(CopyTextureApi, GetTexImageReturnsLuminanceAsRedOnly) {
    const uint8_t luminance[4] = {64, 64, 64, 64};
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 2, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, luminance);
    uint8_t rgba[16] = {};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    EXPECT_EQ(rgba[0], 64);
    EXPECT_EQ(rgba[1], 0);
    EXPECT_EQ(rgba[2], 0);
    EXPECT_EQ(rgba[3], 255);
    uint8_t l[4] = {};
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, l);
    EXPECT_EQ(l[3], 64); // L = R, not R + G + B
}

} // namespace
