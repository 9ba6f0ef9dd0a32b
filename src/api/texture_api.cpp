// Texture objects, images, parameters and the texture environment of unit 0 (GL 1.5 sections
// 3.8.1-3.8.13, 6.1.4). Only GL_TEXTURE_2D: 1D, 3D and cube map targets are GL_INVALID_ENUM here.
// Deviations, kept simple on purpose: a border of 1 and non-power-of-two sizes are GL_INVALID_VALUE
// (GL 1.5 without ARB_texture_non_power_of_two; Mesa accepts both), every internal format stored at
// 8 bits per channel (sources of other types are rounded to it).

#include "api/pixel_image.h"
#include "api/pixel_map.h"
#include "context/draw_buffers.h"
#include "context/submit.h"
#include "context/texture_binding.h"
#include "context/texture_unpack.h"
#include "raster/fixed_point.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <memory>
#include <vector>

using namespace swgl;
using namespace swgl::context;

namespace {

// The application's image as read at call time: RGBA8 colours, or colour indices (GL_COLOR_INDEX),
// which become colours when the command runs, through the pixel maps then current.
struct SourceImage {
    std::vector<uint8_t> rgba;
    std::vector<int64_t> indices;
    bool colorIndex = false;
};
using Texels = std::shared_ptr<const SourceImage>;

bool isPowerOfTwo(int value) {
    return value == 0 || (value & (value - 1)) == 0;
}

// The checks every level-taking command makes: `target` is the one it accepts (GL_TEXTURE_1D for the
// 1D commands, GL_TEXTURE_2D for the others), the level in range.
bool checkTargetAndLevel(Context& ctx, GLenum target, GLenum accepted, GLint level) {
    if (target != accepted) return setError(ctx, GL_INVALID_ENUM), false;
    if (level < 0 || level >= kMaxTextureLevels) return setError(ctx, GL_INVALID_VALUE), false;
    return true;
}

// The texture bound to `target`, about to be changed: queued triangles read texels in place (the
// queue copies all else they read), so those drawn before the change are finished first.
TextureObject& boundTextureToChange(Context& ctx, GLenum target) {
    finishQueuedDrawing(ctx);
    return boundTexture(ctx, target);
}

bool checkImageSize(Context& ctx, GLint level, GLsizei width, GLsizei height, GLint border) {
    const int maxSize = kMaxTextureSize2D >> level;
    const bool sizeOk = width >= 0 && height >= 0 && width <= maxSize && height <= maxSize &&
                        isPowerOfTwo(width) && isPowerOfTwo(height);
    if (!sizeOk || border != 0) return setError(ctx, GL_INVALID_VALUE), false;
    return true;
}

// Colour indices come as GL_BITMAP or any component type; colours as any component type or a packed
// type of their component count, as glDrawPixels takes them (GL_INVALID_OPERATION for a packed type
// of another count).
GLenum sourceError(GLenum format, GLenum type) {
    // Depth (or stencil) data fills only depth textures (GL 1.4), and every internal format here is a
    // colour one: GL_INVALID_OPERATION, as Mesa raises it (a type that is no type stays GL_INVALID_ENUM).
    if (format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX) {
        const GLenum typeError = api::validateDrawFormat(format, type);
        return typeError == GL_INVALID_ENUM ? typeError : GL_INVALID_OPERATION;
    }
    if (format != GL_COLOR_INDEX && !findSourceFormat(format)) return GL_INVALID_ENUM;
    return api::validateDrawFormat(format, type);
}

bool isReadableSource(GLenum format, GLenum type) {
    return sourceError(format, type) == GL_NO_ERROR;
}

// Colours of a type other than unsigned byte go through the glDrawPixels unpacker (RGBA floats, with
// the same component placement as unpackToRgba) and are rounded to 8 bits, the texel precision.
std::vector<uint8_t> unpackConvertedRgba(GLsizei width, GLsizei height, GLenum format, GLenum type,
                                         const void* pixels, const PixelStoreModes& unpack) {
    const std::vector<float> values = api::unpackImage(pixels, width, height, format, type, unpack).values;
    std::vector<uint8_t> rgba(values.size());
    for (size_t i = 0; i < values.size(); ++i)
        rgba[i] = raster::floatToUnorm8(values[i]);
    return rgba;
}

SourceImage unpackIndices(GLsizei width, GLsizei height, GLenum type, const void* pixels,
                          const PixelStoreModes& unpack) {
    SourceImage image;
    image.colorIndex = true;
    image.indices = api::unpackImage(pixels, width, height, GL_COLOR_INDEX, type, unpack).indices;
    return image;
}

// Unpacks the application's pixels at call time (GL 1.5 section 5.4: a display list keeps the image
// as it was when compiled). nullptr when the format or type is not one we read, or no pixels given,
// or the image is larger than any texture: the command refuses it (GL_INVALID_VALUE) and GL reads
// nothing, so neither do we (unpacking first read width x height texels past a smaller buffer, or
// died in std::bad_alloc: found by tests/fuzz).
Texels unpackAtCallTime(GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels) {
    Context* ctx = currentContext();
    if (!ctx || !pixels || width <= 0 || height <= 0 || !isReadableSource(format, type)) return nullptr;
    if (width > kMaxTextureSize2D || height > kMaxTextureSize2D || refusedUnrecorded(*ctx)) return nullptr;
    if (format == GL_COLOR_INDEX)
        return std::make_shared<const SourceImage>(
            unpackIndices(width, height, type, pixels, ctx->pixelStore.unpack));
    SourceImage image;
    if (type != GL_UNSIGNED_BYTE)
        image.rgba = unpackConvertedRgba(width, height, format, type, pixels, ctx->pixelStore.unpack);
    else
        image.rgba = unpackToRgba(static_cast<const uint8_t*>(pixels), width, height,
                                  *findSourceFormat(format), ctx->pixelStore.unpack);
    return std::make_shared<const SourceImage>(std::move(image));
}

bool checkSourceFormat(Context& ctx, GLenum format, GLenum type) {
    if (const GLenum error = sourceError(format, type); error != GL_NO_ERROR)
        return setError(ctx, error), false;
    return true;
}

uint8_t toUnorm8(float value) {
    return raster::floatToUnorm8(value);
}

// The pixel transfer of section 3.6.5 that textures take: colour indices become the colours of the
// I_TO_* maps (after shift and offset), and with GL_MAP_COLOR colours go through the RGBA lookup.
std::vector<uint8_t> transferredTexels(const Context& ctx, const SourceImage& source) {
    const PixelTransferState& transfer = ctx.pixelTransfer;
    if (source.colorIndex) {
        std::vector<uint8_t> rgba(source.indices.size() * 4);
        for (size_t i = 0; i < source.indices.size(); ++i) {
            float color[4];
            api::mapIndexToColor(transfer.maps, api::shiftedIndex(source.indices[i], transfer), color);
            for (int c = 0; c < 4; ++c)
                rgba[i * 4 + c] = toUnorm8(color[c]);
        }
        return rgba;
    }
    if (!transfer.mapColor) return source.rgba;
    std::vector<uint8_t> rgba(source.rgba.size());
    for (size_t i = 0; i + 3 < rgba.size(); i += 4) {
        float color[4];
        for (int c = 0; c < 4; ++c)
            color[c] = source.rgba[i + c] / 255.0f;
        api::mapColorForReadOrTexture(transfer.maps, color);
        for (int c = 0; c < 4; ++c)
            rgba[i + c] = toUnorm8(color[c]);
    }
    return rgba;
}

// glTexImage1D/2D with GL_PROXY_TEXTURE_1D/2D (`accepted` the texture target it stands for): the
// errors of the texture itself, but an image larger than the largest texture zeroes the proxy's level
// state instead, and a supported one sets its size and format (section 3.8.11).
void proxyTexImage(Context& ctx, GLenum accepted, GLint level, GLint internalFormat, GLsizei width,
                   GLsizei height, GLint border, GLenum format, GLenum type) {
    if (rejectInsideBeginEnd(ctx) || !checkTargetAndLevel(ctx, accepted, accepted, level)) return;
    const raster::TextureBaseFormat* base = findBaseFormat(static_cast<GLenum>(internalFormat));
    if (!base) return setError(ctx, GL_INVALID_VALUE);
    const bool shapeOk =
        width >= 0 && height >= 0 && isPowerOfTwo(width) && isPowerOfTwo(height) && border == 0;
    if (!shapeOk) return setError(ctx, GL_INVALID_VALUE);
    if (!checkSourceFormat(ctx, format, type)) return;
    TextureImage& image = (accepted == GL_TEXTURE_1D ? ctx.proxyTexture1D : ctx.proxyTexture2D).levels[level];
    const int maxSize = kMaxTextureSize2D >> level;
    if (width > maxSize || height > maxSize) { // no size; the format stays the one asked for, as in Mesa
        image = TextureImage{};
        image.internalFormat = static_cast<GLenum>(internalFormat);
        return;
    }
    image.width = width;
    image.height = height;
    image.internalFormat = static_cast<GLenum>(internalFormat);
    image.baseFormat = *base;
}

// A level's new image, built apart from the texture: when its allocation is refused the level keeps
// the image it had (out_of_memory.h).
TextureImage newImage(GLsizei width, GLsizei height, GLenum internalFormat, raster::TextureBaseFormat base) {
    TextureImage image;
    image.width = width;
    image.height = height;
    image.internalFormat = internalFormat;
    image.baseFormat = base;
    image.texels.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0);
    return image;
}

