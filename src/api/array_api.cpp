// Vertex arrays (GL 1.5 section 2.8): the gl*Pointer commands (with GL 1.4's secondary colour and fog
// coordinate arrays), glInterleavedArrays, glClientActiveTexture, glGetPointerv, glArrayElement and
// the array draws.
//
// Array state is client state: the pointer commands run at once even while a list is compiled
// (section 5.4). glArrayElement and the draws are compiled with the array data read when they are
// issued, so a list replays the vertices even after the arrays change. Not compiling, a draw fills
// ctx.batch straight from the arrays and flushes it as one primitive batch.
//
// With a buffer bound to GL_ARRAY_BUFFER, a pointer command records it with the array and the pointer
// is an offset into it; with one bound to GL_ELEMENT_ARRAY_BUFFER, draws read their indices from it
// (GL 1.5 section 2.9).
//
// As in Mesa, a draw leaves the current colour, normal, ... untouched (GL 1.5 leaves them undefined for
// the enabled arrays); glArrayElement sets them, being defined as glColor, glNormal, ... then glVertex.

#include "context/array_fetch.h"
#include "context/begin_end.h"
#include "context/interleaved_formats.h"
#include "context/submit.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <new>
#include <span>

using namespace swgl;
using namespace swgl::context;

namespace {

// ---------------------------------------------------------------- pointer state (table 2.4)

using ArraySelector = ArrayBinding& (*)(Context&);

struct PointerRule {
    std::span<const GLenum> types;
    GLint minSize, maxSize;
};

constexpr GLenum kVertexTypes[] = {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
constexpr GLenum kNormalTypes[] = {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
constexpr GLenum kColorTypes[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT,
                                  GL_INT,  GL_UNSIGNED_INT,  GL_FLOAT, GL_DOUBLE};
constexpr GLenum kIndexTypes[] = {GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
constexpr GLenum kTexCoordTypes[] = {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE};
constexpr GLenum kFogCoordTypes[] = {GL_FLOAT, GL_DOUBLE};

constexpr PointerRule kVertexRule{kVertexTypes, 2, 4};
constexpr PointerRule kNormalRule{kNormalTypes, 3, 3};
constexpr PointerRule kColorRule{kColorTypes, 3, 4};
constexpr PointerRule kIndexRule{kIndexTypes, 1, 1};
constexpr PointerRule kTexCoordRule{kTexCoordTypes, 1, 4};
// GL 1.5 allows only size 3; Mesa 22 also takes 4 (measured), whose alpha the colour sum ignores.
constexpr PointerRule kSecondaryColorRule{kColorTypes, 3, 4};
constexpr PointerRule kFogCoordRule{kFogCoordTypes, 1, 1};

ArrayBinding& vertexArray(Context& ctx) {
    return ctx.arrays.vertex;
}
ArrayBinding& normalArray(Context& ctx) {
    return ctx.arrays.normal;
}
ArrayBinding& colorArray(Context& ctx) {
    return ctx.arrays.color;
}
ArrayBinding& indexArray(Context& ctx) {
    return ctx.arrays.index;
}
// With one texture unit the client-active unit always names this array.
ArrayBinding& texCoordArray(Context& ctx) {
    return ctx.arrays.texCoord;
}
ArrayBinding& edgeFlagArray(Context& ctx) {
    return ctx.arrays.edgeFlag;
}
ArrayBinding& secondaryColorArray(Context& ctx) {
    return ctx.arrays.secondaryColor;
}
ArrayBinding& fogCoordArray(Context& ctx) {
    return ctx.arrays.fogCoord;
}

void storePointer(ArrayBinding& binding, GLint size, GLenum type, GLsizei stride, const void* pointer,
                  const BufferBinding& buffer) {
    binding.size = size;
    binding.type = type;
    binding.stride = stride;
    binding.pointer = pointer;
    binding.buffer = buffer;
}

// Checked in Mesa's order (stride, type, size); on an error nothing changes.
void setPointer(ArraySelector select, const PointerRule& rule, GLint size, GLenum type, GLsizei stride,
                const void* pointer) {
    runNowVoid([&](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (stride < 0) return setError(ctx, GL_INVALID_VALUE);
        if (std::find(rule.types.begin(), rule.types.end(), type) == rule.types.end())
            return setError(ctx, GL_INVALID_ENUM);
        if (size < rule.minSize || size > rule.maxSize) return setError(ctx, GL_INVALID_VALUE);
        storePointer(select(ctx), size, type, stride, pointer, ctx.arrays.arrayBuffer);
    });
}

// `pointer` moved by `bytes` as an address: with a buffer object bound it is an offset and may be
// null, and null plus an offset is undefined as pointer arithmetic (found by tests/fuzz).
const void* offsetPointer(const void* pointer, size_t bytes) {
    return reinterpret_cast<const void*>(reinterpret_cast<uintptr_t>(pointer) + bytes);
}

// glInterleavedArrays' effect, step by step as section 2.8 lists it. The secondary colour and fog
// coordinate arrays keep their state, as in Mesa 22 (measured).
void setInterleaved(Context& ctx, const InterleavedLayout& layout, GLsizei stride, const void* pointer) {
    const void* base = pointer;
    const GLsizei effectiveStride = stride != 0 ? stride : layout.stride;
    ClientArrayState& arrays = ctx.arrays;
    const BufferBinding& buffer = arrays.arrayBuffer;
    arrays.edgeFlag.enabled = false;
    arrays.index.enabled = false;
    arrays.texCoord.enabled = layout.texCoordSize != 0;
    if (arrays.texCoord.enabled)
        storePointer(arrays.texCoord, layout.texCoordSize, GL_FLOAT, effectiveStride, base, buffer);
    arrays.color.enabled = layout.colorSize != 0;
    if (arrays.color.enabled)
        storePointer(arrays.color, layout.colorSize, layout.colorType, effectiveStride,
                     offsetPointer(base, layout.colorOffset), buffer);
    arrays.normal.enabled = layout.normal;
    if (arrays.normal.enabled)
        storePointer(arrays.normal, 3, GL_FLOAT, effectiveStride, offsetPointer(base, layout.normalOffset),
                     buffer);
    arrays.vertex.enabled = true;
    storePointer(arrays.vertex, layout.vertexSize, GL_FLOAT, effectiveStride,
                 offsetPointer(base, layout.vertexOffset), buffer);
}

struct PointerQuery {
    GLenum pname;
    ArraySelector select;
};

const PointerQuery kPointerQueries[] = {
    {GL_VERTEX_ARRAY_POINTER, vertexArray},
    {GL_NORMAL_ARRAY_POINTER, normalArray},
    {GL_COLOR_ARRAY_POINTER, colorArray},
    {GL_INDEX_ARRAY_POINTER, indexArray},
    {GL_TEXTURE_COORD_ARRAY_POINTER, texCoordArray},
    {GL_EDGE_FLAG_ARRAY_POINTER, edgeFlagArray},
    {GL_SECONDARY_COLOR_ARRAY_POINTER, secondaryColorArray},
    {GL_FOG_COORDINATE_ARRAY_POINTER, fogCoordArray},
};

void getPointer(Context& ctx, GLenum pname, void** params) {
    if (rejectInsideBeginEnd(ctx)) return;
    for (const PointerQuery& query : kPointerQueries) {
        if (query.pname != pname) continue;
        *params = const_cast<void*>(query.select(ctx).pointer);
        return;
    }
    if (pname == GL_FEEDBACK_BUFFER_POINTER) {
        *params = ctx.renderMode.feedback.buffer;
        return;
    }
    if (pname == GL_SELECTION_BUFFER_POINTER) {
        *params = ctx.renderMode.selection.buffer;
        return;
    }
    setError(ctx, GL_INVALID_ENUM);
}

// ---------------------------------------------------------------- glArrayElement

void applyArrayElement(Context& ctx, const ArrayElementValues& values) {
    CurrentState& current = ctx.current;
    if (values.edgeFlag) current.edgeFlag = *values.edgeFlag;
    if (values.texCoord) current.texCoord = *values.texCoord;
    if (values.color) current.color = *values.color;
    if (values.secondaryColor) current.secondaryColor = *values.secondaryColor;
    if (values.fogCoord) current.fogCoord = *values.fogCoord;
    if (values.normal) current.normal = *values.normal;
    // As glVertex: outside glBegin/glEnd a vertex has no effect and raises no error.
    if (values.position && ctx.insideBeginEnd)
        batchForNextVertex(ctx).append(*values.position, current.color, current.secondaryColor,
                                       current.fogCoord, current.normal, current.texCoord, current.edgeFlag);
}

void arrayElement(GLint index) {
    Context* ctx = currentContext();
    if (!ctx || index < 0) return;
    const ArrayElementValues values = ArrayFetcher(ctx->arrays).element(static_cast<size_t>(index));
    submit([values](Context& c) { applyArrayElement(c, values); });
}

// ---------------------------------------------------------------- draws

bool isPrimitiveMode(GLenum mode) {
    return mode <= GL_POLYGON;
}
bool isIndexType(GLenum type) {
    return type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
}

// A draw compiled into a list: its vertices as read at compile time.
struct RecordedDraw {
    GLenum mode;
    ArraySourcedAttributes sourced;
    geometry::VertexBatch batch;
};

template <class T> void fillWith(std::vector<T>& values, const T& value) {
    std::fill(values.begin(), values.end(), value);
}

// Appends values[first .. first + count - 1] to `to`, or `current` that many times where the array
// was disabled at compile time.
template <class T>
void appendRecorded(std::vector<T>& to, const std::vector<T>& values, size_t first, size_t count,
                    bool sourced, const T& current) {
    if (sourced)
        to.insert(to.end(), values.begin() + first, values.begin() + first + count);
    else
        to.insert(to.end(), count, current);
}

void appendRecordedRange(Context& ctx, const RecordedDraw& draw, size_t first, size_t count) {
    const geometry::VertexBatch& recorded = draw.batch;
    const ArraySourcedAttributes& sourced = draw.sourced;
    const CurrentState& current = ctx.current;
    geometry::VertexBatch& batch = ctx.batch;
    appendRecorded(batch.objectPos, recorded.objectPos, first, count, true, Vec4{});
    appendRecorded(batch.color, recorded.color, first, count, sourced.color, current.color);
    appendRecorded(batch.secondaryColor, recorded.secondaryColor, first, count, sourced.secondaryColor,
                   current.secondaryColor);
    appendRecorded(batch.fogCoord, recorded.fogCoord, first, count, sourced.fogCoord, current.fogCoord);
    appendRecorded(batch.normal, recorded.normal, first, count, sourced.normal, current.normal);
    appendRecorded(batch.texCoord, recorded.texCoord, first, count, sourced.texCoord, current.texCoord);
    appendRecorded(batch.edgeFlag, recorded.edgeFlag, first, count, sourced.edgeFlag,
                   uint8_t(current.edgeFlag ? 1 : 0));
}

void playRecordedDraw(Context& ctx, const RecordedDraw& draw) {
    if (rejectInsideBeginEnd(ctx)) return;
    // Vertices in order stream a block at a time, so that playing a list holds a block, not a second
    // copy of the draw; an indexed draw keeps its indices and is drawn whole.
    if (draw.batch.indices.empty())
        return streamPrimitive(ctx, draw.mode, size_t(draw.batch.size()), [&](size_t first, size_t count) {
            appendRecordedRange(ctx, draw, first, count);
        });
    ctx.batch = draw.batch;
    // Attributes whose array was disabled at compile time take the values current when the list runs.
    if (!draw.sourced.color) fillWith(ctx.batch.color, ctx.current.color);
    if (!draw.sourced.secondaryColor) fillWith(ctx.batch.secondaryColor, ctx.current.secondaryColor);
    if (!draw.sourced.fogCoord) fillWith(ctx.batch.fogCoord, ctx.current.fogCoord);
    if (!draw.sourced.normal) fillWith(ctx.batch.normal, ctx.current.normal);
    if (!draw.sourced.texCoord) fillWith(ctx.batch.texCoord, ctx.current.texCoord);
    if (!draw.sourced.edgeFlag) fillWith(ctx.batch.edgeFlag, uint8_t(ctx.current.edgeFlag ? 1 : 0));
    flushBatch(ctx, draw.mode);
}

// `fill(fetcher, current, batch)` appends the draw's vertices; it runs only with the vertex array on.
template <class Fill> void recordDraw(Context& ctx, GLenum mode, const Fill& fill) {
    const ArrayFetcher fetcher(ctx.arrays);
    auto draw = std::make_shared<RecordedDraw>(RecordedDraw{mode, fetcher.sourced(), {}});
    if (fetcher.hasVertices()) fill(fetcher, ctx.current, draw->batch);
    submit([draw = std::shared_ptr<const RecordedDraw>(std::move(draw))](Context& c) {
        playRecordedDraw(c, *draw);
    });
}

template <class Fill> void drawNow(Context& ctx, GLenum mode, const Fill& fill) {
    const ArrayFetcher fetcher(ctx.arrays);
    if (!fetcher.hasVertices()) return;
    ctx.batch.clear();
    fill(fetcher, ctx.current, ctx.batch);
    flushBatch(ctx, mode);
}

bool isMapped(const BufferBinding& buffer) {
    return buffer.object && buffer.object->mapped;
}

// GL 1.5 section 2.9.3: a draw must not read a buffer that is mapped.
bool readsMappedBuffer(const ClientArrayState& arrays, bool indexed) {
    for (const ArrayBinding* array : {&arrays.vertex, &arrays.color, &arrays.secondaryColor, &arrays.fogCoord,
                                      &arrays.normal, &arrays.texCoord, &arrays.edgeFlag, &arrays.index})
        if (array->enabled && isMapped(array->buffer)) return true;
    return indexed && isMapped(arrays.elementArrayBuffer);
}

// The shared frame of every draw. `error` is the result of the command's parameter checks: while
// compiling it is recorded and raised when the list runs, as Mesa does. `indexed`: it reads indices.
// `fill` makes the draw's whole batch (recorded into a list); `drawAtOnce(ctx)` draws it now.
template <class Fill, class DrawAtOnce>
void drawWith(GLenum mode, GLenum error, bool indexed, const Fill& fill, const DrawAtOnce& drawAtOnce) {
    Context* ctx = currentContext();
    if (!ctx) return;
    if (error == GL_NO_ERROR && readsMappedBuffer(ctx->arrays, indexed)) error = GL_INVALID_OPERATION;
    try {
        if (ctx->lists.compiling()) {
            if (error != GL_NO_ERROR) return submit([error](Context& c) { setError(c, error); });
            return recordDraw(*ctx, mode, fill);
        }
        if (rejectInsideBeginEnd(*ctx)) return;
        if (error != GL_NO_ERROR) return setError(*ctx, error);
        drawAtOnce(*ctx);
    } catch (const std::bad_alloc&) {
        // A count too large to hold: GL's answer is GL_OUT_OF_MEMORY, not an exception through C.
        ctx->batch.clear();
        setError(*ctx, GL_OUT_OF_MEMORY);
    }
}

template <class Fill> void draw(GLenum mode, GLenum error, bool indexed, const Fill& fill) {
    drawWith(mode, error, indexed, fill, [&](Context& ctx) { drawNow(ctx, mode, fill); });
}

GLenum drawArraysError(GLenum mode, GLsizei count) {
    if (count < 0) return GL_INVALID_VALUE;
    if (!isPrimitiveMode(mode)) return GL_INVALID_ENUM;
    return GL_NO_ERROR;
}

GLenum drawElementsError(GLenum mode, GLsizei count, GLenum type) {
    if (GLenum error = drawArraysError(mode, count)) return error;
    if (!isIndexType(type)) return GL_INVALID_ENUM;
    return GL_NO_ERROR;
}

// Lists of separate primitives (points, lines, triangles, quads) are drawn in pieces of whole
// primitives: the same fragments in the same order as one batch, while a draw's memory stays bounded
// by the piece (a million-triangle glDrawElements would otherwise hold every vertex, transformed, at
// once). glDrawArrays streams strips, fans, loops and polygons as glBegin/glEnd does
// (drawArrayRangeStreamed, context/begin_end.h); glDrawElements draws them whole.
constexpr size_t kPieceElements = 3 * 4096; // a multiple of 1, 2, 3 and 4 vertices

bool isSeparatePrimitives(GLenum mode) {
    return mode == GL_POINTS || mode == GL_LINES || mode == GL_TRIANGLES || mode == GL_QUADS;
}

template <class DrawPiece> void drawInPieces(GLenum mode, size_t count, const DrawPiece& drawPiece) {
    if (!isSeparatePrimitives(mode) || count <= kPieceElements) return drawPiece(0, count);
    for (size_t start = 0; start < count; start += kPieceElements)
        drawPiece(start, std::min(kPieceElements, count - start));
}

void drawArrays(GLenum mode, GLint first, GLsizei count) {
    const GLenum error = drawArraysError(mode, count);
    // A negative first names no elements; Mesa raises no error for it either.
    if (error != GL_NO_ERROR || first < 0) return draw(mode, error, false, [](auto&...) {});
    if (!isSeparatePrimitives(mode)) {
        const auto fill = [=](const ArrayFetcher& fetcher, const CurrentState& current, auto& batch) {
            fetchRange(fetcher, current, static_cast<size_t>(first), static_cast<size_t>(count), batch);
        };
        return drawWith(mode, GL_NO_ERROR, false, fill, [=](Context& ctx) {
            drawArrayRangeStreamed(ctx, mode, static_cast<size_t>(first), static_cast<size_t>(count));
        });
    }
    drawInPieces(mode, static_cast<size_t>(count), [=](size_t start, size_t pieceCount) {
        draw(mode, GL_NO_ERROR, false,
             [=](const ArrayFetcher& fetcher, const CurrentState& current, auto& batch) {
                 fetchRange(fetcher, current, static_cast<size_t>(first) + start, pieceCount, batch);
             });
    });
}

size_t indexBytes(GLenum type) {
    return type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
}

// With a buffer bound to GL_ELEMENT_ARRAY_BUFFER, `indices` is a byte offset into it (section 2.9.2).
// Indices that would run past the buffer's end draw nothing rather than read beyond it.
const void* resolveIndices(const ClientArrayState& arrays, GLenum type, GLsizei count, const void* indices) {
    const BufferBinding& buffer = arrays.elementArrayBuffer;
    if (!buffer.object) return indices;
    const auto offset = reinterpret_cast<uintptr_t>(indices);
    const size_t bytes = indexBytes(type) * static_cast<size_t>(std::max(count, 0));
    const std::vector<unsigned char>& data = buffer.object->data;
    if (offset > data.size() || bytes > data.size() - offset) return nullptr;
    return data.data() + offset;
}

void drawElements(GLenum mode, GLsizei count, GLenum type, const void* indices, GLenum error) {
    const Context* ctx = currentContext();
    if (!ctx) return;
    const void* resolved = resolveIndices(ctx->arrays, type, count, indices);
    if (error != GL_NO_ERROR || !resolved) return draw(mode, error, true, [](auto&...) {});
    drawInPieces(mode, static_cast<size_t>(count), [=](size_t start, size_t pieceCount) {
        const auto* first = static_cast<const unsigned char*>(resolved) + start * indexBytes(type);
        draw(mode, GL_NO_ERROR, true,
             [=](const ArrayFetcher& fetcher, const CurrentState& current, auto& batch) {
                 fetchIndexed(fetcher, current, type, first, pieceCount, batch);
             });
    });
}

// Section 2.8: the multi-draws are their single draws in order, each its own set of primitives.
// All counts are checked before anything is drawn.
GLenum multiDrawError(GLenum mode, const GLsizei* counts, GLsizei drawCount) {
    if (drawCount < 0) return GL_INVALID_VALUE;
    for (GLsizei i = 0; counts && i < drawCount; ++i)
        if (counts[i] < 0) return GL_INVALID_VALUE;
    return isPrimitiveMode(mode) ? GL_NO_ERROR : GL_INVALID_ENUM;
}

void multiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei drawCount) {
    if (GLenum error = multiDrawError(mode, count, drawCount))
        return draw(mode, error, false, [](auto&...) {});
    if (!first || !count) return;
    for (GLsizei i = 0; i < drawCount; ++i)
        drawArrays(mode, first[i], count[i]);
}

void multiDrawElements(GLenum mode, const GLsizei* count, GLenum type, const void* const* indices,
                       GLsizei drawCount) {
    GLenum error = multiDrawError(mode, count, drawCount);
    if (error == GL_NO_ERROR && !isIndexType(type)) error = GL_INVALID_ENUM;
    if (error != GL_NO_ERROR) return draw(mode, error, true, [](auto&...) {});
    if (!count || !indices) return;
    for (GLsizei i = 0; i < drawCount; ++i)
        drawElements(mode, count[i], type, indices[i], GL_NO_ERROR);
}

} // namespace

extern "C" {

void glVertexPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
    setPointer(vertexArray, kVertexRule, size, type, stride, pointer);
}
void glNormalPointer(GLenum type, GLsizei stride, const void* pointer) {
    setPointer(normalArray, kNormalRule, 3, type, stride, pointer);
}
void glColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
    setPointer(colorArray, kColorRule, size, type, stride, pointer);
}
void glIndexPointer(GLenum type, GLsizei stride, const void* pointer) {
    setPointer(indexArray, kIndexRule, 1, type, stride, pointer);
}
void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
    setPointer(texCoordArray, kTexCoordRule, size, type, stride, pointer);
}
void glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const void* pointer) {
    setPointer(secondaryColorArray, kSecondaryColorRule, size, type, stride, pointer);
}
void glFogCoordPointer(GLenum type, GLsizei stride, const void* pointer) {
    setPointer(fogCoordArray, kFogCoordRule, 1, type, stride, pointer);
}
void glSecondaryColorPointerEXT(GLint size, GLenum type, GLsizei stride, const void* pointer) {
    glSecondaryColorPointer(size, type, stride, pointer);
}
void glFogCoordPointerEXT(GLenum type, GLsizei stride, const void* pointer) {
    glFogCoordPointer(type, stride, pointer);
}
void glEdgeFlagPointer(GLsizei stride, const void* pointer) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (stride < 0) return setError(ctx, GL_INVALID_VALUE);
        ctx.arrays.edgeFlag.stride = stride;
        ctx.arrays.edgeFlag.pointer = pointer;
        ctx.arrays.edgeFlag.buffer = ctx.arrays.arrayBuffer;
    });
}

