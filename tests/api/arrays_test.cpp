// Vertex arrays through the exported API (GL 1.5 section 2.8): the error cases of every array command,
// the state glInterleavedArrays sets, and one mesh drawn through every vertex path, which must give
// byte-identical images to the same mesh specified in immediate mode.

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <gtest/gtest.h>

#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <vector>

namespace {

constexpr int kWidth = 40, kHeight = 32;
constexpr int kColumns = 7, kRows = 6, kVertexCount = kColumns * kRows;

struct MeshVertex {
    float position[4];
    float color[4];
    uint8_t colorBytes[4];
    float normal[3];
    float texCoord[4];
};

// A warped grid with per-vertex colours and depth, and its triangles as indices.
struct Mesh {
    std::vector<MeshVertex> vertices;
    std::vector<float> positions; // XYZ per vertex
    std::vector<float> colors;    // RGBA per vertex
    std::vector<uint32_t> triangles;
};

Mesh buildMesh() {
    Mesh mesh;
    for (int row = 0; row < kRows; ++row) {
        for (int column = 0; column < kColumns; ++column) {
            const float u = column / float(kColumns - 1), v = row / float(kRows - 1);
            MeshVertex vertex{};
            const float position[4] = {-0.9f + 1.8f * u + 0.05f * std::sin(v * 7), -0.8f + 1.6f * v,
                                       0.5f * std::sin(u * 3 + v * 2), 1.0f};
            std::memcpy(vertex.position, position, sizeof position);
            const uint8_t bytes[4] = {uint8_t(40 + 200 * u), uint8_t(30 + 220 * v),
                                      uint8_t(255 - 180 * u * v), 255};
            std::memcpy(vertex.colorBytes, bytes, sizeof bytes);
            for (int i = 0; i < 4; ++i)
                vertex.color[i] = bytes[i] / 255.0f;
            const float normal[3] = {u - 0.5f, v - 0.5f, 1.0f};
            std::memcpy(vertex.normal, normal, sizeof normal);
            const float texCoord[4] = {u, v, 0.0f, 1.0f};
            std::memcpy(vertex.texCoord, texCoord, sizeof texCoord);
            mesh.vertices.push_back(vertex);
            mesh.positions.insert(mesh.positions.end(), position, position + 3);
            mesh.colors.insert(mesh.colors.end(), vertex.color, vertex.color + 4);
        }
    }
    for (uint32_t row = 0; row + 1 < kRows; ++row) {
        for (uint32_t column = 0; column + 1 < kColumns; ++column) {
            const uint32_t corner = row * kColumns + column;
            mesh.triangles.insert(mesh.triangles.end(), {corner, corner + 1, corner + kColumns + 1, corner,
                                                         corner + kColumns + 1, corner + kColumns});
        }
    }
    return mesh;
}

// The mesh's triangles with their vertices repeated, for glDrawArrays.
std::vector<MeshVertex> unrolled(const Mesh& mesh) {
    std::vector<MeshVertex> out;
    for (uint32_t index : mesh.triangles)
        out.push_back(mesh.vertices[index]);
    return out;
}

std::vector<float> gatherPositions(const std::vector<MeshVertex>& vertices) {
    std::vector<float> out;
    for (const MeshVertex& vertex : vertices)
        out.insert(out.end(), vertex.position, vertex.position + 3);
    return out;
}

std::vector<float> gatherColors(const std::vector<MeshVertex>& vertices) {
    std::vector<float> out;
    for (const MeshVertex& vertex : vertices)
        out.insert(out.end(), vertex.color, vertex.color + 4);
    return out;
}

class ArraysTest : public ::testing::Test {
  protected:
    void SetUp() override {
        context_ = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
        ASSERT_NE(context_, nullptr);
        pixels_.assign(kWidth * kHeight * 4, 0);
        ASSERT_TRUE(OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, kWidth, kHeight));
        mesh_ = buildMesh();
    }
    void TearDown() override {
        if (context_) OSMesaDestroyContext(context_);
    }

    // Renders `draw` in a fixed perspective view with depth testing and returns the pixels.
    std::vector<uint8_t> render(const std::function<void()>& draw) {
        glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.8, 0.8, -0.6, 0.6, 1.5, 10);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0, 0, -2.4f);
        glRotatef(-25, 1, 0.3f, 0);
        glColor4f(1, 1, 1, 1);
        draw();
        glFinish();
        return pixels_;
    }

    std::vector<uint8_t> renderImmediate() {
        return render([this] {
            glBegin(GL_TRIANGLES);
            for (uint32_t index : mesh_.triangles) {
                glColor4fv(mesh_.vertices[index].color);
                glVertex3fv(mesh_.vertices[index].position);
            }
            glEnd();
        });
    }

    void useSeparateArrays(const float* positions, const float* colors) {
        glVertexPointer(3, GL_FLOAT, 0, positions);
        glColorPointer(4, GL_FLOAT, 0, colors);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
    }

    // Pixels that are not the clear colour: a sanity check that something was drawn at all.
    static int coveredPixels(const std::vector<uint8_t>& image) {
        int covered = 0;
        for (size_t i = 0; i < image.size(); i += 4)
            if (image[i] != 26 || image[i + 1] != 26 || image[i + 2] != 26) ++covered;
        return covered;
    }

    static int differingBytes(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
        int count = 0;
        for (size_t i = 0; i < a.size() && i < b.size(); ++i)
            count += a[i] != b[i];
        return count + static_cast<int>(a.size() > b.size() ? a.size() - b.size() : b.size() - a.size());
    }

    const uint8_t* pixelAt(int x, int y) const { return &pixels_[(y * kWidth + x) * 4]; }

    OSMesaContext context_ = nullptr;
    std::vector<uint8_t> pixels_;
    Mesh mesh_;
};

