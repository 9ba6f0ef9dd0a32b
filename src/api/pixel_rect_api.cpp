// glBitmap, glDrawPixels, glCopyPixels (GL 1.5 sections 3.6-3.7, 4.3.3), glPixelTransfer and
// glPixelZoom. All are compiled into display lists; glBitmap and glDrawPixels unpack the image when
// they are issued, so a list keeps the image (and the unpack modes) of that moment. Errors the call
// itself can know are raised when the command runs, like every other compiled command.
//
// Placement, measured on Mesa 22's llvmpipe: glDrawPixels and glCopyPixels put the image's corner at
// the raster position rounded to the nearest integer (4.5 -> 5, 4.49 -> 4); glBitmap's corner is
// floor(raster position - origin + 0.0001) (4.9999 -> 5, 4.5 -> 4).

#include "api/pixel_image.h"
#include "api/pixel_map.h"
#include "context/draw_buffers.h"
#include "context/submit.h"
#include "raster/fixed_point.h"
#include "raster/pixel_rect.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <memory>

using namespace swgl;
using namespace swgl::context;
using swgl::api::PixelKind;
using swgl::api::UnpackedImage;

namespace {

constexpr float kBitmapEpsilon = 0.0001f;

// The fragment state of pixel rectangles: the primitives' state without per-pixel lighting or a
// secondary colour (a pixel fragment has neither), texturing and fog as GL 1.5 section 3.6.5 says.
raster::RasterState pixelRasterState(Context& ctx) {
    validate(ctx);
    raster::RasterState state = ctx.pipeline.raster;
    raster::FragmentShading& shading = state.shading;
    shading.lightFragment = nullptr;
    shading.lighting = nullptr;
    shading.secondaryVarying = -1;
    shading.enabled = shading.fog.enabled || shading.texture.enabled;
    state.numVaryings = geometry::kRasterVaryingCount;
    return state;
}

// The varyings every fragment of the rectangle shares: the raster colour, texture coordinates and
// distance (section 3.6.5, "Final conversion" and "conversion to fragments").
struct RasterVaryings {
    float values[geometry::kRasterVaryingCount] = {};
    explicit RasterVaryings(const RasterPosState& raster) {
        for (int i = 0; i < 4; ++i) {
            values[geometry::kColorVarying + i] = raster.color[i];
            values[geometry::kTexCoordVarying + i] = raster.texCoord[i];
        }
        values[geometry::kFogDistanceVarying] = raster.distance;
    }
};

raster::PixelRectangle rectangleAtRasterPos(const RasterPosState& raster, const RasterVaryings& varyings,
                                            int width, int height) {
    raster::PixelRectangle rectangle;
    rectangle.width = width;
    rectangle.height = height;
    rectangle.depth24 = raster::depthToUnorm24(raster.windowPos.z);
    rectangle.varyings = varyings.values;
    rectangle.numVaryings = geometry::kRasterVaryingCount;
    return rectangle;
}

// A window coordinate held within +-2^30 (NaN at the low end) before it becomes a pixel index:
// glWindowPos and glBitmap's origin take any float, and converting one past int's range is undefined
// (found by tests/fuzz). Positions that far lie off every framebuffer either way.
float heldInPixelRange(float windowCoordinate) {
    constexpr float kFarOff = float(1 << 30);
    return windowCoordinate > -kFarOff ? std::min(windowCoordinate, kFarOff) : -kFarOff;
}

raster::PixelPlacement placementAtRasterPos(const Context& ctx) {
    return {int(std::lround(heldInPixelRange(ctx.rasterPos.windowPos.x))),
            int(std::lround(heldInPixelRange(ctx.rasterPos.windowPos.y))), ctx.pixelTransfer.zoomX,
            ctx.pixelTransfer.zoomY};
}

bool surfaceLacks(const Context& ctx, PixelKind kind) {
    const Framebuffer* fb = ctx.drawSurface;
    if (kind == PixelKind::Depth) return !fb || fb->depthBits() == 0;
    if (kind == PixelKind::Stencil) return !fb || fb->stencilBits() == 0;
    return false;
}

// Scale, bias and, with GL_MAP_COLOR, the RGBA lookup as Mesa draws pixel rectangles (pixel_map.h).
std::vector<float> transferredColors(const Context& ctx, const UnpackedImage& image) {
    if (!ctx.pixelTransfer.mapColor) return api::transferColors(image.values, ctx.pixelTransfer);
    return api::mapDrawnColors(ctx.pixelTransfer.maps, api::loadedTexels(image.values, ctx.pixelTransfer),
                               image.width, image.height);
}

// An RGBA-mode framebuffer draws colour indices as the colours of the I_TO_R .. I_TO_A maps, after
// index shift and offset (section 3.6.5, "color index lookup"); RGBA scale and bias do not apply.
std::vector<float> indexColors(const Context& ctx, const UnpackedImage& image) {
    std::vector<float> colors(image.indices.size() * 4);
    for (size_t i = 0; i < image.indices.size(); ++i)
        api::mapIndexToColor(ctx.pixelTransfer.maps, api::shiftedIndex(image.indices[i], ctx.pixelTransfer),
                             &colors[i * 4]);
    return colors;
}

// Colour images carry per-pixel colours at the raster depth; depth images per-pixel depths with the
// raster colour; stencil images bypass the fragment operations.
void drawImage(Context& ctx, const UnpackedImage& image) {
    if (surfaceLacks(ctx, image.kind)) return setError(ctx, GL_INVALID_OPERATION);
    if (!ctx.rasterPos.valid || !ctx.drawSurface) return;
    finishQueuedDrawing(ctx);
    const raster::RasterState state = pixelRasterState(ctx);
    const raster::PixelPlacement placement = placementAtRasterPos(ctx);
    if (image.kind == PixelKind::Stencil) {
        const std::vector<uint8_t> stencil = api::transferStencil(image.indices, ctx.pixelTransfer);
        return raster::drawStencilRectangle(state, ctx.pipeline.framebuffer, placement, image.width,
                                            image.height, stencil.data());
    }
    const RasterVaryings varyings(ctx.rasterPos);
    raster::PixelRectangle rectangle =
        rectangleAtRasterPos(ctx.rasterPos, varyings, image.width, image.height);
    std::vector<float> colors;
    std::vector<uint32_t> depths;
    if (image.kind == PixelKind::Depth) {
        depths = api::transferDepths(image.values, ctx.pixelTransfer);
        rectangle.depths = depths.data();
    } else {
        colors = image.kind == PixelKind::Color ? transferredColors(ctx, image) : indexColors(ctx, image);
        rectangle.rgba = colors.data();
    }
    drawIntoColorBuffers(ctx, state, [&] {
        raster::drawPixelRectangle(state, ctx.pipeline.framebuffer, placement, rectangle);
    });
}

// Section 3.7: drawn only at a valid raster position, which then moves by (xmove, ymove).
void drawBitmap(Context& ctx, int width, int height, float xorig, float yorig, float xmove, float ymove,
                const std::vector<uint8_t>& coverage) {
    RasterPosState& raster = ctx.rasterPos;
    if (!raster.valid) return;
    // Feedback gets the token, selection nothing; the raster position moves in every mode.
    if (pixelsAreRendered(ctx, GL_BITMAP_TOKEN) && ctx.drawSurface && width > 0 && height > 0) {
        finishQueuedDrawing(ctx);
        const raster::RasterState state = pixelRasterState(ctx);
        const raster::PixelPlacement placement{
            int(std::floor(heldInPixelRange(raster.windowPos.x - xorig + kBitmapEpsilon))),
            int(std::floor(heldInPixelRange(raster.windowPos.y - yorig + kBitmapEpsilon))), 1, 1};
        const RasterVaryings varyings(raster);
        raster::PixelRectangle rectangle = rectangleAtRasterPos(raster, varyings, width, height);
        rectangle.coverage = coverage.data();
        drawIntoColorBuffers(ctx, state, [&] {
            raster::drawPixelRectangle(state, ctx.pipeline.framebuffer, placement, rectangle);
        });
    }
    raster.windowPos.x += xmove;
    raster.windowPos.y += ymove;
}

// glCopyPixels reads the source rectangle as glReadPixels would (colour bytes as c / 255, an RGB
// surface's alpha as 1), then draws it as glDrawPixels; pixels outside the framebuffer are skipped.
struct CopiedRegion {
    UnpackedImage image;
    std::vector<uint8_t> inside;
};

void readSourcePixel(const Framebuffer& fb, ColorBuffer source, int x, int y, UnpackedImage& image,
                     size_t pixel) {
    if (image.kind == PixelKind::Depth) {
        image.values[pixel] = float((fb.depthRow(y)[x] & raster::kDepthMax) / double(raster::kDepthMax));
    } else if (image.kind == PixelKind::Stencil) {
        image.indices[pixel] = fb.stencilRow(y)[x];
    } else {
        const uint8_t* rgba = fb.colorRow(source, y) + size_t(x) * 4;
        for (int c = 0; c < 4; ++c)
            image.values[pixel * 4 + c] = rgba[c] / 255.0f;
        if (fb.alphaBits() == 0) image.values[pixel * 4 + 3] = 1.0f;
    }
}

CopiedRegion copyRegion(const Framebuffer& fb, ColorBuffer source, int x, int y, int width, int height,
                        PixelKind kind) {
    CopiedRegion region;
    UnpackedImage& image = region.image;
    image.kind = kind;
    image.width = width;
    image.height = height;
    const size_t pixels = size_t(width) * size_t(height);
    image.values.assign(kind == PixelKind::Color ? pixels * 4 : pixels, 0.0f);
    image.indices.assign(kind == PixelKind::Stencil ? pixels : 0, 0);
    region.inside.assign(pixels, 0);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const int sx = x + i, sy = y + j;
            if (sx < 0 || sy < 0 || sx >= fb.width() || sy >= fb.height()) continue;
            const size_t pixel = size_t(j) * size_t(width) + size_t(i);
            region.inside[pixel] = 1;
            readSourcePixel(fb, source, sx, sy, image, pixel);
        }
    return region;
}

