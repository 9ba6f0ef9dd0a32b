// Buffer objects (GL 1.5 section 2.9, ARB_vertex_buffer_object): names, binding, data, mapping and
// the buffer queries. None of these is compiled into display lists (section 5.4): all run at once.
// The ARB_vertex_buffer_object names at the end are the same commands.
//
// Errors follow Mesa 22's order of checks: the target, then the bound buffer, then the arguments.

#include "context/submit.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstring>

using namespace swgl::context;

namespace {

// The binding point `target` names, or null (GL_INVALID_ENUM) for any other target.
BufferBinding* targetBinding(Context& ctx, GLenum target) {
    switch (target) {
    case GL_ARRAY_BUFFER:
        return &ctx.arrays.arrayBuffer;
    case GL_ELEMENT_ARRAY_BUFFER:
        return &ctx.arrays.elementArrayBuffer;
    default:
        return nullptr;
    }
}

// The object bound to `target`, or null after raising the error: an unknown target, or buffer 0 bound.
BufferObject* boundBuffer(Context& ctx, GLenum target) {
    if (rejectInsideBeginEnd(ctx)) return nullptr;
    BufferBinding* binding = targetBinding(ctx, target);
    if (!binding) {
        setError(ctx, GL_INVALID_ENUM);
        return nullptr;
    }
    if (!binding->object) setError(ctx, GL_INVALID_OPERATION);
    return binding->object.get();
}

bool isUsage(GLenum usage) {
    switch (usage) {
    case GL_STREAM_DRAW:
    case GL_STREAM_READ:
    case GL_STREAM_COPY:
    case GL_STATIC_DRAW:
    case GL_STATIC_READ:
    case GL_STATIC_COPY:
    case GL_DYNAMIC_DRAW:
    case GL_DYNAMIC_READ:
    case GL_DYNAMIC_COPY:
        return true;
    default:
        return false;
    }
}

bool isAccess(GLenum access) {
    return access == GL_READ_ONLY || access == GL_WRITE_ONLY || access == GL_READ_WRITE;
}

// Section 2.9: deleting a buffer resets every binding of it in the current context to zero.
void unbindEverywhere(ClientArrayState& arrays, const BufferObject* object) {
    for (BufferBinding* binding :
         {&arrays.arrayBuffer, &arrays.elementArrayBuffer, &arrays.vertex.buffer, &arrays.normal.buffer,
          &arrays.color.buffer, &arrays.index.buffer, &arrays.texCoord.buffer, &arrays.edgeFlag.buffer})
        if (binding->object.get() == object) *binding = {};
}

void deleteBuffers(Context& ctx, GLsizei count, const GLuint* names) {
    if (rejectInsideBeginEnd(ctx)) return;
    if (count < 0) return setError(ctx, GL_INVALID_VALUE);
    for (GLsizei i = 0; names && i < count; ++i) {
        if (std::shared_ptr<BufferObject> object = ctx.buffers->find(names[i])) {
            object->mapped = false; // a deleted buffer is unmapped first
            unbindEverywhere(ctx.arrays, object.get());
        }
        ctx.buffers->erase(names[i]);
    }
}

// Section 2.9.1: the new contents replace the old, and the buffer is unmapped with READ_WRITE access.
void bufferData(Context& ctx, GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
    BufferObject* buffer = boundBuffer(ctx, target);
    if (!buffer) return;
    if (size < 0) return setError(ctx, GL_INVALID_VALUE);
    if (!isUsage(usage)) return setError(ctx, GL_INVALID_ENUM);
    // Filled apart and then moved in: a refused allocation (GL_OUT_OF_MEMORY from the command's guard,
    // out_of_memory.h) leaves the old contents.
    std::vector<unsigned char> contents(static_cast<size_t>(size));
    if (data && size > 0) std::memcpy(contents.data(), data, contents.size());
    buffer->data = std::move(contents);
    buffer->usage = usage;
    buffer->access = GL_READ_WRITE;
    buffer->mapped = false;
}

// The checks glBufferSubData and glGetBufferSubData share: the range lies in the buffer, which is not
// mapped. Returns the buffer, or null after raising the error.
BufferObject* subDataBuffer(Context& ctx, GLenum target, GLintptr offset, GLsizeiptr size) {
    BufferObject* buffer = boundBuffer(ctx, target);
    if (!buffer) return nullptr;
    const bool inRange = offset >= 0 && size >= 0 && size_t(offset) <= buffer->data.size() &&
                         size_t(size) <= buffer->data.size() - size_t(offset);
    if (!inRange) {
        setError(ctx, GL_INVALID_VALUE);
        return nullptr;
    }
    if (buffer->mapped) {
        setError(ctx, GL_INVALID_OPERATION);
        return nullptr;
    }
    return buffer;
}

void* mapBuffer(Context& ctx, GLenum target, GLenum access) {
    if (rejectInsideBeginEnd(ctx)) return nullptr;
    if (!targetBinding(ctx, target) || !isAccess(access)) {
        setError(ctx, GL_INVALID_ENUM);
        return nullptr;
    }
    BufferObject* buffer = boundBuffer(ctx, target);
    if (!buffer) return nullptr;
    if (buffer->mapped) {
        setError(ctx, GL_INVALID_OPERATION);
        return nullptr;
    }
    // Mesa 22 maps no storage: an empty buffer is GL_OUT_OF_MEMORY.
    if (buffer->data.empty()) {
        setError(ctx, GL_OUT_OF_MEMORY);
        return nullptr;
    }
    buffer->mapped = true;
    buffer->access = access;
    return buffer->data.data();
}

GLboolean unmapBuffer(Context& ctx, GLenum target) {
    BufferObject* buffer = boundBuffer(ctx, target);
    if (!buffer) return GL_FALSE;
    if (!buffer->mapped) {
        setError(ctx, GL_INVALID_OPERATION);
        return GL_FALSE;
    }
    buffer->mapped = false;
    // As Mesa 22 reports it: BUFFER_ACCESS reads its default again once the buffer is unmapped.
    buffer->access = GL_READ_WRITE;
    return GL_TRUE; // the contents are never lost here
}

void getBufferParameter(Context& ctx, GLenum target, GLenum pname, GLint* params) {
    const BufferObject* buffer = boundBuffer(ctx, target);
    if (!buffer) return;
    switch (pname) {
    case GL_BUFFER_SIZE:
        *params = static_cast<GLint>(buffer->data.size());
        return;
    case GL_BUFFER_USAGE:
        *params = static_cast<GLint>(buffer->usage);
        return;
    case GL_BUFFER_ACCESS:
        *params = static_cast<GLint>(buffer->access);
        return;
    case GL_BUFFER_MAPPED:
        *params = buffer->mapped ? GL_TRUE : GL_FALSE;
        return;
    default:
        return setError(ctx, GL_INVALID_ENUM);
    }
}

void getBufferPointer(Context& ctx, GLenum target, GLenum pname, void** params) {
    if (rejectInsideBeginEnd(ctx)) return;
    if (pname != GL_BUFFER_MAP_POINTER) return setError(ctx, GL_INVALID_ENUM);
    BufferObject* buffer = boundBuffer(ctx, target);
    if (!buffer) return;
    *params = buffer->mapped ? buffer->data.data() : nullptr;
}

} // namespace

