#include "png_image.h"

#include <GL/gl.h>

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstring>

namespace demos {

bool writePngBottomUp(const std::string& path, int width, int height,
                      const std::vector<unsigned char>& rgba) {
    const size_t rowBytes = size_t(width) * 4;
    if (rgba.size() < rowBytes * height) return false;
    std::vector<unsigned char> topDown(rowBytes * height);
    for (int y = 0; y < height; ++y)
        std::memcpy(&topDown[y * rowBytes], &rgba[(height - 1 - y) * rowBytes], rowBytes);
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return false;
    const OIIO::ImageSpec spec(width, height, 4, OIIO::TypeDesc::UINT8);
    return out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, topDown.data()) && out->close();
}

bool saveFramebufferPng(const std::string& path, int width, int height) {
    std::vector<unsigned char> rgba(size_t(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
        std::fprintf(stderr, "glReadPixels failed: GL error 0x%04x\n", error);
        return false;
    }
    return writePngBottomUp(path, width, height, rgba);
}

} // namespace demos