void copyPixels(Context& ctx, int x, int y, int width, int height, PixelKind kind) {
    if (surfaceLacks(ctx, kind)) return setError(ctx, GL_INVALID_OPERATION);
    if (!ctx.rasterPos.valid || !ctx.drawSurface || width == 0 || height == 0) return;
    finishQueuedDrawing(ctx);
    const CopiedRegion region = copyRegion(*ctx.drawSurface, readColorBuffer(ctx), x, y, width, height, kind);
    if (kind == PixelKind::Stencil) return drawImage(ctx, region.image);
    const raster::RasterState state = pixelRasterState(ctx);
    const RasterVaryings varyings(ctx.rasterPos);
    raster::PixelRectangle rectangle = rectangleAtRasterPos(ctx.rasterPos, varyings, width, height);
    rectangle.coverage = region.inside.data();
    std::vector<float> colors;
    std::vector<uint32_t> depths;
    if (kind == PixelKind::Color) {
        colors = transferredColors(ctx, region.image);
        rectangle.rgba = colors.data();
    } else {
        depths = api::transferDepths(region.image.values, ctx.pixelTransfer);
        rectangle.depths = depths.data();
    }
    const raster::PixelPlacement placement = placementAtRasterPos(ctx);
    drawIntoColorBuffers(ctx, state, [&] {
        raster::drawPixelRectangle(state, ctx.pipeline.framebuffer, placement, rectangle);
    });
}