// glTexImage2D, and glTexImage1D as an image one row high (`accepted`: the target the command takes).
void texImage(Context& ctx, GLenum accepted, GLenum target, GLint level, GLint internalFormat, GLsizei width,
              GLsizei height, GLint border, GLenum format, GLenum type, const Texels& rgba) {
    if (rejectInsideBeginEnd(ctx) || !checkTargetAndLevel(ctx, target, accepted, level)) return;
    const raster::TextureBaseFormat* base = findBaseFormat(static_cast<GLenum>(internalFormat));
    if (!base) return setError(ctx, GL_INVALID_VALUE);
    if (!checkImageSize(ctx, level, width, height, border) || !checkSourceFormat(ctx, format, type)) return;
    TextureImage defined = newImage(width, height, static_cast<GLenum>(internalFormat), *base);
    if (rgba) storeTexels(defined, 0, 0, width, height, transferredTexels(ctx, *rgba).data());
    boundTextureToChange(ctx, target).levels[level] = std::move(defined);
    ctx.dirty |= kDirtyTexture;
}

void texSubImage(Context& ctx, GLenum accepted, GLenum target, GLint level, GLint x, GLint y, GLsizei width,
                 GLsizei height, GLenum format, GLenum type, const Texels& rgba) {
    if (rejectInsideBeginEnd(ctx) || !checkTargetAndLevel(ctx, target, accepted, level)) return;
    TextureImage& image = boundTextureToChange(ctx, target).levels[level];
    if (!image.defined()) return setError(ctx, GL_INVALID_OPERATION);
    const bool inside = x >= 0 && y >= 0 && width >= 0 && height >= 0 && width <= image.width - x &&
                        height <= image.height - y;
    if (!inside) return setError(ctx, GL_INVALID_VALUE);
    if (!checkSourceFormat(ctx, format, type)) return;
    if (rgba) storeTexels(image, x, y, width, height, transferredTexels(ctx, *rgba).data());
    ctx.dirty |= kDirtyTexture;
}

