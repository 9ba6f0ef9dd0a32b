// Buffer objects through the exported API (GL 1.5 section 2.9, ARB_vertex_buffer_object), each test on
// its own OSMesa context: names, data, mapping and their errors; array pointers and indices as buffer
// offsets; the bindings in glGet and glPushClientAttrib; deletion while bound; draws from mapped buffers.

#include "gl_context_fixture.h"

#include <GL/glext.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace {

using swgl::test::GlContextTest;

class BufferObjectApi : public GlContextTest {
  protected:
    GLint integer(GLenum pname) {
        GLint value = -1;
        glGetIntegerv(pname, &value);
        return value;
    }
    GLint bufferParameter(GLenum target, GLenum pname) {
        GLint value = -1;
        glGetBufferParameteriv(target, pname, &value);
        return value;
    }
    // A bound GL_ARRAY_BUFFER holding `bytes`.
    GLuint makeArrayBuffer(const void* bytes, size_t size) {
        GLuint name = 0;
        glGenBuffers(1, &name);
        glBindBuffer(GL_ARRAY_BUFFER, name);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(size), bytes, GL_STATIC_DRAW);
        return name;
    }
    std::array<uint8_t, 4> pixel(int x, int y) {
        glFinish();
        const uint8_t* p = &buffer_[(y * kWidth + x) * 4];
        return {p[0], p[1], p[2], p[3]};
    }
};

// A quad covering the left half of the viewport, and its colours (all green).
constexpr float kLeftHalf[] = {-1, -1, 0, -1, 0, 1, -1, 1};
constexpr uint8_t kGreen[] = {0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255};
constexpr std::array<uint8_t, 4> kGreenPixel{0, 255, 0, 255}, kBlackPixel{0, 0, 0, 0};