// ---------------------------------------------------------------- glPixelTransfer (table 3.2)

struct TransferParam {
    GLenum pname;
    void (*store)(PixelTransferState&, float);
};

int roundedIndex(float value) {
    return std::isfinite(value) ? int(std::lround(value)) : 0;
}

const TransferParam kTransferParams[] = {
    {GL_MAP_COLOR, [](PixelTransferState& t, float v) { t.mapColor = v != 0.0f; }},
    {GL_MAP_STENCIL, [](PixelTransferState& t, float v) { t.mapStencil = v != 0.0f; }},
    {GL_INDEX_SHIFT, [](PixelTransferState& t, float v) { t.indexShift = roundedIndex(v); }},
    {GL_INDEX_OFFSET, [](PixelTransferState& t, float v) { t.indexOffset = roundedIndex(v); }},
    {GL_RED_SCALE, [](PixelTransferState& t, float v) { t.colorScale[0] = v; }},
    {GL_GREEN_SCALE, [](PixelTransferState& t, float v) { t.colorScale[1] = v; }},
    {GL_BLUE_SCALE, [](PixelTransferState& t, float v) { t.colorScale[2] = v; }},
    {GL_ALPHA_SCALE, [](PixelTransferState& t, float v) { t.colorScale[3] = v; }},
    {GL_RED_BIAS, [](PixelTransferState& t, float v) { t.colorBias[0] = v; }},
    {GL_GREEN_BIAS, [](PixelTransferState& t, float v) { t.colorBias[1] = v; }},
    {GL_BLUE_BIAS, [](PixelTransferState& t, float v) { t.colorBias[2] = v; }},
    {GL_ALPHA_BIAS, [](PixelTransferState& t, float v) { t.colorBias[3] = v; }},
    {GL_DEPTH_SCALE, [](PixelTransferState& t, float v) { t.depthScale = v; }},
    {GL_DEPTH_BIAS, [](PixelTransferState& t, float v) { t.depthBias = v; }},
};