void* pointerOf(GLenum pname) {
    void* pointer = reinterpret_cast<void*>(1);
    glGetPointerv(pname, &pointer);
    return pointer;
}

// ---------------------------------------------------------------- pointer state and its errors

TEST_F(ArraysTest, PointerErrorsLeaveStateUnchanged) {
    static const float data[16] = {};
    const void* other = data + 1;
    glVertexPointer(3, GL_FLOAT, 0, data);
    glColorPointer(4, GL_FLOAT, 0, data);
    glNormalPointer(GL_FLOAT, 0, data);
    glTexCoordPointer(2, GL_FLOAT, 0, data);
    glIndexPointer(GL_FLOAT, 0, data);
    glEdgeFlagPointer(0, data);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));

    const struct {
        const char* what;
        std::function<void()> call;
        GLenum error;
    } cases[] = {
        {"vertex size 1", [&] { glVertexPointer(1, GL_FLOAT, 0, other); }, GL_INVALID_VALUE},
        {"vertex size 5", [&] { glVertexPointer(5, GL_FLOAT, 0, other); }, GL_INVALID_VALUE},
        {"vertex byte", [&] { glVertexPointer(3, GL_BYTE, 0, other); }, GL_INVALID_ENUM},
        {"vertex ubyte", [&] { glVertexPointer(3, GL_UNSIGNED_BYTE, 0, other); }, GL_INVALID_ENUM},
        {"vertex stride", [&] { glVertexPointer(3, GL_FLOAT, -4, other); }, GL_INVALID_VALUE},
        {"color size 2", [&] { glColorPointer(2, GL_FLOAT, 0, other); }, GL_INVALID_VALUE},
        {"color size 5", [&] { glColorPointer(5, GL_FLOAT, 0, other); }, GL_INVALID_VALUE},
        {"color type", [&] { glColorPointer(4, GL_BITMAP, 0, other); }, GL_INVALID_ENUM},
        {"color stride", [&] { glColorPointer(4, GL_FLOAT, -1, other); }, GL_INVALID_VALUE},
        {"normal ubyte", [&] { glNormalPointer(GL_UNSIGNED_BYTE, 0, other); }, GL_INVALID_ENUM},
        {"normal stride", [&] { glNormalPointer(GL_FLOAT, -1, other); }, GL_INVALID_VALUE},
        {"texcoord size 0", [&] { glTexCoordPointer(0, GL_FLOAT, 0, other); }, GL_INVALID_VALUE},
        {"texcoord size 5", [&] { glTexCoordPointer(5, GL_FLOAT, 0, other); }, GL_INVALID_VALUE},
        {"texcoord byte", [&] { glTexCoordPointer(2, GL_BYTE, 0, other); }, GL_INVALID_ENUM},
        {"texcoord stride", [&] { glTexCoordPointer(2, GL_FLOAT, -1, other); }, GL_INVALID_VALUE},
        {"index byte", [&] { glIndexPointer(GL_BYTE, 0, other); }, GL_INVALID_ENUM},
        {"index stride", [&] { glIndexPointer(GL_FLOAT, -1, other); }, GL_INVALID_VALUE},
        {"edge flag stride", [&] { glEdgeFlagPointer(-1, other); }, GL_INVALID_VALUE},
        // Mesa checks the stride before the type and the type before the size.
        {"stride before type", [&] { glVertexPointer(3, GL_BYTE, -1, other); }, GL_INVALID_VALUE},
        {"type before size", [&] { glVertexPointer(1, GL_BYTE, 0, other); }, GL_INVALID_ENUM},
    };
    for (const auto& entry : cases) {
        entry.call();
        EXPECT_EQ(glGetError(), entry.error) << entry.what;
    }
    EXPECT_EQ(pointerOf(GL_VERTEX_ARRAY_POINTER), data);
    EXPECT_EQ(pointerOf(GL_COLOR_ARRAY_POINTER), data);
    EXPECT_EQ(pointerOf(GL_NORMAL_ARRAY_POINTER), data);
    EXPECT_EQ(pointerOf(GL_TEXTURE_COORD_ARRAY_POINTER), data);
    EXPECT_EQ(pointerOf(GL_INDEX_ARRAY_POINTER), data);
    EXPECT_EQ(pointerOf(GL_EDGE_FLAG_ARRAY_POINTER), data);
}

