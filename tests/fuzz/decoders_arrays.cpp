// Decoders of vertex arrays, buffer objects and the draws that read them. Client arrays point into
// blocks made by ClientData; block 255 stands for "no block": the offset is then the pointer itself,
// as a buffer object takes it. A draw is made only where GL may read every element it asks for
// (drawFits): reads past an array are the program's fault in GL, not the library's.

#include "decoder_support.h"
#include "gl_sizes.h"

#include <algorithm>

namespace swgl::fuzz {

namespace {

constexpr uint8_t kOffsetOnly = 255;
constexpr int64_t kMaxDrawCount = 1 << 16;

const void* arrayPointer(const Session& session, uint8_t block, uint16_t offset) {
    if (block == kOffsetOnly) return reinterpret_cast<const void*>(uintptr_t(offset));
    return session.clientPointer(block, offset);
}

void decodeClientData(Session& session, Input& in) {
    session.addClientBlock(in.blob());
}

// glVertexPointer, glColorPointer, glTexCoordPointer, glSecondaryColorPointer: size, type, stride.
template <void (*Function)(GLint, GLenum, GLsizei, const void*)>
void sizedPointerCall(Session& session, Input& in) {
    const auto [size, type, stride, block, offset] = in.args<GLint, GLenum, GLsizei, uint8_t, uint16_t>();
    Function(size, type, stride, arrayPointer(session, block, offset));
    session.atBegin.layout = {};
}

// glNormalPointer, glFogCoordPointer, glIndexPointer, glInterleavedArrays: type (or format), stride.
template <void (*Function)(GLenum, GLsizei, const void*)> void typedPointerCall(Session& session, Input& in) {
    const auto [type, stride, block, offset] = in.args<GLenum, GLsizei, uint8_t, uint16_t>();
    Function(type, stride, arrayPointer(session, block, offset));
    session.atBegin.layout = {};
}

void decodeEdgeFlagPointer(Session& session, Input& in) {
    const auto [stride, block, offset] = in.args<GLsizei, uint8_t, uint16_t>();
    glEdgeFlagPointer(stride, arrayPointer(session, block, offset));
    session.atBegin.layout = {};
}

// A draw of elements first .. first + count - 1. Where GL refuses it unread (between glBegin and
// glEnd, no list compiled) it is made anyway, to check that it is refused unread.
bool rangeReadable(const Session& session, int64_t first, int64_t count, const ArrayLayout& layout) {
    if (count <= 0 || session.refusedUnread()) return true;
    return count <= kMaxDrawCount && drawFits(session, layout, first, first + count - 1);
}

void decodeDrawArrays(Session& session, Input& in) {
    const auto [mode, first, count] = in.args<GLenum, GLint, GLsizei>();
    if (rangeReadable(session, first, count, session.arrayLayout())) glDrawArrays(mode, first, count);
}

void decodeArrayElement(Session& session, Input& in) {
    const GLint index = in.get<GLint>();
    const ArrayLayout layout = session.arrayLayout();
    if (drawFits(session, layout, index, index)) glArrayElement(index);
}

void decodeMultiDrawArrays(Session& session, Input& in) {
    const GLenum mode = in.get<GLenum>();
    const std::vector<GLint> firsts = in.list<GLint>();
    const std::vector<GLint> counts = in.list<GLint>();
    const ArrayLayout layout = session.arrayLayout();
    for (size_t i = 0; i < firsts.size(); ++i)
        if (!rangeReadable(session, firsts[i], i < counts.size() ? counts[i] : 0, layout)) return;
    const GLint* exactFirsts = session.allocateValues<GLint>(firsts.size(), firsts);
    const GLsizei* exactCounts = session.allocateValues<GLsizei>(firsts.size(), counts);
    if (exactFirsts && exactCounts) glMultiDrawArrays(mode, exactFirsts, exactCounts, GLsizei(firsts.size()));
}

size_t indexBytes(GLenum type) {
    return type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : type == GL_UNSIGNED_INT ? 4 : 0;
}

// The index values a glDrawElements reads, from client memory or the element buffer; false where
// they are not all readable (then the draw is left out).
bool readIndices(const Session& session, const void* indices, size_t count, size_t bytesEach,
                 std::vector<uint8_t>& bytes) {
    bytes.resize(count * bytesEach);
    if (!queriesAnswer()) return false; // the element buffer binding is not known
    GLint elementBuffer = 0, bufferSize = 0;
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &elementBuffer);
    if (elementBuffer == 0) {
        if (!session.clientRangeFits(static_cast<const uint8_t*>(indices), bytes.size())) return false;
        std::copy_n(static_cast<const uint8_t*>(indices), bytes.size(), bytes.begin());
        return true;
    }
    glGetBufferParameteriv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE, &bufferSize);
    const uintptr_t offset = reinterpret_cast<uintptr_t>(indices);
    if (offset > uintptr_t(bufferSize) || bytes.size() > uintptr_t(bufferSize) - offset) return false;
    glGetBufferSubData(GL_ELEMENT_ARRAY_BUFFER, GLintptr(offset), GLsizeiptr(bytes.size()), bytes.data());
    return true;
}

