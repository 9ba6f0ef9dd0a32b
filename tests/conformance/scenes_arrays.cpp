// One mesh drawn through every vertex path: immediate mode, glArrayElement, glDrawArrays,
// glDrawElements with each index type, glInterleavedArrays, a display list and buffer objects. All
// must give the same image (a CTest test compares them byte for byte), and each is also compared with
// Mesa.
#include "scene_helpers.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace conformance {

namespace {

// A warped grid: 12 x 10 = 120 vertices, few enough for GL_UNSIGNED_BYTE indices.
constexpr int kColumns = 12, kRows = 10, kVertexCount = kColumns * kRows;

struct Mesh {
    std::vector<float> colours;     // RGB per vertex
    std::vector<float> positions;   // XYZ per vertex
    std::vector<float> interleaved; // C3F_V3F: colour then position, per vertex
    std::vector<std::uint32_t> triangleIndices;
};

Mesh buildMesh() {
    Mesh mesh;
    for (int row = 0; row < kRows; ++row) {
        for (int column = 0; column < kColumns; ++column) {
            const float u = column / float(kColumns - 1), v = row / float(kRows - 1);
            const float x = -0.9f + 1.8f * u + 0.04f * std::sin(v * 7.0f);
            const float y = -0.85f + 1.7f * v + 0.05f * std::cos(u * 5.0f);
            const float z = 0.6f * std::sin(u * 3.0f + v * 2.0f);
            const float colour[3] = {u, v, 0.5f + 0.5f * std::sin(u * 9.0f + v * 4.0f)};
            mesh.colours.insert(mesh.colours.end(), colour, colour + 3);
            mesh.positions.insert(mesh.positions.end(), {x, y, z});
            mesh.interleaved.insert(mesh.interleaved.end(), colour, colour + 3);
            mesh.interleaved.insert(mesh.interleaved.end(), {x, y, z});
        }
    }
    for (int row = 0; row + 1 < kRows; ++row) {
        for (int column = 0; column + 1 < kColumns; ++column) {
            const std::uint32_t corner = row * kColumns + column;
            mesh.triangleIndices.insert(mesh.triangleIndices.end(),
                                        {corner, corner + 1, corner + kColumns + 1, corner,
                                         corner + kColumns + 1, corner + kColumns});
        }
    }
    return mesh;
}

const Mesh& mesh() {
    static const Mesh built = buildMesh();
    return built;
}

// Shared view: perspective, depth test on, so the depth values of each path must match too.
void setUpView(const Canvas& canvas) {
    clearAll(0, 0, 0);
    glViewport(0, 0, canvas.width, canvas.height);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.6, 0.6, 1.5, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -2.6f);
    glRotatef(-30, 1, 0.3f, 0);
}

void emitImmediate() {
    const Mesh& m = mesh();
    glBegin(GL_TRIANGLES);
    for (std::uint32_t index : m.triangleIndices) {
        glColor3fv(&m.colours[index * 3]);
        glVertex3fv(&m.positions[index * 3]);
    }
    glEnd();
}

void enableSeparateArrays() {
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    glColorPointer(3, GL_FLOAT, 0, mesh().colours.data());
    glVertexPointer(3, GL_FLOAT, 0, mesh().positions.data());
}

void meshImmediate(const Canvas& canvas) {
    setUpView(canvas);
    emitImmediate();
}

void meshArrayElement(const Canvas& canvas) {
    setUpView(canvas);
    enableSeparateArrays();
    glBegin(GL_TRIANGLES);
    for (std::uint32_t index : mesh().triangleIndices)
        glArrayElement(GLint(index));
    glEnd();
}

// glDrawArrays needs the vertices in draw order, so the arrays are expanded through the indices.
void meshDrawArrays(const Canvas& canvas) {
    setUpView(canvas);
    std::vector<float> colours, positions;
    for (std::uint32_t index : mesh().triangleIndices) {
        colours.insert(colours.end(), &mesh().colours[index * 3], &mesh().colours[index * 3 + 3]);
        positions.insert(positions.end(), &mesh().positions[index * 3], &mesh().positions[index * 3 + 3]);
    }
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    glColorPointer(3, GL_FLOAT, 0, colours.data());
    glVertexPointer(3, GL_FLOAT, 0, positions.data());
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(positions.size() / 3));
}

template <typename Index, GLenum IndexType> void meshElements(const Canvas& canvas) {
    setUpView(canvas);
    enableSeparateArrays();
    const std::vector<Index> indices(mesh().triangleIndices.begin(), mesh().triangleIndices.end());
    glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), IndexType, indices.data());
}