TEST_F(ArraysTest, EveryAcceptedTypeAndSizeIsAccepted) {
    static const double data[16] = {};
    for (GLenum type : {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE})
        for (GLint size = 2; size <= 4; ++size)
            glVertexPointer(size, type, 0, data);
    for (GLenum type : {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT,
                        GL_FLOAT, GL_DOUBLE})
        for (GLint size = 3; size <= 4; ++size)
            glColorPointer(size, type, 0, data);
    for (GLenum type : {GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE})
        glNormalPointer(type, 8, data);
    for (GLenum type : {GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE})
        for (GLint size = 1; size <= 4; ++size)
            glTexCoordPointer(size, type, 0, data);
    for (GLenum type : {GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE})
        glIndexPointer(type, 0, data);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(ArraysTest, GetPointervReturnsEachArraysPointer) {
    static const char data[64] = {};
    glVertexPointer(2, GL_FLOAT, 0, data + 1);
    glNormalPointer(GL_FLOAT, 0, data + 2);
    glColorPointer(3, GL_FLOAT, 0, data + 3);
    glIndexPointer(GL_INT, 0, data + 4);
    glTexCoordPointer(2, GL_FLOAT, 0, data + 5);
    glEdgeFlagPointer(0, data + 6);
    EXPECT_EQ(pointerOf(GL_VERTEX_ARRAY_POINTER), data + 1);
    EXPECT_EQ(pointerOf(GL_NORMAL_ARRAY_POINTER), data + 2);
    EXPECT_EQ(pointerOf(GL_COLOR_ARRAY_POINTER), data + 3);
    EXPECT_EQ(pointerOf(GL_INDEX_ARRAY_POINTER), data + 4);
    EXPECT_EQ(pointerOf(GL_TEXTURE_COORD_ARRAY_POINTER), data + 5);
    EXPECT_EQ(pointerOf(GL_EDGE_FLAG_ARRAY_POINTER), data + 6);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    void* untouched = nullptr;
    glGetPointerv(GL_VERTEX_ARRAY_SIZE, &untouched);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(untouched, nullptr);
}

// EXT_vertex_array: listed, and its names are the GL 1.1 commands (the pointers' count is ignored).
TEST_F(ArraysTest, ExtVertexArrayNamesAreTheSameCommands) {
    const auto* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    EXPECT_NE(std::strstr(extensions, "GL_EXT_vertex_array "), nullptr);
    static const char data[64] = {};
    glNormalPointerEXT(GL_FLOAT, 0, 4, data + 2);
    glIndexPointerEXT(GL_INT, 0, 4, data + 4);
    glTexCoordPointerEXT(2, GL_FLOAT, 0, 4, data + 5);
    glEdgeFlagPointerEXT(0, 4, reinterpret_cast<const GLboolean*>(data + 6));
    void* pointer = nullptr;
    glGetPointervEXT(GL_EDGE_FLAG_ARRAY_POINTER, &pointer);
    EXPECT_EQ(pointer, data + 6);
    EXPECT_EQ(pointerOf(GL_NORMAL_ARRAY_POINTER), data + 2);
    EXPECT_EQ(pointerOf(GL_INDEX_ARRAY_POINTER), data + 4);
    EXPECT_EQ(pointerOf(GL_TEXTURE_COORD_ARRAY_POINTER), data + 5);
    glVertexPointerEXT(5, GL_FLOAT, 0, 4, data); // errors as glVertexPointer's
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));

    const std::vector<uint8_t> immediate = renderImmediate();
    const std::vector<MeshVertex> vertices = unrolled(mesh_);
    const std::vector<float> positions = gatherPositions(vertices), colors = gatherColors(vertices);
    const auto count = static_cast<GLsizei>(vertices.size());
    const std::vector<uint8_t> drawn = render([&] {
        glVertexPointerEXT(3, GL_FLOAT, 0, count, positions.data());
        glColorPointerEXT(4, GL_FLOAT, 0, count, colors.data());
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glDrawArraysEXT(GL_TRIANGLES, 0, count);
    });
    EXPECT_EQ(differingBytes(drawn, immediate), 0);
    const std::vector<uint8_t> elements = render([&] {
        glBegin(GL_TRIANGLES);
        for (GLint i = 0; i < count; ++i)
            glArrayElementEXT(i);
        glEnd();
    });
    EXPECT_EQ(differingBytes(elements, immediate), 0);
    EXPECT_GT(coveredPixels(immediate), 300);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(ArraysTest, PointerStateIsNotCompiledIntoLists) {
    static const float first[4] = {}, second[4] = {};
    glVertexPointer(2, GL_FLOAT, 0, first);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glVertexPointer(2, GL_FLOAT, 0, second);
    glEnableClientState(GL_COLOR_ARRAY);
    glEndList();
    EXPECT_EQ(pointerOf(GL_VERTEX_ARRAY_POINTER), second);
    EXPECT_TRUE(glIsEnabled(GL_COLOR_ARRAY));
    glVertexPointer(2, GL_FLOAT, 0, first);
    glCallList(list);
    EXPECT_EQ(pointerOf(GL_VERTEX_ARRAY_POINTER), first);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(ArraysTest, ClientActiveTextureAcceptsOnlyTheOneUnit) {
    glClientActiveTexture(GL_TEXTURE0);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glClientActiveTexture(GL_TEXTURE1);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glClientActiveTexture(0);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glBegin(GL_POINTS);
    glClientActiveTexture(GL_TEXTURE0);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}

// ---------------------------------------------------------------- glInterleavedArrays (table 2.5)

// The table transcribed once more, independently of the implementation's.
struct InterleavedExpectation {
    GLenum format;
    int texCoordSize, colorSize;
    bool colorBytes, normal;
    int vertexSize, colorOffset, normalOffset, vertexOffset, stride;
};

constexpr InterleavedExpectation kFormats[] = {
    {GL_V2F, 0, 0, false, false, 2, 0, 0, 0, 8},
    {GL_V3F, 0, 0, false, false, 3, 0, 0, 0, 12},
    {GL_C4UB_V2F, 0, 4, true, false, 2, 0, 0, 4, 12},
    {GL_C4UB_V3F, 0, 4, true, false, 3, 0, 0, 4, 16},
    {GL_C3F_V3F, 0, 3, false, false, 3, 0, 0, 12, 24},
    {GL_N3F_V3F, 0, 0, false, true, 3, 0, 0, 12, 24},
    {GL_C4F_N3F_V3F, 0, 4, false, true, 3, 0, 16, 28, 40},
    {GL_T2F_V3F, 2, 0, false, false, 3, 0, 0, 8, 20},
    {GL_T4F_V4F, 4, 0, false, false, 4, 0, 0, 16, 32},
    {GL_T2F_C4UB_V3F, 2, 4, true, false, 3, 8, 0, 12, 24},
    {GL_T2F_C3F_V3F, 2, 3, false, false, 3, 8, 0, 20, 32},
    {GL_T2F_N3F_V3F, 2, 0, false, true, 3, 0, 8, 20, 32},
    {GL_T2F_C4F_N3F_V3F, 2, 4, false, true, 3, 8, 24, 36, 48},
    {GL_T4F_C4F_N3F_V4F, 4, 4, false, true, 4, 16, 32, 44, 60},
};

TEST_F(ArraysTest, InterleavedArraysSetsEnablesAndPointers) {
    static const char data[256] = {};
    static const char stale[16] = {};
    for (const InterleavedExpectation& format : kFormats) {
        glColorPointer(4, GL_FLOAT, 0, stale);
        glNormalPointer(GL_FLOAT, 0, stale);
        glTexCoordPointer(4, GL_FLOAT, 0, stale);
        for (GLenum array :
             {GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY})
            glEnableClientState(array);
        glDisableClientState(GL_VERTEX_ARRAY);
        glInterleavedArrays(format.format, 0, data);
        ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << format.format;
        EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY)) << format.format;
        EXPECT_FALSE(glIsEnabled(GL_EDGE_FLAG_ARRAY)) << format.format;
        EXPECT_FALSE(glIsEnabled(GL_INDEX_ARRAY)) << format.format;
        EXPECT_EQ(glIsEnabled(GL_COLOR_ARRAY), format.colorSize != 0) << format.format;
        EXPECT_EQ(glIsEnabled(GL_NORMAL_ARRAY), format.normal) << format.format;
        EXPECT_EQ(glIsEnabled(GL_TEXTURE_COORD_ARRAY), format.texCoordSize != 0) << format.format;
        EXPECT_EQ(pointerOf(GL_VERTEX_ARRAY_POINTER), data + format.vertexOffset) << format.format;
        // Disabled arrays keep their pointers.
        EXPECT_EQ(pointerOf(GL_COLOR_ARRAY_POINTER), format.colorSize ? data + format.colorOffset : stale);
        EXPECT_EQ(pointerOf(GL_NORMAL_ARRAY_POINTER), format.normal ? data + format.normalOffset : stale);
        EXPECT_EQ(pointerOf(GL_TEXTURE_COORD_ARRAY_POINTER), format.texCoordSize ? data : stale);
    }
}