TEST_F(BufferObjectApi, NamesExistOnlyOnceBound) {
    GLuint names[2] = {};
    glGenBuffers(2, names);
    EXPECT_NE(names[0], 0u);
    EXPECT_NE(names[0], names[1]);
    EXPECT_FALSE(glIsBuffer(names[0])); // generated, not yet bound
    glBindBuffer(GL_ARRAY_BUFFER, names[0]);
    EXPECT_TRUE(glIsBuffer(names[0]));
    EXPECT_EQ(integer(GL_ARRAY_BUFFER_BINDING), GLint(names[0]));
    EXPECT_FALSE(glIsBuffer(0));
    glDeleteBuffers(2, names);
    EXPECT_FALSE(glIsBuffer(names[0]));
    EXPECT_EQ(integer(GL_ARRAY_BUFFER_BINDING), 0); // deleting a bound buffer unbinds it
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(BufferObjectApi, NameErrors) {
    GLuint name = 0;
    glGenBuffers(-1, &name);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glDeleteBuffers(-1, &name);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glBindBuffer(GL_TEXTURE_2D, 1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_FALSE(glIsBuffer(1));
    glBegin(GL_POINTS);
    glBindBuffer(GL_ARRAY_BUFFER, 1);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(integer(GL_ARRAY_BUFFER_BINDING), 0);
}

TEST_F(BufferObjectApi, DataRoundTripsAndParametersReportIt) {
    const uint8_t bytes[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    makeArrayBuffer(bytes, sizeof bytes);
    EXPECT_EQ(bufferParameter(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 8);
    EXPECT_EQ(bufferParameter(GL_ARRAY_BUFFER, GL_BUFFER_USAGE), GL_STATIC_DRAW);
    EXPECT_EQ(bufferParameter(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS), GL_READ_WRITE);
    EXPECT_EQ(bufferParameter(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), GL_FALSE);
    const uint8_t patch[3] = {30, 40, 50};
    glBufferSubData(GL_ARRAY_BUFFER, 2, 3, patch);
    uint8_t read[8] = {};
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 8, read);
    const uint8_t expected[8] = {1, 2, 30, 40, 50, 6, 7, 8};
    EXPECT_EQ(std::memcmp(read, expected, 8), 0);
    glBufferData(GL_ARRAY_BUFFER, 3, nullptr, GL_DYNAMIC_COPY);
    EXPECT_EQ(bufferParameter(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 3);
    EXPECT_EQ(bufferParameter(GL_ARRAY_BUFFER, GL_BUFFER_USAGE), GL_DYNAMIC_COPY);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(BufferObjectApi, DataErrorsLeaveTheBufferAlone) {
    glBufferData(GL_ARRAY_BUFFER, 4, nullptr, GL_STATIC_DRAW); // buffer 0 bound
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    const uint8_t bytes[4] = {9, 8, 7, 6};
    makeArrayBuffer(bytes, sizeof bytes);
    glBufferData(GL_ARRAY_BUFFER, -1, nullptr, GL_STATIC_DRAW);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glBufferData(GL_ARRAY_BUFFER, 4, nullptr, GL_RGBA);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glBufferData(GL_TEXTURE_2D, 4, nullptr, GL_STATIC_DRAW);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glBufferSubData(GL_ARRAY_BUFFER, 2, 3, bytes); // past the end
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glBufferSubData(GL_ARRAY_BUFFER, -1, 1, bytes);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    uint8_t read[4] = {};
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, read);
    EXPECT_EQ(std::memcmp(read, bytes, 4), 0);
    EXPECT_EQ(bufferParameter(GL_ARRAY_BUFFER, GL_BUFFER_USAGE), GL_STATIC_DRAW);
    GLint unchanged = -7;
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_TEXTURE_2D, &unchanged);
    EXPECT_EQ(unchanged, -7);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(bufferParameter(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_SIZE), -1); // none bound
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}

TEST_F(BufferObjectApi, MappingGivesTheDataAndBlocksOtherAccess) {
    const uint8_t bytes[4] = {1, 2, 3, 4};
    makeArrayBuffer(bytes, sizeof bytes);
    void* pointer = nullptr;
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &pointer);
    EXPECT_EQ(pointer, nullptr);
    auto* mapped = static_cast<uint8_t*>(glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY));
    ASSERT_NE(mapped, nullptr);
    EXPECT_EQ(bufferParameter(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), GL_TRUE);
    EXPECT_EQ(bufferParameter(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS), GL_WRITE_ONLY);
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &pointer);
    EXPECT_EQ(pointer, mapped);
    mapped[0] = 99;
    EXPECT_EQ(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY), nullptr); // already mapped
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    glBufferSubData(GL_ARRAY_BUFFER, 0, 1, bytes);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_TRUE);
    EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_FALSE);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    uint8_t read[4] = {};
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, read);
    EXPECT_EQ(read[0], 99);
    EXPECT_EQ(glMapBuffer(GL_ARRAY_BUFFER, GL_RGBA), nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &pointer);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(BufferObjectApi, ArraysRecordTheBufferBoundAtTheirPointerCall) {
    const GLuint vertices = makeArrayBuffer(kLeftHalf, sizeof kLeftHalf);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, kGreen);
    EXPECT_EQ(integer(GL_VERTEX_ARRAY_BUFFER_BINDING), GLint(vertices));
    EXPECT_EQ(integer(GL_COLOR_ARRAY_BUFFER_BINDING), 0);
    EXPECT_EQ(integer(GL_ARRAY_BUFFER_BINDING), 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_QUADS, 0, 4);
    EXPECT_EQ(pixel(2, 8), kGreenPixel);
    EXPECT_EQ(pixel(12, 8), kBlackPixel);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(BufferObjectApi, OffsetsAndIndicesComeFromTheBuffers) {
    // Interleaved C4UB_V2F at an offset of 8 bytes, indices at an offset of 2 bytes.
    struct Vertex {
        uint8_t color[4];
        float position[2];
    };
    std::vector<uint8_t> storage(8);
    for (int i = 0; i < 4; ++i) {
        Vertex vertex{{0, 255, 0, 255}, {kLeftHalf[2 * i], kLeftHalf[2 * i + 1]}};
        const auto* bytes = reinterpret_cast<const uint8_t*>(&vertex);
        storage.insert(storage.end(), bytes, bytes + sizeof vertex);
    }
    makeArrayBuffer(storage.data(), storage.size());
    glInterleavedArrays(GL_C4UB_V2F, 0, reinterpret_cast<const void*>(8));
    const GLushort indices[] = {0xFFFF, 0, 1, 2, 3};
    GLuint elements = 0;
    glGenBuffers(1, &elements);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elements);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
    EXPECT_EQ(integer(GL_ELEMENT_ARRAY_BUFFER_BINDING), GLint(elements));
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_SHORT, reinterpret_cast<const void*>(2));
    EXPECT_EQ(pixel(2, 8), kGreenPixel);
    EXPECT_EQ(pixel(12, 8), kBlackPixel);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(BufferObjectApi, IndicesPastTheBufferDrawNothing) {
    makeArrayBuffer(kLeftHalf, sizeof kLeftHalf);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    glEnableClientState(GL_VERTEX_ARRAY);
    const GLubyte indices[] = {0, 1, 2, 3};
    GLuint elements = 0;
    glGenBuffers(1, &elements);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, elements);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, reinterpret_cast<const void*>(1));
    EXPECT_EQ(pixel(2, 8), kBlackPixel);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(pixel(2, 8), (std::array<uint8_t, 4>{255, 255, 255, 255}));
}