// GL 1.5 section 3.8.2: the framebuffer rectangle as RGBA8 colours, row 0 first, as glCopyPixels
// reads it (an RGB surface's alpha is 1); pixels outside the framebuffer read as 0.
SourceImage readFramebuffer(const Context& ctx, int x, int y, int width, int height) {
    SourceImage image;
    image.rgba.assign(size_t(width) * size_t(height) * 4, 0);
    const Framebuffer* fb = ctx.drawSurface;
    if (!fb) return image;
    const ColorBuffer source = readColorBuffer(ctx);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const int fbX = x + i, fbY = y + j;
            if (fbX < 0 || fbY < 0 || fbX >= fb->width() || fbY >= fb->height()) continue;
            uint8_t* out = &image.rgba[(size_t(j) * size_t(width) + size_t(i)) * 4];
            std::copy_n(fb->colorRow(source, fbY) + size_t(fbX) * 4, 4, out);
            if (fb->alphaBits() == 0) out[3] = 255;
        }
    return image;
}

void copyTexImage(Context& ctx, GLenum accepted, GLenum target, GLint level, GLenum internalFormat, GLint x,
                  GLint y, GLsizei width, GLsizei height, GLint border) {
    if (rejectInsideBeginEnd(ctx) || !checkTargetAndLevel(ctx, target, accepted, level)) return;
    const raster::TextureBaseFormat* base = findBaseFormat(internalFormat);
    if (!base) return setError(ctx, GL_INVALID_VALUE);
    if (!checkImageSize(ctx, level, width, height, border)) return;
    TextureImage defined = newImage(width, height, internalFormat, *base);
    const SourceImage source = readFramebuffer(ctx, x, y, width, height);
    if (width > 0 && height > 0)
        storeTexels(defined, 0, 0, width, height, transferredTexels(ctx, source).data());
    boundTextureToChange(ctx, target).levels[level] = std::move(defined);
    ctx.dirty |= kDirtyTexture;
}