// Found by tests/fuzz (UBSan): with a buffer object bound the pointer is an offset, often 0, and the
// arrays' offsets were made by pointer arithmetic on it (null plus an offset is undefined). They are
// addresses: offset 0 of a buffer gives GL_T2F_C4F_N3F_V3F's vertices at offset 36.
TEST_F(ArraysTest, InterleavedArraysFromOffsetZeroOfABufferObject) {
    GLuint buffer = 0;
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, 48, nullptr, GL_STATIC_DRAW);
    glInterleavedArrays(GL_T2F_C4F_N3F_V3F, 0, nullptr);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(pointerOf(GL_TEXTURE_COORD_ARRAY_POINTER), nullptr);
    EXPECT_EQ(pointerOf(GL_COLOR_ARRAY_POINTER), reinterpret_cast<void*>(8));
    EXPECT_EQ(pointerOf(GL_NORMAL_ARRAY_POINTER), reinterpret_cast<void*>(24));
    EXPECT_EQ(pointerOf(GL_VERTEX_ARRAY_POINTER), reinterpret_cast<void*>(36));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &buffer);
}

TEST_F(ArraysTest, InterleavedArraysErrors) {
    static const char data[64] = {};
    glVertexPointer(2, GL_FLOAT, 0, data + 1);
    glInterleavedArrays(GL_V3F, -1, data);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glInterleavedArrays(GL_RGBA, 0, data);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glInterleavedArrays(GL_RGBA, -1, data);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
    glBegin(GL_POINTS);
    glInterleavedArrays(GL_V3F, 0, data);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(pointerOf(GL_VERTEX_ARRAY_POINTER), data + 1);
    EXPECT_FALSE(glIsEnabled(GL_VERTEX_ARRAY));
}

