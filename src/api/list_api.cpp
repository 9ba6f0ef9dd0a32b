// Display lists (GL 1.5 section 5.4): glNewList, glEndList, glCallList(s), glListBase, glGenLists,
// glDeleteLists, glIsList.

#include "context/submit.h"

#include <GL/gl.h>

#include <cstdint>
#include <memory>
#include <vector>

using namespace swgl::context;

namespace {

void callList(Context& ctx, GLuint name) {
    // Calls nested deeper than GL_MAX_LIST_NESTING are ignored, as the spec allows and Mesa does.
    if (ctx.lists.callDepth >= kMaxListNesting) return;
    std::shared_ptr<const DisplayList> list = ctx.lists.find(name);
    if (!list) return;
    ++ctx.lists.callDepth;
    // Each through the guard: one that runs out of memory raises the error, the rest still run, and
    // the depth comes back down.
    for (const Command& command : list->commands)
        runCommand(ctx, command);
    --ctx.lists.callDepth;
}

// The n-th name of glCallLists' array, before glListBase is added (GL 1.5 section 5.4, table 5.2).
bool listNameAt(GLenum type, const void* names, GLsizei i, GLuint* out) {
    const auto* bytes = static_cast<const uint8_t*>(names);
    switch (type) {
    case GL_BYTE:
        *out = static_cast<GLuint>(static_cast<const GLbyte*>(names)[i]);
        return true;
    case GL_UNSIGNED_BYTE:
        *out = bytes[i];
        return true;
    case GL_SHORT:
        *out = static_cast<GLuint>(static_cast<const GLshort*>(names)[i]);
        return true;
    case GL_UNSIGNED_SHORT:
        *out = static_cast<const GLushort*>(names)[i];
        return true;
    case GL_INT:
        *out = static_cast<GLuint>(static_cast<const GLint*>(names)[i]);
        return true;
    case GL_UNSIGNED_INT:
        *out = static_cast<const GLuint*>(names)[i];
        return true;
    case GL_FLOAT:
        *out = static_cast<GLuint>(static_cast<const GLfloat*>(names)[i]);
        return true;
    case GL_2_BYTES:
        *out = bytes[2 * i] * 256u + bytes[2 * i + 1];
        return true;
    case GL_3_BYTES:
        *out = (bytes[3 * i] * 256u + bytes[3 * i + 1]) * 256u + bytes[3 * i + 2];
        return true;
    case GL_4_BYTES:
        *out = ((bytes[4 * i] * 256u + bytes[4 * i + 1]) * 256u + bytes[4 * i + 2]) * 256u + bytes[4 * i + 3];
        return true;
    default:
        return false;
    }
}

size_t listNameSize(GLenum type) {
    switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
        return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
    case GL_2_BYTES:
        return 2;
    case GL_3_BYTES:
        return 3;
    default:
        return 4;
    }
}

} // namespace

extern "C" {

void glNewList(GLuint list, GLenum mode) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (list == 0) return setError(ctx, GL_INVALID_VALUE);
        if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return setError(ctx, GL_INVALID_ENUM);
        if (ctx.lists.compiling()) return setError(ctx, GL_INVALID_OPERATION);
        ctx.lists.begin(list, mode);
    });
}

void glEndList() {
    runNowVoid([](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!ctx.lists.compiling()) return setError(ctx, GL_INVALID_OPERATION);
        ctx.lists.end();
    });
}

void glCallList(GLuint list) {
    submit([=](Context& ctx) { callList(ctx, list); });
}

void glCallLists(GLsizei n, GLenum type, const GLvoid* lists) {
    if (n < 0) return recordError(GL_INVALID_VALUE);
    GLuint probe;
    if (!listNameAt(type, "\0\0\0\0", 0, &probe)) return recordError(GL_INVALID_ENUM);
    if (n == 0 || !lists) return;
    atCallTime([&] {
        // The names are read now, when the command is issued, so a recorded call does not keep the
        // pointer.
        const auto* first = static_cast<const uint8_t*>(lists);
        std::vector<uint8_t> names(first, first + listNameSize(type) * static_cast<size_t>(n));
        submit([=, names = std::move(names)](Context& ctx) {
            for (GLsizei i = 0; i < n; ++i) {
                GLuint offset = 0;
                listNameAt(type, names.data(), i, &offset);
                callList(ctx, ctx.lists.listBase + offset);
            }
        });
    });
}

void glListBase(GLuint base) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        ctx.lists.listBase = base;
    });
}

GLuint glGenLists(GLsizei range) {
    return runNow([=](Context& ctx) -> GLuint {
        if (rejectInsideBeginEnd(ctx)) return 0;
        if (range < 0) {
            setError(ctx, GL_INVALID_VALUE);
            return 0;
        }
        if (range == 0) return 0;
        return ctx.lists.reserveRange(range);
    });
}

void glDeleteLists(GLuint list, GLsizei range) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (range < 0) return setError(ctx, GL_INVALID_VALUE);
        ctx.lists.erase(list, range);
    });
}

GLboolean glIsList(GLuint list) {
    return runNow(
        [=](Context& ctx) -> GLboolean {
            if (rejectInsideBeginEnd(ctx)) return GL_FALSE;
            return ctx.lists.exists(list) ? GL_TRUE : GL_FALSE;
        },
        GLboolean(GL_FALSE));
}

} // extern "C"