extern "C" {

void glGenBuffers(GLsizei n, GLuint* buffers) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (n < 0) return setError(ctx, GL_INVALID_VALUE);
        if (buffers) ctx.buffers->generate(n, buffers);
    });
}

void glDeleteBuffers(GLsizei n, const GLuint* buffers) {
    runNowVoid([=](Context& ctx) { deleteBuffers(ctx, n, buffers); });
}

GLboolean glIsBuffer(GLuint buffer) {
    return runNow(
        [=](Context& ctx) -> GLboolean {
            if (rejectInsideBeginEnd(ctx)) return GL_FALSE;
            return ctx.buffers->isBuffer(buffer) ? GL_TRUE : GL_FALSE;
        },
        GLboolean(GL_FALSE));
}

void glBindBuffer(GLenum target, GLuint buffer) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        BufferBinding* binding = targetBinding(ctx, target);
        if (!binding) return setError(ctx, GL_INVALID_ENUM);
        *binding = ctx.buffers->bind(buffer);
    });
}

void glBufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
    runNowVoid([=](Context& ctx) { bufferData(ctx, target, size, data, usage); });
}

void glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
    runNowVoid([=](Context& ctx) {
        BufferObject* buffer = subDataBuffer(ctx, target, offset, size);
        if (buffer && data && size > 0) std::memcpy(buffer->data.data() + offset, data, size_t(size));
    });
}

void glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data) {
    runNowVoid([=](Context& ctx) {
        const BufferObject* buffer = subDataBuffer(ctx, target, offset, size);
        if (buffer && data && size > 0) std::memcpy(data, buffer->data.data() + offset, size_t(size));
    });
}

void* glMapBuffer(GLenum target, GLenum access) {
    return runNow([=](Context& ctx) { return mapBuffer(ctx, target, access); }, static_cast<void*>(nullptr));
}

GLboolean glUnmapBuffer(GLenum target) {
    return runNow([=](Context& ctx) { return unmapBuffer(ctx, target); }, GLboolean(GL_FALSE));
}

void glGetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
    if (!params) return;
    runNowVoid([=](Context& ctx) { getBufferParameter(ctx, target, pname, params); });
}

void glGetBufferPointerv(GLenum target, GLenum pname, void** params) {
    if (!params) return;
    runNowVoid([=](Context& ctx) { getBufferPointer(ctx, target, pname, params); });
}

// ---------------------------------------------------------------- ARB_vertex_buffer_object names

void glGenBuffersARB(GLsizei n, GLuint* buffers) {
    glGenBuffers(n, buffers);
}
void glDeleteBuffersARB(GLsizei n, const GLuint* buffers) {
    glDeleteBuffers(n, buffers);
}
GLboolean glIsBufferARB(GLuint buffer) {
    return glIsBuffer(buffer);
}
void glBindBufferARB(GLenum target, GLuint buffer) {
    glBindBuffer(target, buffer);
}
void glBufferDataARB(GLenum target, GLsizeiptrARB size, const void* data, GLenum usage) {
    glBufferData(target, size, data, usage);
}
void glBufferSubDataARB(GLenum target, GLintptrARB offset, GLsizeiptrARB size, const void* data) {
    glBufferSubData(target, offset, size, data);
}
void glGetBufferSubDataARB(GLenum target, GLintptrARB offset, GLsizeiptrARB size, void* data) {
    glGetBufferSubData(target, offset, size, data);
}
void* glMapBufferARB(GLenum target, GLenum access) {
    return glMapBuffer(target, access);
}
GLboolean glUnmapBufferARB(GLenum target) {
    return glUnmapBuffer(target);
}
void glGetBufferParameterivARB(GLenum target, GLenum pname, GLint* params) {
    glGetBufferParameteriv(target, pname, params);
}
void glGetBufferPointervARB(GLenum target, GLenum pname, void** params) {
    glGetBufferPointerv(target, pname, params);
}

} // extern "C"