// Packs `vertices` in `format`'s layout with the given stride (0: the format's own).
std::vector<uint8_t> packInterleaved(const InterleavedExpectation& format,
                                     const std::vector<MeshVertex>& vertices, int stride) {
    const int step = stride ? stride : format.stride;
    std::vector<uint8_t> bytes(step * vertices.size(), 0xCD);
    for (size_t i = 0; i < vertices.size(); ++i) {
        uint8_t* element = bytes.data() + i * step;
        const MeshVertex& vertex = vertices[i];
        std::memcpy(element, vertex.texCoord, format.texCoordSize * sizeof(float));
        if (format.colorBytes)
            std::memcpy(element + format.colorOffset, vertex.colorBytes, 4);
        else
            std::memcpy(element + format.colorOffset, vertex.color, format.colorSize * sizeof(float));
        if (format.normal) std::memcpy(element + format.normalOffset, vertex.normal, 3 * sizeof(float));
        std::memcpy(element + format.vertexOffset, vertex.position, format.vertexSize * sizeof(float));
    }
    return bytes;
}

// The same vertex in immediate mode, with the attributes `format` carries.
void emitLikeInterleaved(const InterleavedExpectation& format, const MeshVertex& vertex) {
    if (format.texCoordSize) glTexCoord4fv(vertex.texCoord);
    if (format.colorBytes)
        glColor4ubv(vertex.colorBytes);
    else if (format.colorSize == 3)
        glColor3fv(vertex.color);
    else if (format.colorSize == 4)
        glColor4fv(vertex.color);
    if (format.normal) glNormal3fv(vertex.normal);
    if (format.vertexSize == 2)
        glVertex2fv(vertex.position);
    else if (format.vertexSize == 3)
        glVertex3fv(vertex.position);
    else
        glVertex4fv(vertex.position);
}