// Whether drawing `count` indices of `type` at `indices` reads only what GL may; `low` and `high`
// bound the index values a glDrawRangeElements promises (GL may read all of them).
bool elementsReadable(const Session& session, GLsizei count, GLenum type, const void* indices, int64_t low,
                      int64_t high) {
    const size_t bytesEach = indexBytes(type);
    if (count <= 0 || session.refusedUnread() || bytesEach == 0) return true;
    const ArrayLayout layout = session.arrayLayout();
    std::vector<uint8_t> bytes;
    if (count > kMaxDrawCount || !readIndices(session, indices, size_t(count), bytesEach, bytes))
        return false;
    int64_t lowest = low, highest = high;
    for (size_t i = 0; i < size_t(count); ++i) {
        uint32_t value = 0;
        std::memcpy(&value, bytes.data() + i * bytesEach, bytesEach);
        if (low <= high && (value < low || value > high)) return false; // outside the promised range
        lowest = std::min<int64_t>(lowest, value);
        highest = std::max<int64_t>(highest, value);
    }
    return drawFits(session, layout, std::min(lowest, low), highest);
}

void decodeDrawElements(Session& session, Input& in) {
    const auto [mode, count, type, block, offset] = in.args<GLenum, GLsizei, GLenum, uint8_t, uint16_t>();
    const void* indices = arrayPointer(session, block, offset);
    if (elementsReadable(session, count, type, indices, INT32_MAX, 0))
        glDrawElements(mode, count, type, indices);
}

void decodeDrawRangeElements(Session& session, Input& in) {
    const auto [mode, start, end, count, type, block, offset] =
        in.args<GLenum, GLuint, GLuint, GLsizei, GLenum, uint8_t, uint16_t>();
    const void* indices = arrayPointer(session, block, offset);
    if (start > end && elementsReadable(session, count, type, indices, INT32_MAX, 0))
        glDrawRangeElements(mode, start, end, count, type, indices); // GL_INVALID_VALUE
    else if (start <= end && elementsReadable(session, count, type, indices, start, end))
        glDrawRangeElements(mode, start, end, count, type, indices);
}

// Buffer objects (GL 1.5 section 2.9).
void decodeGenBuffers(Session& session, Input& in) {
    const uint8_t count = in.get<uint8_t>();
    if (GLuint* names = session.allocateValues<GLuint>(count)) glGenBuffers(count, names);
}

void decodeDeleteBuffers(Session& session, Input& in) {
    const std::vector<GLuint> names = in.list<GLuint>();
    if (const GLuint* exact = session.allocateValues<GLuint>(names.size(), names))
        glDeleteBuffers(GLsizei(names.size()), exact);
    session.atBegin.layout = {};
}

void decodeBufferData(Session& session, Input& in) {
    const GLenum target = in.get<GLenum>();
    const std::vector<uint8_t> data = in.blob();
    const GLenum usage = in.get<GLenum>();
    if (const uint8_t* exact = session.allocate(data.size(), data))
        glBufferData(target, GLsizeiptr(data.size()), exact, usage);
    session.atBegin.layout = {};
}

// glBufferData without data, of any size up to a megabyte (negative sizes are GL_INVALID_VALUE).
void decodeBufferDataEmpty(Session& session, Input& in) {
    const auto [target, size, usage] = in.args<GLenum, GLint, GLenum>();
    if (size <= (1 << 20)) glBufferData(target, size, nullptr, usage);
    session.atBegin.layout = {};
}