void pixelTransfer(GLenum pname, float value) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        for (const TransferParam& param : kTransferParams)
            if (param.pname == pname) return param.store(ctx.pixelTransfer, value);
        setError(ctx, GL_INVALID_ENUM);
    });
}

GLenum copyKind(GLenum type, PixelKind& kind) {
    switch (type) {
    case GL_COLOR:
        kind = PixelKind::Color;
        return GL_NO_ERROR;
    case GL_DEPTH:
        kind = PixelKind::Depth;
        return GL_NO_ERROR;
    case GL_STENCIL:
        kind = PixelKind::Stencil;
        return GL_NO_ERROR;
    default:
        return GL_INVALID_ENUM;
    }
}

void raise(GLenum error) {
    submit([=](Context& ctx) {
        if (!rejectInsideBeginEnd(ctx)) setError(ctx, error);
    });
}

} // namespace

extern "C" {

void glPixelTransferf(GLenum pname, GLfloat param) {
    pixelTransfer(pname, param);
}
void glPixelTransferi(GLenum pname, GLint param) {
    pixelTransfer(pname, float(param));
}

// No value is an error: GL 1.5 defines zero and negative zooms (Mesa 22 accepts 0, measured).
void glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        ctx.pixelTransfer.zoomX = xfactor;
        ctx.pixelTransfer.zoomY = yfactor;
    });
}

void glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels) {
    if (width < 0 || height < 0) return raise(GL_INVALID_VALUE);
    if (GLenum error = api::validateDrawFormat(format, type); error != GL_NO_ERROR) return raise(error);
    Context* current = currentContext();
    if (!current) return;
    atCallTime([&] { // the image is unpacked now (section 5.4): a huge one may be refused here
        auto image = std::make_shared<const UnpackedImage>(
            refusedUnrecorded(*current)
                ? UnpackedImage{}
                : api::unpackImage(pixels, width, height, format, type, current->pixelStore.unpack));
        submit([image](Context& ctx) {
            if (rejectInsideBeginEnd(ctx)) return;
            // The buffer check comes first in every render mode (Mesa 22: no token after the error).
            if (surfaceLacks(ctx, image->kind)) return setError(ctx, GL_INVALID_OPERATION);
            if (pixelsAreRendered(ctx, GL_DRAW_PIXEL_TOKEN)) drawImage(ctx, *image);
        });
    });
}

void glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove,
              const GLubyte* bitmap) {
    if (width < 0 || height < 0) return raise(GL_INVALID_VALUE);
    Context* current = currentContext();
    if (!current) return;
    atCallTime([&] {
        auto coverage = std::make_shared<const std::vector<uint8_t>>(
            refusedUnrecorded(*current)
                ? std::vector<uint8_t>{}
                : api::unpackBitmap(bitmap, width, height, current->pixelStore.unpack));
        submit([=](Context& ctx) {
            if (!rejectInsideBeginEnd(ctx))
                drawBitmap(ctx, width, height, xorig, yorig, xmove, ymove, *coverage);
        });
    });
}

void glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
    PixelKind kind = PixelKind::Color;
    if (GLenum error = copyKind(type, kind); error != GL_NO_ERROR) return raise(error);
    if (width < 0 || height < 0) return raise(GL_INVALID_VALUE);
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (surfaceLacks(ctx, kind)) return setError(ctx, GL_INVALID_OPERATION);
        if (pixelsAreRendered(ctx, GL_COPY_PIXEL_TOKEN)) copyPixels(ctx, x, y, width, height, kind);
    });
}

} // extern "C"