void meshInterleaved(const Canvas& canvas) {
    setUpView(canvas);
    glInterleavedArrays(GL_C3F_V3F, 0, mesh().interleaved.data());
    glDrawElements(GL_TRIANGLES, GLsizei(mesh().triangleIndices.size()), GL_UNSIGNED_INT,
                   mesh().triangleIndices.data());
}

// The list is compiled before the view is set up, so it holds only the mesh, not the state.
void meshDisplayList(const Canvas& canvas) {
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    emitImmediate();
    glEndList();
    setUpView(canvas);
    glCallList(list);
    glDeleteLists(list, 1);
}

// A buffer object bound to `target` holding `bytes` bytes of `data`; deleted by the caller.
GLuint makeBuffer(GLenum target, const void* data, std::size_t bytes) {
    GLuint name = 0;
    glGenBuffers(1, &name);
    glBindBuffer(target, name);
    glBufferData(target, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
    return name;
}

// Separate arrays at offsets into one buffer object, GL_UNSIGNED_SHORT indices from another.
void meshBufferElements(const Canvas& canvas) {
    setUpView(canvas);
    const Mesh& m = mesh();
    const std::size_t colourBytes = m.colours.size() * sizeof(float);
    const std::size_t positionBytes = m.positions.size() * sizeof(float);
    const GLuint vertices = makeBuffer(GL_ARRAY_BUFFER, nullptr, colourBytes + positionBytes);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(colourBytes), m.colours.data());
    glBufferSubData(GL_ARRAY_BUFFER, GLintptr(colourBytes), GLsizeiptr(positionBytes), m.positions.data());
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    glColorPointer(3, GL_FLOAT, 0, nullptr);
    glVertexPointer(3, GL_FLOAT, 0, reinterpret_cast<const void*>(colourBytes));
    glBindBuffer(GL_ARRAY_BUFFER, 0); // the arrays keep the buffer they were given with
    const std::vector<std::uint16_t> indices(m.triangleIndices.begin(), m.triangleIndices.end());
    const GLuint elements =
        makeBuffer(GL_ELEMENT_ARRAY_BUFFER, indices.data(), indices.size() * sizeof(std::uint16_t));
    glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_SHORT, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &vertices);
    glDeleteBuffers(1, &elements);
}

// glInterleavedArrays at an offset into a buffer filled through glMapBuffer; GL_UNSIGNED_INT indices
// after a leading pad in the element buffer.
void meshBufferInterleaved(const Canvas& canvas) {
    setUpView(canvas);
    const Mesh& m = mesh();
    constexpr std::size_t kPad = 16;
    const std::size_t interleavedBytes = m.interleaved.size() * sizeof(float);
    const GLuint vertices = makeBuffer(GL_ARRAY_BUFFER, nullptr, kPad + interleavedBytes);
    auto* mapped = static_cast<unsigned char*>(glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY));
    if (mapped) std::memcpy(mapped + kPad, m.interleaved.data(), interleavedBytes);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glInterleavedArrays(GL_C3F_V3F, 0, reinterpret_cast<const void*>(kPad));
    const std::size_t indexBytes = m.triangleIndices.size() * sizeof(std::uint32_t);
    const GLuint elements = makeBuffer(GL_ELEMENT_ARRAY_BUFFER, nullptr, kPad + indexBytes);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, kPad, GLsizeiptr(indexBytes), m.triangleIndices.data());
    glDrawElements(GL_TRIANGLES, GLsizei(m.triangleIndices.size()), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(kPad));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &vertices);
    glDeleteBuffers(1, &elements);
}

constexpr Scene kScenes[] = {
    {"mesh_immediate", meshImmediate},
    {"mesh_array_element", meshArrayElement},
    {"mesh_draw_arrays", meshDrawArrays},
    {"mesh_elements_ubyte", meshElements<std::uint8_t, GL_UNSIGNED_BYTE>},
    {"mesh_elements_ushort", meshElements<std::uint16_t, GL_UNSIGNED_SHORT>},
    {"mesh_elements_uint", meshElements<std::uint32_t, GL_UNSIGNED_INT>},
    {"mesh_interleaved", meshInterleaved},
    {"mesh_display_list", meshDisplayList},
    {"mesh_buffer_elements", meshBufferElements},
    {"mesh_buffer_interleaved", meshBufferInterleaved},
};

} // namespace

std::span<const Scene> arrayScenes() {
    return kScenes;
}

} // namespace conformance