void decodeBufferSubData(Session&, Input& in) {
    const auto [target, offset] = in.args<GLenum, GLint>();
    const std::vector<uint8_t> data = in.blob();
    glBufferSubData(target, offset, GLsizeiptr(data.size()), data.data());
}

void decodeGetBufferSubData(Session& session, Input& in) {
    const auto [target, offset, size] = in.args<GLenum, GLint, GLint>();
    if (size > (1 << 20)) return;
    if (uint8_t* out = session.allocate(size_t(std::max(size, 0))))
        glGetBufferSubData(target, offset, size, out);
}

// glMapBuffer: the whole mapping is written (or read), as GL_BUFFER_SIZE says it may be.
void decodeMapBuffer(Session&, Input& in) {
    const auto [target, access, fill] = in.args<GLenum, GLenum, uint8_t>();
    auto* mapping = static_cast<uint8_t*>(glMapBuffer(target, access));
    GLint size = 0;
    glGetBufferParameteriv(target, GL_BUFFER_SIZE, &size);
    if (!mapping || size <= 0) return;
    if (access == GL_READ_ONLY) {
        volatile uint8_t sum = 0;
        for (GLint i = 0; i < size; ++i)
            sum = sum + mapping[i];
    } else {
        std::fill_n(mapping, size, fill);
    }
}

void decodeGetBufferPointerv(Session& session, Input& in) {
    const auto [target, pname] = in.args<GLenum, GLenum>();
    if (void** pointer = session.allocateValues<void*>(1)) glGetBufferPointerv(target, pname, pointer);
}

void decodeGetPointerv(Session& session, Input& in) {
    const GLenum pname = in.get<GLenum>();
    if (void** pointer = session.allocateValues<void*>(1)) glGetPointerv(pname, pointer);
}

int oneValue(GLenum) {
    return 1;
}

} // namespace

const Call kArrayCalls[] = {
    {"ClientData", "B", decodeClientData},
    {"glEnableClientState", "", clientStateCall<glEnableClientState>},
    {"glDisableClientState", "", clientStateCall<glDisableClientState>},
    {"glVertexPointer", "iuibw", sizedPointerCall<glVertexPointer>},
    {"glColorPointer", "iuibw", sizedPointerCall<glColorPointer>},
    {"glTexCoordPointer", "iuibw", sizedPointerCall<glTexCoordPointer>},
    {"glSecondaryColorPointer", "iuibw", sizedPointerCall<glSecondaryColorPointer>},
    {"glNormalPointer", "uibw", typedPointerCall<glNormalPointer>},
    {"glFogCoordPointer", "uibw", typedPointerCall<glFogCoordPointer>},
    {"glIndexPointer", "uibw", typedPointerCall<glIndexPointer>},
    {"glInterleavedArrays", "uibw", typedPointerCall<glInterleavedArrays>},
    {"glEdgeFlagPointer", "ibw", decodeEdgeFlagPointer},
    {"glDrawArrays", "uii", decodeDrawArrays},
    {"glArrayElement", "i", decodeArrayElement},
    {"glMultiDrawArrays", "uII", decodeMultiDrawArrays},
    {"glDrawElements", "uiubw", decodeDrawElements},
    {"glDrawRangeElements", "uuuiubw", decodeDrawRangeElements},
    {"glGenBuffers", "b", decodeGenBuffers},
    {"glDeleteBuffers", "U", decodeDeleteBuffers},
    {"glBindBuffer", "", clientStateCall<glBindBuffer>},
    {"glIsBuffer", "", scalarCall<glIsBuffer>},
    {"glBufferData", "uBu", decodeBufferData},
    {"BufferDataEmpty", "uiu", decodeBufferDataEmpty},
    {"glBufferSubData", "uiB", decodeBufferSubData},
    {"glGetBufferSubData", "uii", decodeGetBufferSubData},
    {"glMapBuffer", "uub", decodeMapBuffer},
    {"glUnmapBuffer", "", scalarCall<glUnmapBuffer>},
    {"glGetBufferParameteriv", "uu", getParameterVectorCall<GLint, glGetBufferParameteriv, oneValue>},
    {"glGetBufferPointerv", "uu", decodeGetBufferPointerv},
    {"glGetPointerv", "u", decodeGetPointerv},
};
const size_t kArrayCallCount = std::size(kArrayCalls);

} // namespace swgl::fuzz
