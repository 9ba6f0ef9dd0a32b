// The OSMesa API as Mesa 22's osmesa.h declares it: off-screen contexts rendering into a user buffer.

#include "api/proc_table.h"
#include "context/current.h"
#include "context/out_of_memory.h"
#include "platform/osmesa/osmesa_context.h"

#include <GL/osmesa.h>

#include <cstring>

// The handle type osmesa.h declares opaquely. Every OSMesaSurface is created as one, so the current
// context's surface converts back to its handle with a static_cast.
struct osmesa_context : swgl::platform::OSMesaSurface {
    using OSMesaSurface::OSMesaSurface;
    OSMesaSurface& surface = *this;
};

using swgl::platform::OSMesaSurface;

namespace {

bool isKnownFormat(GLenum format) {
    return format == OSMESA_RGBA || format == OSMESA_BGRA || format == OSMESA_ARGB || format == OSMESA_RGB ||
           format == OSMESA_BGR || format == OSMESA_RGB_565;
}

OSMesaContext createContext(GLenum format, int depthBits, int stencilBits, int accumBits) {
    if (!isKnownFormat(format)) return nullptr;
    OSMesaContext created = nullptr; // NULL when refused memory, as Mesa answers
    swgl::context::completesWithinMemory(
        [&] { created = new osmesa_context(format, depthBits, stencilBits, accumBits); });
    return created;
}

OSMesaSurface* currentSurface() {
    swgl::context::Context* ctx = swgl::context::currentContext();
    return ctx ? static_cast<OSMesaSurface*>(ctx->platform) : nullptr;
}

struct NamedFunction {
    const char* name;
    OSMESAproc address;
};

// The OSMesa functions themselves, which OSMesaGetProcAddress also returns (as Mesa's does).
const NamedFunction kOSMesaFunctions[] = {
    {"OSMesaColorClamp", reinterpret_cast<OSMESAproc>(OSMesaColorClamp)},
    {"OSMesaCreateContext", reinterpret_cast<OSMESAproc>(OSMesaCreateContext)},
    {"OSMesaCreateContextAttribs", reinterpret_cast<OSMESAproc>(OSMesaCreateContextAttribs)},
    {"OSMesaCreateContextExt", reinterpret_cast<OSMESAproc>(OSMesaCreateContextExt)},
    {"OSMesaDestroyContext", reinterpret_cast<OSMESAproc>(OSMesaDestroyContext)},
    {"OSMesaGetColorBuffer", reinterpret_cast<OSMESAproc>(OSMesaGetColorBuffer)},
    {"OSMesaGetCurrentContext", reinterpret_cast<OSMESAproc>(OSMesaGetCurrentContext)},
    {"OSMesaGetDepthBuffer", reinterpret_cast<OSMESAproc>(OSMesaGetDepthBuffer)},
    {"OSMesaGetIntegerv", reinterpret_cast<OSMESAproc>(OSMesaGetIntegerv)},
    {"OSMesaGetProcAddress", reinterpret_cast<OSMESAproc>(OSMesaGetProcAddress)},
    {"OSMesaMakeCurrent", reinterpret_cast<OSMESAproc>(OSMesaMakeCurrent)},
    {"OSMesaPixelStore", reinterpret_cast<OSMESAproc>(OSMesaPixelStore)},
    {"OSMesaPostprocess", reinterpret_cast<OSMESAproc>(OSMesaPostprocess)},
};

// Packs depth (and stencil) the way Mesa 22 hands them out: 4 bytes per value with Z24 in the low bits
// and stencil in the high byte, or 2 bytes for a 16-bit depth buffer.
void packDepthBuffer(OSMesaSurface& surface) {
    const swgl::context::Framebuffer& fb = *surface.framebuffer;
    const size_t pixels = static_cast<size_t>(fb.width()) * fb.height();
    surface.packedDepth.assign(pixels, 0);
    auto* packed16 = reinterpret_cast<uint16_t*>(surface.packedDepth.data());
    for (int y = 0; y < fb.height(); ++y) {
        const uint32_t* depthRow = fb.depthRow(y);
        const uint8_t* stencilRow = fb.stencilBits() ? fb.stencilRow(y) : nullptr;
        for (int x = 0; x < fb.width(); ++x) {
            const size_t index = static_cast<size_t>(y) * fb.width() + x;
            const uint32_t depth24 = depthRow[x] & 0xFFFFFFu;
            if (fb.depthBits() == 16) {
                packed16[index] = static_cast<uint16_t>((depth24 * 65535ull + 0x7FFFFF) / 0xFFFFFF);
            } else {
                const uint32_t stencil = stencilRow ? stencilRow[x] : 0;
                surface.packedDepth[index] = depth24 | (stencil << 24);
            }
        }
    }
}

} // namespace

extern "C" {

OSMesaContext OSMesaCreateContext(GLenum format, OSMesaContext) {
    return createContext(format, 24, 8, 0);
}

OSMesaContext OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits,
                                     OSMesaContext) {
    return createContext(format, depthBits, stencilBits, accumBits);
}

OSMesaContext OSMesaCreateContextAttribs(const int* attribList, OSMesaContext) {
    GLenum format = OSMESA_RGBA;
    int depthBits = 24, stencilBits = 8, accumBits = 0, major = 1, minor = 0;
    int profile = OSMESA_COMPAT_PROFILE;
    for (const int* attrib = attribList; attrib && attrib[0] != 0; attrib += 2) {
        const int value = attrib[1];
        switch (attrib[0]) {
        case OSMESA_FORMAT:
            format = static_cast<GLenum>(value);
            break;
        case OSMESA_DEPTH_BITS:
            depthBits = value;
            break;
        case OSMESA_STENCIL_BITS:
            stencilBits = value;
            break;
        case OSMESA_ACCUM_BITS:
            accumBits = value;
            break;
        case OSMESA_PROFILE:
            profile = value;
            break;
        case OSMESA_CONTEXT_MAJOR_VERSION:
            major = value;
            break;
        case OSMESA_CONTEXT_MINOR_VERSION:
            minor = value;
            break;
        default:
            return nullptr; // Mesa also refuses unknown attributes
        }
    }
    // A GL 1.x compatibility implementation: a core profile or a version above 1.5 cannot be given.
    if (profile != OSMESA_COMPAT_PROFILE || major > 1 || (major == 1 && minor > 5)) return nullptr;
    return createContext(format, depthBits, stencilBits, accumBits);
}

