#pragma once
// The object behind an OSMesaContext handle: a GL context plus the user's buffer it renders into.
// Rendering goes to an internal Framebuffer; glFlush/glFinish copy it to the user's buffer in the
// user's format, which is when Mesa 22's OSMesa writes the buffer too (measured: the buffer is
// untouched by drawing and clearing until one of them, then fully overwritten).

#include "context/context.h"
#include "context/framebuffer.h"

#include <GL/gl.h>

#include <memory>
#include <vector>

namespace swgl::platform {

class OSMesaSurface : public context::PlatformHooks {
  public:
    OSMesaSurface(GLenum format, int depthBits, int stencilBits, int accumBits);
    // Unbinds first: gl outlives framebuffer (members go in reverse order) and must not point at it.
    ~OSMesaSurface() override { context::bindDrawSurface(gl, nullptr); }

    // OSMesaMakeCurrent's work. Returns false for an unsupported format/type or size.
    bool bind(void* buffer, GLenum type, int width, int height);
    void flush(context::Context& ctx) override;

    context::Context gl;
    GLenum format;
    int depthBits, stencilBits, accumBits;
    void* userBuffer = nullptr;
    GLenum userType = GL_UNSIGNED_BYTE;
    int width = 0, height = 0;
    int rowLength = 0; // OSMESA_ROW_LENGTH in pixels; 0 means the buffer's width
    bool yUp = true;   // OSMESA_Y_UP: row 0 of the user buffer is the bottom of the image
    bool colorClamp = true;
    std::unique_ptr<context::Framebuffer> framebuffer;
    std::vector<uint32_t> packedDepth; // what OSMesaGetDepthBuffer hands out

  private:
    void copyRowToUser(int y);
};

// Supported (format, type) pairs for the user's buffer, as Mesa 22 accepts them plus OSMESA_BGR.
bool isSupportedFormat(GLenum format, GLenum type);

// Bytes per pixel of the user buffer.
int bytesPerPixel(GLenum format, GLenum type);

} // namespace swgl::platform
