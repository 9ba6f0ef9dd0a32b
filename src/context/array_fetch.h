#pragma once
// Reading vertices out of the client vertex arrays (GL 1.5 section 2.8). An ArrayFetcher is built once
// per draw from the array state: each enabled array becomes an AttributeSource that converts one
// element to float (integer colours and normals normalised per table 2.9). Elements are then read
// either into a VertexBatch (glDrawArrays, glDrawElements) or as the attribute values glArrayElement
// hands to glColor, glNormal, ... (an ArrayElementValues).

#include "context/client_arrays.h"
#include "context/state.h"
#include "geometry/vertex_batch.h"
#include "math/vec.h"

#include <GL/gl.h>

#include <cstddef>
#include <optional>

namespace swgl::context {

// Bytes of one component of `type`, or 0 for a type no array accepts.
size_t componentBytes(GLenum type);

// Converts the `size` components at `element` to float; missing components come from `fill`.
using ComponentReader = Vec4 (*)(const unsigned char* element, int size, Vec4 fill);
// The same for `count` elements `stride` bytes apart, into out[0 .. count - 1]: one indirect call per
// run of elements rather than per element.
using ComponentRangeReader = void (*)(const unsigned char* first, size_t stride, int size, Vec4 fill,
                                      size_t count, Vec4* out);

// One enabled array, ready to read: a null `read` means the array is disabled (or has no pointer).
struct AttributeSource {
    const unsigned char* base = nullptr;
    size_t stride = 0; // in bytes, packed stride already substituted for 0
    int size = 0;
    Vec4 fill;
    ComponentReader read = nullptr;
    ComponentRangeReader readRange = nullptr;

    explicit operator bool() const { return read != nullptr; }
    Vec4 at(size_t index) const { return read(base + index * stride, size, fill); }
    void range(size_t first, size_t count, Vec4* out) const {
        readRange(base + first * stride, stride, size, fill, count, out);
    }
};

// The attributes one glArrayElement specifies: only those whose array is enabled.
struct ArrayElementValues {
    std::optional<Vec4> color;
    std::optional<Vec4> secondaryColor;
    std::optional<float> fogCoord;
    std::optional<Vec3> normal;
    std::optional<Vec4> texCoord;
    std::optional<bool> edgeFlag;
    std::optional<Vec4> position;
};

// Which attributes of a batch came from arrays; the others take the current values when drawn.
struct ArraySourcedAttributes {
    bool color = false, secondaryColor = false, fogCoord = false, normal = false, texCoord = false,
         edgeFlag = false;
};

class ArrayFetcher {
  public:
    explicit ArrayFetcher(const ClientArrayState& arrays);

    // GL 1.5 section 2.8: without the vertex array enabled, array draws specify no vertices.
    bool hasVertices() const { return static_cast<bool>(position_); }
    ArraySourcedAttributes sourced() const;

    ArrayElementValues element(size_t index) const;
    // Appends element `index` as a vertex; attributes without an enabled array come from `current`.
    void appendVertex(size_t index, const CurrentState& current, geometry::VertexBatch& batch) const;
    // Appends elements first .. first + count - 1, as appendVertex would one by one.
    void appendRange(size_t first, size_t count, const CurrentState& current,
                     geometry::VertexBatch& batch) const;

  private:
    AttributeSource position_, color_, secondaryColor_, fogCoord_, normal_, texCoord_, edgeFlag_;
};

// glDrawArrays' vertices: elements first .. first + count - 1.
void fetchRange(const ArrayFetcher& fetcher, const CurrentState& current, size_t first, size_t count,
                geometry::VertexBatch& batch);

// glDrawElements' vertices, in index order. `indexType` must be GL_UNSIGNED_BYTE, _SHORT or _INT.
void fetchIndexed(const ArrayFetcher& fetcher, const CurrentState& current, GLenum indexType,
                  const void* indices, size_t count, geometry::VertexBatch& batch);

} // namespace swgl::context