void OSMesaDestroyContext(OSMesaContext ctx) {
    if (!ctx) return;
    if (swgl::context::currentContext() == &ctx->surface.gl) swgl::context::setCurrentContext(nullptr);
    delete ctx;
}

GLboolean OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width, GLsizei height) {
    if (!ctx && !buffer) { // unbinding, as Mesa allows
        swgl::context::setCurrentContext(nullptr);
        return GL_TRUE;
    }
    if (!ctx) return GL_FALSE;
    bool bound = false; // false too when the framebuffer is refused memory: the old binding stays
    swgl::context::completesWithinMemory([&] { bound = ctx->surface.bind(buffer, type, width, height); });
    if (!bound) return GL_FALSE;
    swgl::context::setCurrentContext(&ctx->surface.gl);
    return GL_TRUE;
}

OSMesaContext OSMesaGetCurrentContext() {
    OSMesaSurface* surface = currentSurface();
    return surface ? static_cast<OSMesaContext>(surface) : nullptr;
}

void OSMesaPixelStore(GLint pname, GLint value) {
    OSMesaSurface* surface = currentSurface();
    if (!surface) return;
    switch (pname) {
    case OSMESA_ROW_LENGTH:
        if (value >= 0)
            surface->rowLength = value;
        else
            swgl::context::recordError(GL_INVALID_VALUE);
        return;
    case OSMESA_Y_UP:
        surface->yUp = value != 0;
        return;
    default:
        swgl::context::recordError(GL_INVALID_ENUM);
        return;
    }
}

void OSMesaGetIntegerv(GLint pname, GLint* value) {
    OSMesaSurface* surface = currentSurface();
    if (!value || !surface) return;
    switch (pname) {
    case OSMESA_WIDTH:
        *value = surface->width;
        return;
    case OSMESA_HEIGHT:
        *value = surface->height;
        return;
    case OSMESA_FORMAT:
        *value = static_cast<GLint>(surface->format);
        return;
    case OSMESA_TYPE:
        *value = static_cast<GLint>(surface->userType);
        return;
    case OSMESA_ROW_LENGTH:
        *value = surface->rowLength;
        return;
    case OSMESA_Y_UP:
        *value = surface->yUp ? 1 : 0;
        return;
    case OSMESA_MAX_WIDTH:
    case OSMESA_MAX_HEIGHT:
        *value = 16384;
        return;
    default:
        swgl::context::recordError(GL_INVALID_ENUM);
        return;
    }
}

GLboolean OSMesaGetDepthBuffer(OSMesaContext ctx, GLint* width, GLint* height, GLint* bytesPerValue,
                               void** buffer) {
    auto fail = [&] {
        if (width) *width = 0;
        if (height) *height = 0;
        if (bytesPerValue) *bytesPerValue = 0;
        if (buffer) *buffer = nullptr;
        return GL_FALSE;
    };
    if (!ctx || !ctx->surface.framebuffer || ctx->surface.depthBits == 0) return fail();
    OSMesaSurface& surface = ctx->surface;
    // A snapshot taken now (Mesa maps its live depth buffer; ours differs if drawing continues after).
    if (!swgl::context::completesWithinMemory([&] { packDepthBuffer(surface); })) return fail();
    if (width) *width = surface.width;
    if (height) *height = surface.height;
    if (bytesPerValue) *bytesPerValue = surface.depthBits == 16 ? 2 : 4;
    if (buffer) *buffer = surface.packedDepth.data();
    return GL_TRUE;
}

GLboolean OSMesaGetColorBuffer(OSMesaContext ctx, GLint* width, GLint* height, GLint* format, void** buffer) {
    if (!ctx || !ctx->surface.userBuffer) {
        if (width) *width = 0;
        if (height) *height = 0;
        if (format) *format = 0;
        if (buffer) *buffer = nullptr;
        return GL_FALSE;
    }
    if (width) *width = ctx->surface.width;
    if (height) *height = ctx->surface.height;
    if (format) *format = static_cast<GLint>(ctx->surface.format);
    if (buffer) *buffer = ctx->surface.userBuffer;
    return GL_TRUE;
}

OSMESAproc OSMesaGetProcAddress(const char* funcName) {
    if (!funcName) return nullptr;
    for (const NamedFunction& function : kOSMesaFunctions)
        if (std::strcmp(function.name, funcName) == 0) return function.address;
    const swgl::api::ProcEntry* entry = swgl::api::findProc(funcName);
    return entry ? reinterpret_cast<OSMESAproc>(entry->address) : nullptr;
}

void OSMesaColorClamp(GLboolean enable) {
    // Colours are stored as 8-bit unsigned normalized values internally, which are always clamped;
    // the flag is kept for completeness (it matters to Mesa's float buffers only).
    if (OSMesaSurface* surface = currentSurface()) surface->colorClamp = enable != GL_FALSE;
}

void OSMesaPostprocess(OSMesaContext, const char*, unsigned) {
    // Mesa's post-processing filters (e.g. "pp_jimenezmlaa") are not provided: the request is ignored.
}

} // extern "C"