TEST_F(ArraysTest, EveryInterleavedFormatDrawsLikeImmediateMode) {
    const std::vector<MeshVertex> vertices = unrolled(mesh_);
    for (const InterleavedExpectation& format : kFormats) {
        for (int stride : {0, format.stride + 4}) {
            const std::vector<uint8_t> immediate = render([&] {
                glBegin(GL_TRIANGLES);
                for (const MeshVertex& vertex : vertices)
                    emitLikeInterleaved(format, vertex);
                glEnd();
            });
            ASSERT_GT(coveredPixels(immediate), 300);
            const std::vector<uint8_t> packed = packInterleaved(format, vertices, stride);
            const std::vector<uint8_t> drawn = render([&] {
                glInterleavedArrays(format.format, stride, packed.data());
                glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
            });
            EXPECT_EQ(differingBytes(immediate, drawn), 0)
                << "format " << format.format << " stride " << stride;
            for (GLenum array : {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY})
                glDisableClientState(array);
        }
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// ---------------------------------------------------------------- draw errors

// Not GL_POLYGON + 1: Mesa accepts the adjacency modes 0xA-0xD that follow it, from geometry shaders.
constexpr GLenum kInvalidMode = 0x10;

TEST_F(ArraysTest, DrawErrors) {
    static const float positions[6] = {0, 0, 1, 0, 0, 1};
    static const GLubyte indices[3] = {0, 1, 2};
    glVertexPointer(2, GL_FLOAT, 0, positions);
    glEnableClientState(GL_VERTEX_ARRAY);
    const GLint firsts[2] = {0, 0};
    const GLsizei counts[2] = {3, -1};
    const GLvoid* indexLists[2] = {indices, indices};
    const struct {
        const char* what;
        std::function<void()> call;
        GLenum error;
    } cases[] = {
        {"arrays mode", [] { glDrawArrays(kInvalidMode, 0, 3); }, GL_INVALID_ENUM},
        {"arrays count", [] { glDrawArrays(GL_TRIANGLES, 0, -1); }, GL_INVALID_VALUE},
        {"elements mode", [] { glDrawElements(kInvalidMode, 3, GL_UNSIGNED_BYTE, indices); },
         GL_INVALID_ENUM},
        {"elements count", [] { glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_BYTE, indices); },
         GL_INVALID_VALUE},
        {"elements type", [] { glDrawElements(GL_TRIANGLES, 3, GL_BYTE, indices); }, GL_INVALID_ENUM},
        {"elements float type", [] { glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, indices); }, GL_INVALID_ENUM},
        {"range end < start", [] { glDrawRangeElements(GL_TRIANGLES, 2, 1, 3, GL_UNSIGNED_BYTE, indices); },
         GL_INVALID_VALUE},
        {"range count", [] { glDrawRangeElements(GL_TRIANGLES, 0, 2, -1, GL_UNSIGNED_BYTE, indices); },
         GL_INVALID_VALUE},
        {"range type", [] { glDrawRangeElements(GL_TRIANGLES, 0, 2, 3, GL_SHORT, indices); },
         GL_INVALID_ENUM},
        {"range mode", [] { glDrawRangeElements(kInvalidMode, 0, 2, 3, GL_UNSIGNED_BYTE, indices); },
         GL_INVALID_ENUM},
        {"multi arrays primcount", [&] { glMultiDrawArrays(GL_TRIANGLES, firsts, counts, -1); },
         GL_INVALID_VALUE},
        {"multi arrays count", [&] { glMultiDrawArrays(GL_TRIANGLES, firsts, counts, 2); }, GL_INVALID_VALUE},
        {"multi arrays mode", [&] { glMultiDrawArrays(kInvalidMode, firsts, counts, 1); }, GL_INVALID_ENUM},
        {"multi elements count",
         [&] { glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_BYTE, indexLists, 2); },
         GL_INVALID_VALUE},
        {"multi elements type", [&] { glMultiDrawElements(GL_TRIANGLES, counts, GL_FLOAT, indexLists, 1); },
         GL_INVALID_ENUM},
        {"arrays inside begin",
         [] {
             glBegin(GL_TRIANGLES);
             glDrawArrays(GL_TRIANGLES, 0, 3);
             glEnd();
         },
         GL_INVALID_OPERATION},
        {"elements inside begin",
         [] {
             glBegin(GL_TRIANGLES);
             glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, indices);
             glEnd();
         },
         GL_INVALID_OPERATION},
        {"range inside begin",
         [] {
             glBegin(GL_TRIANGLES);
             glDrawRangeElements(GL_TRIANGLES, 0, 2, 3, GL_UNSIGNED_BYTE, indices);
             glEnd();
         },
         GL_INVALID_OPERATION},
        {"pointer inside begin",
         [] {
             glBegin(GL_TRIANGLES);
             glVertexPointer(2, GL_FLOAT, 0, positions);
             glEnd();
         },
         GL_INVALID_OPERATION},
        {"array element inside begin is legal",
         [] {
             glBegin(GL_TRIANGLES);
             glArrayElement(0);
             glEnd();
         },
         GL_NO_ERROR},
    };
    for (const auto& entry : cases) {
        entry.call();
        EXPECT_EQ(glGetError(), entry.error) << entry.what;
    }
}

TEST_F(ArraysTest, ErrorsOfCompiledDrawsAreRaisedWhenTheListRuns) {
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawArrays(kInvalidMode, 0, 3);
    glEndList();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glCallList(list);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(ArraysTest, NullPointersAndHugeCountsDoNotCrash) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, nullptr);
    glColorPointer(4, GL_FLOAT, 0, nullptr);
    const std::vector<uint8_t> before = render([] {});
    render([] {
        glDrawArrays(GL_TRIANGLES, 0, 0);
        glDrawElements(GL_TRIANGLES, 0, GL_UNSIGNED_INT, nullptr);
        glDrawRangeElements(GL_TRIANGLES, 0, 0, 0, GL_UNSIGNED_SHORT, nullptr);
        glMultiDrawArrays(GL_TRIANGLES, nullptr, nullptr, 0);
        glMultiDrawElements(GL_TRIANGLES, nullptr, GL_UNSIGNED_BYTE, nullptr, 0);
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
        // Without the vertex array nothing is read, however many vertices are asked for.
        glDrawArrays(GL_TRIANGLES, 0, INT_MAX);
        glArrayElement(INT_MAX);
    });
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(differingBytes(before, pixels_), 0);
}

// ---------------------------------------------------------------- every path draws the same image

