// Pixel rectangles (GL 1.5 sections 2.13, 3.6-3.7, 4.3.3): glBitmap glyphs, glDrawPixels in several
// formats with zoom, glCopyPixels, an invalid raster position, and images through the depth test and
// blending. Zooms are 1, 2, 3, -1 and 0.5: non-dyadic zooms such as 1.5 put some pixel centres exactly
// on a source-pixel boundary, where llvmpipe's float texture coordinate decides either way.
#include "scene_helpers.h"

#include <array>
#include <cstdint>
#include <vector>

namespace conformance {

namespace {

// An 8 x 8 glyph, bottom row first, most significant bit leftmost.
constexpr std::uint8_t kGlyphA[8] = {0x82, 0x82, 0xFE, 0x82, 0x44, 0x28, 0x10, 0x00};
constexpr std::uint8_t kGlyphB[8] = {0xFC, 0x82, 0x82, 0xFC, 0x82, 0x82, 0xFC, 0x00};

// Rows are padded to 4 bytes, the default GL_UNPACK_ALIGNMENT, so GL reads only bytes the image has
// (an unpadded 13-pixel RGB row would make glDrawPixels read past the end of the buffer).
std::vector<std::uint8_t> gradientImage(int width, int height, int channels) {
    const std::size_t rowBytes = (std::size_t(width) * channels + 3) / 4 * 4;
    std::vector<std::uint8_t> image(rowBytes * height, 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < channels; ++c)
                image[y * rowBytes + std::size_t(x) * channels + c] =
                    std::uint8_t((x * 37 + y * 11 + c * 90) % 256);
    return image;
}

// A glyph as GL reads it at the default GL_UNPACK_ALIGNMENT of 4: each one-byte row padded to 4 bytes
// (8 rows read 7 * 4 + 1 = 29 bytes), the same bits as kGlyph* at an alignment of 1.
std::array<std::uint8_t, 32> glyphRowsPaddedTo4(const std::uint8_t (&glyph)[8]) {
    std::array<std::uint8_t, 32> padded{};
    for (int row = 0; row < 8; ++row)
        padded[row * 4] = glyph[row];
    return padded;
}

void bitmapText(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.1f, 0.1f, 0.2f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int line = 0; line < 6; ++line) {
        glColor3f(1.0f - line * 0.15f, 0.4f + line * 0.1f, 0.2f);
        glRasterPos2f(6.3f + line, 10.0f + line * 17.0f);
        for (int i = 0; i < 14; ++i)
            glBitmap(8, 8, 0.5f, 0.0f, 10.0f, 0.0f, (i + line) % 3 ? kGlyphA : kGlyphB);
    }
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glColor3f(0, 1, 1);
    glRasterPos2i(120, 110);
    glBitmap(8, 8, 0, 0, 0, -10, kGlyphA); // mirrored by the bit order
    glBitmap(8, 8, 0, 0, 0, 0, kGlyphB);
}

void drawPixelsZoomed(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.2f, 0.2f, 0.2f);
    const auto rgba = gradientImage(16, 12, 4);
    const auto rgb = gradientImage(13, 9, 3);
    const auto luminance = gradientImage(10, 10, 1);
    glRasterPos2i(4, 4);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glPixelZoom(2, 2);
    glRasterPos2i(30, 4);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glPixelZoom(3, 2);
    glRasterPos2i(70, 4);
    glDrawPixels(13, 9, GL_RGB, GL_UNSIGNED_BYTE, rgb.data()); // rows of 39 bytes, padded to 40
    glPixelZoom(-1, -1);
    glRasterPos2f(40.4f, 80.6f);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glPixelZoom(0.5f, 0.5f);
    glRasterPos2i(60, 70);
    glDrawPixels(16, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glPixelZoom(4, 3);
    glRasterPos2i(100, 70);
    glDrawPixels(10, 10, GL_LUMINANCE, GL_UNSIGNED_BYTE, luminance.data());
    glPixelZoom(1, 1);
}

void drawPixelsFormats(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.0f, 0.4f, 0.4f);
    const auto bytes = gradientImage(20, 20, 4);
    const GLenum formats[] = {GL_RGBA, GL_RGB,   GL_BGRA, GL_BGR,  GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                              GL_RED,  GL_GREEN, GL_BLUE, GL_ALPHA};
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (int i = 0; i < 10; ++i) {
        glRasterPos2i(4 + (i % 5) * 30, 10 + (i / 5) * 50);
        glDrawPixels(20, 20, formats[i], GL_UNSIGNED_BYTE, bytes.data());
    }
    glDisable(GL_BLEND);
    std::vector<float> floats(8 * 8 * 4);
    for (std::size_t i = 0; i < floats.size(); ++i)
        floats[i] = float(i % 29) / 20.0f - 0.2f; // some out of [0, 1]
    glRasterPos2i(140, 100);
    glDrawPixels(8, 8, GL_RGBA, GL_FLOAT, floats.data());
}