TEST_F(BufferObjectApi, DrawingFromAMappedBufferIsAnError) {
    makeArrayBuffer(kLeftHalf, sizeof kLeftHalf);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    glEnableClientState(GL_VERTEX_ARRAY);
    ASSERT_NE(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY), nullptr);
    glDrawArrays(GL_QUADS, 0, 4);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(pixel(2, 8), kBlackPixel);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glDrawArrays(GL_QUADS, 0, 4);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(pixel(2, 8), (std::array<uint8_t, 4>{255, 255, 255, 255}));
}

TEST_F(BufferObjectApi, PushClientAttribSavesTheBindings) {
    const GLuint first = makeArrayBuffer(kLeftHalf, sizeof kLeftHalf);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glVertexPointer(2, GL_FLOAT, 0, kLeftHalf);
    EXPECT_EQ(integer(GL_VERTEX_ARRAY_BUFFER_BINDING), 0);
    glPopClientAttrib();
    EXPECT_EQ(integer(GL_ARRAY_BUFFER_BINDING), GLint(first));
    EXPECT_EQ(integer(GL_VERTEX_ARRAY_BUFFER_BINDING), GLint(first));
}

TEST_F(BufferObjectApi, DeletingUnbindsTheArraysToo) {
    GLuint name = makeArrayBuffer(kLeftHalf, sizeof kLeftHalf);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    glDeleteBuffers(1, &name);
    EXPECT_EQ(integer(GL_VERTEX_ARRAY_BUFFER_BINDING), 0);
    EXPECT_EQ(integer(GL_ARRAY_BUFFER_BINDING), 0);
}

TEST_F(BufferObjectApi, ListsKeepTheVerticesReadAtCompileTime) {
    makeArrayBuffer(kLeftHalf, sizeof kLeftHalf);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    glEnableClientState(GL_VERTEX_ARRAY);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_QUADS, 0, 4);
    glEndList();
    const float elsewhere[8] = {};
    glBufferData(GL_ARRAY_BUFFER, sizeof elsewhere, elsewhere, GL_STATIC_DRAW);
    glCallList(list);
    EXPECT_EQ(pixel(2, 8), (std::array<uint8_t, 4>{255, 255, 255, 255}));
}

TEST_F(BufferObjectApi, ArbNamesAreTheSameCommandsAndListed) {
    GLuint name = 0;
    glGenBuffersARB(1, &name);
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, name);
    EXPECT_TRUE(glIsBufferARB(name));
    glBufferDataARB(GL_ARRAY_BUFFER_ARB, 4, nullptr, GL_STREAM_DRAW_ARB);
    GLint size = 0;
    glGetBufferParameterivARB(GL_ARRAY_BUFFER_ARB, GL_BUFFER_SIZE_ARB, &size);
    EXPECT_EQ(size, 4);
    const auto* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    EXPECT_NE(std::strstr(extensions, "GL_ARB_vertex_buffer_object "), nullptr);
    EXPECT_NE(OSMesaGetProcAddress("glMapBufferARB"), nullptr);
}

} // namespace