TEST_F(ArraysTest, EveryDrawPathMatchesImmediateMode) {
    const std::vector<uint8_t> immediate = renderImmediate();
    ASSERT_GT(coveredPixels(immediate), 300);

    const std::vector<MeshVertex> vertices = unrolled(mesh_);
    const std::vector<float> unrolledPositions = gatherPositions(vertices);
    const std::vector<float> unrolledColors = gatherColors(vertices);
    const GLsizei triangleIndexCount = static_cast<GLsizei>(mesh_.triangles.size());
    const std::vector<uint8_t> byteIndices(mesh_.triangles.begin(), mesh_.triangles.end());
    const std::vector<uint16_t> shortIndices(mesh_.triangles.begin(), mesh_.triangles.end());

    const struct {
        const char* what;
        std::function<void()> draw;
    } paths[] = {
        {"glDrawArrays",
         [&] {
             useSeparateArrays(unrolledPositions.data(), unrolledColors.data());
             glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
         }},
        {"glDrawElements ubyte",
         [&] {
             useSeparateArrays(mesh_.positions.data(), mesh_.colors.data());
             glDrawElements(GL_TRIANGLES, triangleIndexCount, GL_UNSIGNED_BYTE, byteIndices.data());
         }},
        {"glDrawElements ushort",
         [&] {
             useSeparateArrays(mesh_.positions.data(), mesh_.colors.data());
             glDrawElements(GL_TRIANGLES, triangleIndexCount, GL_UNSIGNED_SHORT, shortIndices.data());
         }},
        {"glDrawElements uint",
         [&] {
             useSeparateArrays(mesh_.positions.data(), mesh_.colors.data());
             glDrawElements(GL_TRIANGLES, triangleIndexCount, GL_UNSIGNED_INT, mesh_.triangles.data());
         }},
        {"glDrawRangeElements",
         [&] {
             useSeparateArrays(mesh_.positions.data(), mesh_.colors.data());
             glDrawRangeElements(GL_TRIANGLES, 0, kVertexCount - 1, triangleIndexCount, GL_UNSIGNED_INT,
                                 mesh_.triangles.data());
         }},
        {"glMultiDrawArrays",
         [&] {
             // Whole triangles per draw, so splitting them does not change what is drawn.
             useSeparateArrays(unrolledPositions.data(), unrolledColors.data());
             const GLint firsts[3] = {0, 30, 96};
             const GLsizei counts[3] = {30, 66, static_cast<GLsizei>(vertices.size()) - 96};
             glMultiDrawArrays(GL_TRIANGLES, firsts, counts, 3);
         }},
        {"glMultiDrawElements",
         [&] {
             useSeparateArrays(mesh_.positions.data(), mesh_.colors.data());
             const GLsizei counts[2] = {60, triangleIndexCount - 60};
             const GLvoid* lists[2] = {mesh_.triangles.data(), mesh_.triangles.data() + 60};
             glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_INT, lists, 2);
         }},
        {"glArrayElement",
         [&] {
             useSeparateArrays(mesh_.positions.data(), mesh_.colors.data());
             glBegin(GL_TRIANGLES);
             for (uint32_t index : mesh_.triangles)
                 glArrayElement(static_cast<GLint>(index));
             glEnd();
         }},
    };
    for (const auto& path : paths) {
        const std::vector<uint8_t> image = render(path.draw);
        EXPECT_EQ(differingBytes(immediate, image), 0) << path.what;
        glDisableClientState(GL_VERTEX_ARRAY);
        glDisableClientState(GL_COLOR_ARRAY);
    }
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(ArraysTest, StridedAndIntegerArraysMatchTheirImmediateForms) {
    // Positions as doubles inside a padded struct; colours as unsigned bytes and as shorts.
    struct Padded {
        double position[3];
        double padding;
    };
    std::vector<Padded> padded;
    std::vector<uint8_t> byteColors;
    std::vector<int16_t> shortColors;
    for (const MeshVertex& vertex : mesh_.vertices) {
        padded.push_back({{vertex.position[0], vertex.position[1], vertex.position[2]}, 99.0});
        byteColors.insert(byteColors.end(), vertex.colorBytes, vertex.colorBytes + 3);
        for (int i = 0; i < 3; ++i)
            shortColors.push_back(static_cast<int16_t>(vertex.colorBytes[i] * 128));
    }
    const std::vector<uint8_t> fromBytes = render([&] {
        glBegin(GL_TRIANGLES);
        for (uint32_t index : mesh_.triangles) {
            glColor3ubv(&byteColors[index * 3]);
            glVertex3dv(padded[index].position);
        }
        glEnd();
    });
    ASSERT_GT(coveredPixels(fromBytes), 300);
    const std::vector<uint8_t> byteArrays = render([&] {
        glVertexPointer(3, GL_DOUBLE, sizeof(Padded), padded.data());
        glColorPointer(3, GL_UNSIGNED_BYTE, 0, byteColors.data());
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh_.triangles.size()), GL_UNSIGNED_INT,
                       mesh_.triangles.data());
    });
    EXPECT_EQ(differingBytes(fromBytes, byteArrays), 0);

    const std::vector<uint8_t> fromShorts = render([&] {
        glBegin(GL_TRIANGLES);
        for (uint32_t index : mesh_.triangles) {
            glColor3sv(&shortColors[index * 3]);
            glVertex3dv(padded[index].position);
        }
        glEnd();
    });
    const std::vector<uint8_t> shortArrays = render([&] {
        glColorPointer(3, GL_SHORT, 0, shortColors.data());
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh_.triangles.size()), GL_UNSIGNED_INT,
                       mesh_.triangles.data());
    });
    EXPECT_EQ(differingBytes(fromShorts, shortArrays), 0);
}