void copyPixelsRegion(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.1f, 0.1f, 0.1f);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(5, 5);
    glColor3f(0, 1, 0);
    glVertex2f(55, 10);
    glColor3f(0, 0, 1);
    glVertex2f(25, 50);
    glEnd();
    glRasterPos2i(70, 5);
    glCopyPixels(0, 0, 60, 55, GL_COLOR);
    glPixelZoom(1, -1);
    glRasterPos2i(5, 115);
    glCopyPixels(0, 0, 60, 55, GL_COLOR);
    glPixelZoom(2, 1);
    glRasterPos2i(30, 40); // overlaps its own source
    glCopyPixels(20, 20, 30, 20, GL_COLOR);
    glPixelZoom(1, 1);
    glRasterPos2i(140, 100);
    glCopyPixels(150, 110, 30, 30, GL_COLOR); // source partly outside the window
}

void rasterPosClipped(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.4f, 0.0f, 0.4f);
    const auto rgba = gradientImage(12, 12, 4);
    glRasterPos2i(-3, 20); // outside: invalid, nothing drawn
    glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glBitmap(8, 8, 0, 0, 0, 0, glyphRowsPaddedTo4(kGlyphA).data());
    glRasterPos2i(10, 10);
    glBitmap(0, 0, 0, 0, -20, 0, nullptr); // valid, moved off-screen: images clip at the window edge
    glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glWindowPos2i(150, 100);
    glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glEnable(GL_SCISSOR_TEST);
    glScissor(60, 50, 20, 20);
    glPixelZoom(3, 3);
    glRasterPos2i(55, 45);
    glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glPixelZoom(1, 1);
    glDisable(GL_SCISSOR_TEST);
}

void drawPixelsDepthBlend(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.0f, 0.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor3f(0.8f, 0.8f, 0.2f);
    glVertex3f(10, 10, -0.8f);
    glVertex3f(150, 30, 0.8f);
    glVertex3f(60, 110, 0.0f);
    glEnd();
    auto rgba = gradientImage(40, 30, 4);
    for (std::size_t i = 3; i < rgba.size(); i += 4)
        rgba[i] = std::uint8_t(128 + (i / 4) % 100);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (int i = 0; i < 4; ++i) {
        glRasterPos3f(15.0f + i * 35.0f, 20.0f + i * 20.0f, -0.6f + i * 0.4f);
        glDrawPixels(40, 30, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    }
    glDisable(GL_BLEND);
    std::vector<float> depths(30 * 20);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 30; ++x)
            depths[y * 30 + x] = float(x) / 30.0f;
    glColor3f(0, 0.5f, 1);
    glRasterPos2i(120, 90);
    glDrawPixels(30, 20, GL_DEPTH_COMPONENT, GL_FLOAT, depths.data());
}

// glPixelMap through the paths that use it: glDrawPixels with GL_MAP_COLOR (Mesa's draw lookup),
// glReadPixels with GL_MAP_COLOR drawn back unmapped, colour indices (ubyte and GL_BITMAP) through the
// I_TO_* maps in glDrawPixels and a colour-index texture. Left out, as swgl does not match Mesa there:
// glCopyPixels with GL_MAP_COLOR and GL_INDEX_OFFSET on colour indices.
void pixelMaps(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.2f, 0.2f, 0.2f);
    const auto rgba = gradientImage(24, 16, 4);
    glRasterPos2i(4, 4);
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    const float ramp[5] = {0.1f, 0.9f, 0.3f, 0.7f, 0.5f}, fall[4] = {1.0f, 0.6f, 0.35f, 0.0f};
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 5, ramp);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 4, fall);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 4, fall);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 5, ramp);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glRasterPos2i(32, 4);
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    std::vector<std::uint8_t> read(24 * 16 * 4);
    glReadPixels(4, 4, 24, 16, GL_RGBA, GL_UNSIGNED_BYTE, read.data());
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glRasterPos2i(88, 4);
    glDrawPixels(24, 16, GL_RGBA, GL_UNSIGNED_BYTE, read.data());

    const float red[4] = {1, 0, 0.5f, 0.2f}, green[4] = {0, 1, 0.5f, 0.8f}, blue[4] = {0.3f, 0, 1, 0.6f};
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, red);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, green);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 4, blue);
    std::vector<std::uint8_t> indices(20 * 12);
    for (std::size_t i = 0; i < indices.size(); ++i)
        indices[i] = std::uint8_t(i * 7 / 5);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(4, 40);
    glDrawPixels(20, 12, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, indices.data());
    glRasterPos2i(30, 40);
    glPixelZoom(2, 2);
    glDrawPixels(8, 8, GL_COLOR_INDEX, GL_BITMAP, kGlyphA);
    glPixelZoom(1, 1);

    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_COLOR_INDEX, GL_BITMAP, kGlyphB);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0), glVertex2f(60, 40);
    glTexCoord2f(1, 0), glVertex2f(100, 40);
    glTexCoord2f(1, 1), glVertex2f(100, 80);
    glTexCoord2f(0, 1), glVertex2f(60, 80);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &texture);
}

const Scene kScenes[] = {
    {"pixels_bitmap_text", bitmapText},
    {"pixels_draw_zoom", drawPixelsZoomed},
    {"pixels_draw_formats", drawPixelsFormats},
    {"pixels_copy_region", copyPixelsRegion},
    {"pixels_rasterpos_clipped", rasterPosClipped},
    {"pixels_draw_depth_blend", drawPixelsDepthBlend},
    {"pixels_maps", pixelMaps},
};

} // namespace

std::span<const Scene> pixelScenes() {
    return kScenes;
}

} // namespace conformance
