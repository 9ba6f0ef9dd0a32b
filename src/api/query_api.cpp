// glGetError, glGetString, glFlush, glFinish (GL 1.5 sections 2.5, 5.5, 6.1.11).

#include "context/submit.h"

#include <GL/gl.h>

#include <string>

using namespace swgl::context;

namespace {

// The version says what the library is built to be; the text after it says honestly what works now.
constexpr const char* kVendor = "swgl";
constexpr const char* kRenderer = "swgl software rasterizer";
constexpr const char* kVersion = "1.5 swgl 0.2 (fixed-function subset; the README lists what is missing)";
// Only what is built and tested, one row an extension (in Mesa's order: ARB, EXT, then vendors), so
// that a feature adds its line: transposed matrices, the GL_ADD and GL_COMBINE texture environments (with
// the GL 1.3 dot products; not EXT_texture_env_dot3, whose functions ignore the scales), buffer objects,
// glWindowPos, GL 1.4's blending and multi-draws, vertex arrays, secondary colours and fog coordinates
// under their ARB and EXT names, per-pixel Phong shading, and our reflection-vector specular option.
constexpr const char* kExtensionNames[] = {
    "GL_ARB_texture_env_add",
    "GL_ARB_texture_env_combine",
    "GL_ARB_texture_env_dot3",
    "GL_ARB_transpose_matrix",
    "GL_ARB_vertex_buffer_object",
    "GL_ARB_window_pos",
    "GL_EXT_blend_color",
    "GL_EXT_blend_func_separate",
    "GL_EXT_blend_minmax",
    "GL_EXT_blend_subtract",
    "GL_EXT_fog_coord",
    "GL_EXT_multi_draw_arrays",
    "GL_EXT_secondary_color",
    "GL_EXT_texture_env_add",
    "GL_EXT_texture_env_combine",
    "GL_EXT_vertex_array",
    "GL_WIN_phong_shading",
    "GL_SWGL_reflection_specular",
};

// The names joined, each followed by a space like Mesa's string: some programs print it and rely on
// the separator. Made once; the pointer stays valid for the process, as glGetString's must.
const char* extensionString() {
    static const std::string joined = [] {
        std::string text;
        for (const char* name : kExtensionNames)
            text += std::string(name) + ' ';
        return text;
    }();
    return joined.c_str();
}

void flushToPlatform(Context& ctx) {
    finishQueuedDrawing(ctx);
    if (ctx.platform) ctx.platform->flush(ctx);
}

} // namespace

extern "C" {

GLenum glGetError() {
    return runNow(
        [](Context& ctx) -> GLenum {
            // Inside glBegin/glEnd the query itself is the error; it returns 0 (GL 1.5 section 2.6.3).
            if (rejectInsideBeginEnd(ctx)) return GL_NO_ERROR;
            GLenum error = ctx.pendingError;
            ctx.pendingError = GL_NO_ERROR;
            return error;
        },
        GLenum(GL_NO_ERROR));
}

const GLubyte* glGetString(GLenum name) {
    return runNow(
        [=](Context& ctx) -> const GLubyte* {
            if (rejectInsideBeginEnd(ctx)) return nullptr;
            const char* text = nullptr;
            switch (name) {
            case GL_VENDOR:
                text = kVendor;
                break;
            case GL_RENDERER:
                text = kRenderer;
                break;
            case GL_VERSION:
                text = kVersion;
                break;
            case GL_EXTENSIONS:
                text = extensionString();
                break;
            default:
                setError(ctx, GL_INVALID_ENUM);
                return nullptr;
            }
            return reinterpret_cast<const GLubyte*>(text);
        },
        static_cast<const GLubyte*>(nullptr));
}

void glFlush() {
    runNowVoid([](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        flushToPlatform(ctx);
    });
}

void glFinish() {
    runNowVoid([](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        flushToPlatform(ctx);
    });
}

} // extern "C"
