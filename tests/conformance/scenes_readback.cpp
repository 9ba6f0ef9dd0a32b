// glReadPixels in several formats and types. Each scene draws a pattern in the left half, reads it back
// and encodes what it read into the right half (one point per pixel), so the read shows in the image.
#include "scene_helpers.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace conformance {

namespace {

constexpr int kHalfWidth = 80;

void drawPattern(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.1f, 0.2f, 0.3f);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1);
    glVertex3f(4, 4, -0.9f);
    glColor4f(0, 1, 0, 0.6f);
    glVertex3f(76, 10, 0.2f);
    glColor4f(0, 0, 1, 0.3f);
    glVertex3f(30, 116, 0.9f);
    glColor4f(1, 1, 0, 1);
    glVertex3f(10, 80, 0.5f);
    glColor4f(1, 0, 1, 0.8f);
    glVertex3f(78, 60, -0.5f);
    glColor4f(0, 1, 1, 0.1f);
    glVertex3f(70, 118, -0.2f);
    glEnd();
}

void drawRightHalf(const Canvas& canvas, const std::vector<std::uint8_t>& rgba) {
    glDisable(GL_DEPTH_TEST);
    drawPixelBlock(kHalfWidth, 0, kHalfWidth, canvas.height, rgba.data());
}

void readRgbaUnsignedByte(const Canvas& canvas) {
    drawPattern(canvas);
    std::vector<std::uint8_t> rgba(std::size_t(kHalfWidth) * canvas.height * 4);
    glReadPixels(0, 0, kHalfWidth, canvas.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    drawRightHalf(canvas, rgba);
}

// A width of 77 makes each RGB row 231 bytes: with the default GL_PACK_ALIGNMENT of 4 rows are padded
// to 232, which the unpacking below relies on.
void readRgbUnsignedByte(const Canvas& canvas) {
    drawPattern(canvas);
    constexpr int width = 77, rowBytes = (width * 3 + 3) / 4 * 4;
    std::vector<std::uint8_t> rgb(std::size_t(rowBytes) * canvas.height, 0);
    glReadPixels(1, 0, width, canvas.height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    std::vector<std::uint8_t> rgba(std::size_t(kHalfWidth) * canvas.height * 4, 0);
    for (int y = 0; y < canvas.height; ++y) {
        for (int x = 0; x < width; ++x) {
            for (int c = 0; c < 3; ++c)
                rgba[(y * kHalfWidth + x) * 4 + c] = rgb[y * rowBytes + x * 3 + c];
            rgba[(y * kHalfWidth + x) * 4 + 3] = 255;
        }
    }
    drawRightHalf(canvas, rgba);
}

// BGRA bytes drawn as if they were RGBA: red and blue swap places in the right half.
void readBgraUnsignedByte(const Canvas& canvas) {
    drawPattern(canvas);
    std::vector<std::uint8_t> bgra(std::size_t(kHalfWidth) * canvas.height * 4);
    glReadPixels(0, 0, kHalfWidth, canvas.height, GL_BGRA, GL_UNSIGNED_BYTE, bgra.data());
    drawRightHalf(canvas, bgra);
}

std::uint8_t toUnsignedByte(float value) {
    return std::uint8_t(std::lround(std::fmin(std::fmax(value, 0.0f), 1.0f) * 255.0f));
}

void readRgbaFloat(const Canvas& canvas) {
    drawPattern(canvas);
    std::vector<float> rgba(std::size_t(kHalfWidth) * canvas.height * 4);
    glReadPixels(0, 0, kHalfWidth, canvas.height, GL_RGBA, GL_FLOAT, rgba.data());
    std::vector<std::uint8_t> encoded(rgba.size());
    // Inverted, so a float path that merely copies the byte image cannot pass by accident.
    for (std::size_t i = 0; i < rgba.size(); ++i)
        encoded[i] = toUnsignedByte(1.0f - rgba[i]);
    drawRightHalf(canvas, encoded);
}

// Depth read as unsigned bytes (red) and as floats (green: the top 8 bits, blue: the next 8 bits).
void readDepth(const Canvas& canvas) {
    drawPattern(canvas);
    const std::size_t count = std::size_t(kHalfWidth) * canvas.height;
    std::vector<std::uint8_t> depthBytes(count);
    std::vector<float> depthFloats(count);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, kHalfWidth, canvas.height, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, depthBytes.data());
    glReadPixels(0, 0, kHalfWidth, canvas.height, GL_DEPTH_COMPONENT, GL_FLOAT, depthFloats.data());
    std::vector<std::uint8_t> encoded(count * 4);
    for (std::size_t i = 0; i < count; ++i) {
        const float scaled = depthFloats[i] * 255.0f;
        encoded[i * 4 + 0] = depthBytes[i];
        encoded[i * 4 + 1] = std::uint8_t(std::fmin(std::floor(scaled), 255.0f));
        encoded[i * 4 + 2] = toUnsignedByte(scaled - std::floor(scaled));
        encoded[i * 4 + 3] = 255;
    }
    drawRightHalf(canvas, encoded);
}

constexpr Scene kScenes[] = {
    {"readpixels_rgba_ubyte", readRgbaUnsignedByte},
    {"readpixels_rgb_ubyte", readRgbUnsignedByte},
    {"readpixels_bgra_ubyte", readBgraUnsignedByte},
    {"readpixels_rgba_float", readRgbaFloat},
    {"readpixels_depth", readDepth},
};

} // namespace

std::span<const Scene> readbackScenes() {
    return kScenes;
}

} // namespace conformance