void copyTexSubImage(Context& ctx, GLenum accepted, GLenum target, GLint level, GLint xoffset, GLint yoffset,
                     GLint x, GLint y, GLsizei width, GLsizei height) {
    if (rejectInsideBeginEnd(ctx) || !checkTargetAndLevel(ctx, target, accepted, level)) return;
    TextureImage& image = boundTextureToChange(ctx, target).levels[level];
    if (!image.defined()) return setError(ctx, GL_INVALID_OPERATION);
    const bool inside = xoffset >= 0 && yoffset >= 0 && width >= 0 && height >= 0 &&
                        width <= image.width - xoffset && height <= image.height - yoffset;
    if (!inside) return setError(ctx, GL_INVALID_VALUE);
    if (width == 0 || height == 0) return;
    const SourceImage source = readFramebuffer(ctx, x, y, width, height);
    storeTexels(image, xoffset, yoffset, width, height, transferredTexels(ctx, source).data());
    ctx.dirty |= kDirtyTexture;
}

} // namespace

extern "C" {

void glGenTextures(GLsizei n, GLuint* textures) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (n < 0) return setError(ctx, GL_INVALID_VALUE);
        if (textures) ctx.textures.generate(n, textures);
    });
}

void glDeleteTextures(GLsizei n, const GLuint* textures) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (n < 0) return setError(ctx, GL_INVALID_VALUE);
        finishQueuedDrawing(ctx); // queued triangles may read the texels of the textures deleted
        for (GLsizei i = 0; textures && i < n; ++i) {
            // Deleting a bound texture binds 0 in its place (GL 1.5 section 3.8.12).
            if (textures[i] == ctx.texture.binding1D) ctx.texture.binding1D = 0;
            if (textures[i] == ctx.texture.binding2D) ctx.texture.binding2D = 0;
            ctx.textures.erase(textures[i]);
        }
        ctx.dirty |= kDirtyTexture;
    });
}

GLboolean glIsTexture(GLuint texture) {
    return runNow(
        [=](Context& ctx) -> GLboolean {
            if (rejectInsideBeginEnd(ctx)) return GL_FALSE;
            return ctx.textures.isTexture(texture) ? GL_TRUE : GL_FALSE;
        },
        GLboolean(GL_FALSE));
}