TEST_F(ArraysTest, CompiledDrawsKeepTheArrayDataOfCompileTime) {
    const std::vector<uint8_t> immediate = renderImmediate();
    ASSERT_GT(coveredPixels(immediate), 300);
    std::vector<float> positions = mesh_.positions;
    std::vector<float> colors = mesh_.colors;
    std::vector<uint32_t> indices = mesh_.triangles;

    const GLuint lists = glGenLists(2);
    std::vector<uint8_t> compiledAndExecuted = render([&] {
        useSeparateArrays(positions.data(), colors.data());
        glNewList(lists, GL_COMPILE_AND_EXECUTE);
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, indices.data());
        glEndList();
    });
    EXPECT_EQ(differingBytes(immediate, compiledAndExecuted), 0);

    const std::vector<MeshVertex> vertices = unrolled(mesh_);
    std::vector<float> unrolledPositions = gatherPositions(vertices);
    std::vector<float> unrolledColors = gatherColors(vertices);
    useSeparateArrays(unrolledPositions.data(), unrolledColors.data());
    glNewList(lists + 1, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
    glEndList();
    glFinish();

    // Scribble over every array and disable them: the lists must not notice.
    for (auto* data : {&positions, &colors, &unrolledPositions, &unrolledColors})
        std::fill(data->begin(), data->end(), 0.25f);
    std::fill(indices.begin(), indices.end(), 0u);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);

    EXPECT_EQ(differingBytes(immediate, render([&] { glCallList(lists); })), 0) << "glDrawElements list";
    EXPECT_EQ(differingBytes(immediate, render([&] { glCallList(lists + 1); })), 0) << "glDrawArrays list";
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(ArraysTest, CompiledArrayElementsReplayTheirValues) {
    const std::vector<uint8_t> immediate = renderImmediate();
    std::vector<float> positions = mesh_.positions;
    std::vector<float> colors = mesh_.colors;
    const GLuint list = glGenLists(1);
    useSeparateArrays(positions.data(), colors.data());
    glNewList(list, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    for (uint32_t index : mesh_.triangles)
        glArrayElement(static_cast<GLint>(index));
    glEnd();
    glEndList();
    std::fill(positions.begin(), positions.end(), 0.0f);
    EXPECT_EQ(differingBytes(immediate, render([&] { glCallList(list); })), 0);
}

// Colour from a disabled array at compile time: the colour current when the list runs.
TEST_F(ArraysTest, CompiledDrawsTakeCurrentValuesForDisabledArrays) {
    static const float triangle[6] = {-1, -1, 1, -1, -1, 1};
    glVertexPointer(2, GL_FLOAT, 0, triangle);
    glEnableClientState(GL_VERTEX_ARRAY);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEndList();
    glDisableClientState(GL_VERTEX_ARRAY);
    for (const auto& color : {std::array<float, 3>{1, 0, 0}, std::array<float, 3>{0, 1, 0}}) {
        glClear(GL_COLOR_BUFFER_BIT);
        glColor3fv(color.data());
        glCallList(list);
        glFinish();
        EXPECT_EQ(pixelAt(2, 2)[0], color[0] * 255);
        EXPECT_EQ(pixelAt(2, 2)[1], color[1] * 255);
    }
}

// Mesa leaves the current colour alone after glDrawArrays; glArrayElement sets it (it is glColor).
TEST_F(ArraysTest, DrawsLeaveCurrentValuesAndArrayElementSetsThem) {
    static const float triangle[6] = {-1, -1, 0, -1, -1, 0};
    static const float colors[9] = {1, 0, 0, 1, 0, 0, 0, 1, 0};
    glVertexPointer(2, GL_FLOAT, 0, triangle);
    glColorPointer(3, GL_FLOAT, 0, colors);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glColor3f(0, 0, 1);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    auto drawCornerQuad = [] { glRectf(0.5f, 0.5f, 1.0f, 1.0f); };
    drawCornerQuad();
    glFinish();
    const uint8_t* corner = pixelAt(kWidth - 2, kHeight - 2);
    EXPECT_EQ(corner[0], 0);
    EXPECT_EQ(corner[2], 255);

    glDisableClientState(GL_VERTEX_ARRAY);
    glArrayElement(2);
    drawCornerQuad();
    glFinish();
    corner = pixelAt(kWidth - 2, kHeight - 2);
    EXPECT_EQ(corner[1], 255);
    EXPECT_EQ(corner[2], 0);
}

TEST_F(ArraysTest, NothingIsDrawnWithoutTheVertexArray) {
    static const float colors[12] = {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1};
    const std::vector<uint8_t> empty = render([] {});
    const std::vector<uint8_t> image = render([&] {
        glColorPointer(4, GL_FLOAT, 0, colors);
        glEnableClientState(GL_COLOR_ARRAY);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        static const GLubyte indices[3] = {0, 1, 2};
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, indices);
    });
    EXPECT_EQ(differingBytes(empty, image), 0);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

} // namespace