void glInterleavedArrays(GLenum format, GLsizei stride, const void* pointer) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (stride < 0) return setError(ctx, GL_INVALID_VALUE);
        const InterleavedLayout* layout = findInterleavedLayout(format);
        if (!layout) return setError(ctx, GL_INVALID_ENUM);
        setInterleaved(ctx, *layout, stride, pointer);
    });
}

void glClientActiveTexture(GLenum texture) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        // Units past GL_MAX_TEXTURE_UNITS are GL_INVALID_ENUM (GL 1.5 section 2.7).
        if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + kMaxTextureUnits)
            return setError(ctx, GL_INVALID_ENUM);
        ctx.arrays.clientActiveTexture = texture;
    });
}

void glGetPointerv(GLenum pname, void** params) {
    if (!params) return;
    runNowVoid([=](Context& ctx) { getPointer(ctx, pname, params); });
}

void glArrayElement(GLint i) {
    arrayElement(i);
}

void glDrawArrays(GLenum mode, GLint first, GLsizei count) {
    drawArrays(mode, first, count);
}

void glDrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
    drawElements(mode, count, type, indices, drawElementsError(mode, count, type));
}

// The index range is a promise the caller makes; the indices are read as given.
void glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                         const void* indices) {
    GLenum error = count < 0 || end < start ? GL_INVALID_VALUE : drawElementsError(mode, count, type);
    drawElements(mode, count, type, indices, error);
}

void glMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei drawcount) {
    multiDrawArrays(mode, first, count, drawcount);
}

void glMultiDrawElements(GLenum mode, const GLsizei* count, GLenum type, const void* const* indices,
                         GLsizei drawcount) {
    multiDrawElements(mode, count, type, indices, drawcount);
}

// GL_EXT_multi_draw_arrays' names, exported by Mesa.
void glMultiDrawArraysEXT(GLenum mode, const GLint* first, const GLsizei* count, GLsizei drawcount) {
    multiDrawArrays(mode, first, count, drawcount);
}

void glMultiDrawElementsEXT(GLenum mode, const GLsizei* count, GLenum type, const void* const* indices,
                            GLsizei drawcount) {
    multiDrawElements(mode, count, type, indices, drawcount);
}

// ---------------------------------------------------------------- EXT_vertex_array names
// The GL 1.1 commands under the extension's names. The pointer commands' `count` (how many elements
// the application has stored) is ignored, as Mesa 22 ignores it: draws read what they index.

void glVertexPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei, const void* pointer) {
    glVertexPointer(size, type, stride, pointer);
}
void glNormalPointerEXT(GLenum type, GLsizei stride, GLsizei, const void* pointer) {
    glNormalPointer(type, stride, pointer);
}
void glColorPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei, const void* pointer) {
    glColorPointer(size, type, stride, pointer);
}
void glIndexPointerEXT(GLenum type, GLsizei stride, GLsizei, const void* pointer) {
    glIndexPointer(type, stride, pointer);
}
void glTexCoordPointerEXT(GLint size, GLenum type, GLsizei stride, GLsizei, const void* pointer) {
    glTexCoordPointer(size, type, stride, pointer);
}
void glEdgeFlagPointerEXT(GLsizei stride, GLsizei, const GLboolean* pointer) {
    glEdgeFlagPointer(stride, pointer);
}
void glGetPointervEXT(GLenum pname, void** params) {
    glGetPointerv(pname, params);
}
void glArrayElementEXT(GLint i) {
    glArrayElement(i);
}
void glDrawArraysEXT(GLenum mode, GLint first, GLsizei count) {
    glDrawArrays(mode, first, count);
}

} // extern "C"