void glBindTexture(GLenum target, GLuint texture) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D) return setError(ctx, GL_INVALID_ENUM);
        if (texture != 0) {
            // A texture keeps the target it was first bound to.
            TextureObject& object = ctx.textures.bind(texture);
            if (object.target != GL_NONE && object.target != target)
                return setError(ctx, GL_INVALID_OPERATION);
            object.target = target;
        }
        (target == GL_TEXTURE_1D ? ctx.texture.binding1D : ctx.texture.binding2D) = texture;
        ctx.dirty |= kDirtyTexture;
    });
}

void glTexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                  GLint border, GLenum format, GLenum type, const void* pixels) {
    if (target == GL_PROXY_TEXTURE_2D) { // never compiled into a display list (section 5.4)
        runNowVoid([=](Context& ctx) {
            proxyTexImage(ctx, GL_TEXTURE_2D, level, internalFormat, width, height, border, format, type);
        });
        return;
    }
    atCallTime([&] {
        const Texels rgba = unpackAtCallTime(width, height, format, type, pixels);
        submit([=](Context& ctx) {
            texImage(ctx, GL_TEXTURE_2D, target, level, internalFormat, width, height, border, format, type,
                     rgba);
        });
    });
}

// A 1D texture is kept as an image one row high.
void glTexImage1D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLint border,
                  GLenum format, GLenum type, const void* pixels) {
    if (target == GL_PROXY_TEXTURE_1D) {
        runNowVoid([=](Context& ctx) {
            proxyTexImage(ctx, GL_TEXTURE_1D, level, internalFormat, width, 1, border, format, type);
        });
        return;
    }
    atCallTime([&] {
        const Texels rgba = unpackAtCallTime(width, 1, format, type, pixels);
        submit([=](Context& ctx) {
            texImage(ctx, GL_TEXTURE_1D, target, level, internalFormat, width, 1, border, format, type, rgba);
        });
    });
}

void glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height,
                     GLenum format, GLenum type, const void* pixels) {
    atCallTime([&] {
        const Texels rgba = unpackAtCallTime(width, height, format, type, pixels);
        submit([=](Context& ctx) {
            texSubImage(ctx, GL_TEXTURE_2D, target, level, xoffset, yoffset, width, height, format, type,
                        rgba);
        });
    });
}

void glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format, GLenum type,
                     const void* pixels) {
    atCallTime([&] {
        const Texels rgba = unpackAtCallTime(width, 1, format, type, pixels);
        submit([=](Context& ctx) {
            texSubImage(ctx, GL_TEXTURE_1D, target, level, xoffset, 0, width, 1, format, type, rgba);
        });
    });
}

// Compiled into display lists; the framebuffer is read when the command runs.
void glCopyTexImage2D(GLenum target, GLint level, GLenum internalFormat, GLint x, GLint y, GLsizei width,
                      GLsizei height, GLint border) {
    submit([=](Context& ctx) {
        copyTexImage(ctx, GL_TEXTURE_2D, target, level, internalFormat, x, y, width, height, border);
    });
}

void glCopyTexImage1D(GLenum target, GLint level, GLenum internalFormat, GLint x, GLint y, GLsizei width,
                      GLint border) {
    submit([=](Context& ctx) {
        copyTexImage(ctx, GL_TEXTURE_1D, target, level, internalFormat, x, y, width, 1, border);
    });
}

void glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                         GLsizei width, GLsizei height) {
    submit([=](Context& ctx) {
        copyTexSubImage(ctx, GL_TEXTURE_2D, target, level, xoffset, yoffset, x, y, width, height);
    });
}

void glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width) {
    submit([=](Context& ctx) {
        copyTexSubImage(ctx, GL_TEXTURE_1D, target, level, xoffset, 0, x, y, width, 1);
    });
}

} // extern "C"
