#include "geometry/primitive_stream.h"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace swgl::geometry {

namespace {

// What a primitive type continues from after its complete primitives are drawn (GL 1.5 section 2.6.1).
struct CarryRule {
    bool keepsFirstVertex; // fans, polygons and loops come back to their first vertex
    int lastVertices;      // the last vertices the next primitive is built on
    int period;            // vertices per further primitive: an incomplete one's are kept as well
};

// Indexed by PrimitiveType (GL_POINTS .. GL_POLYGON).
constexpr CarryRule kCarryRules[] = {
    {false, 0, 1}, // points: nothing
    {false, 0, 2}, // lines: an odd vertex
    {true, 1, 1},  // line loop: the first vertex (for the closing line at glEnd) and the last
    {false, 1, 1}, // line strip: the last vertex
    {false, 0, 3}, // triangles: the 0-2 vertices of an incomplete triangle
    {false, 2, 1}, // triangle strip: the last two (the parity goes on in the piece)
    {true, 1, 1},  // triangle fan: the centre and the last
    {false, 0, 4}, // quads: the 0-3 vertices of an incomplete quad
    {false, 2, 2}, // quad strip: the last pair, and an unpaired vertex after it
    {true, 1, 1},  // polygon: the first vertex (the provoking one) and the last
};
static_assert(std::size(kCarryRules) == size_t(PrimitiveType::Polygon) + 1);

// Moves values[from[k]] to values[k] for k < count (from[] ascending, from[k] >= k), then drops the rest.
template <class T> void keepOnly(std::vector<T>& values, const int* from, int count) {
    for (int k = 0; k < count; ++k)
        values[k] = values[from[k]];
    values.resize(count);
}

// The materials in effect at vertex `vertex` (changes sorted by firstVertex, the first at vertex 0).
const MaterialChange& materialAt(const std::vector<MaterialChange>& changes, int vertex) {
    const auto after =
        std::upper_bound(changes.begin(), changes.end(), vertex,
                         [](int v, const MaterialChange& change) { return v < change.firstVertex; });
    return *(after - 1);
}

// The kept vertices' materials, one change each, then those in effect for the vertex to come (changes
// made after the last vertex of the piece included).
void keepMaterials(std::vector<MaterialChange>& changes, const int* from, int count, int vertexCount) {
    if (changes.empty()) return;
    std::vector<MaterialChange> kept;
    kept.reserve(count + 1);
    for (int k = 0; k < count; ++k) {
        kept.push_back(materialAt(changes, from[k]));
        kept.back().firstVertex = k;
    }
    kept.push_back(materialAt(changes, vertexCount));
    kept.back().firstVertex = count;
    changes = std::move(kept);
}

} // namespace

int carriedVertices(PrimitiveType type, int count, int carried[3]) {
    const CarryRule& rule = kCarryRules[static_cast<int>(type)];
    const int first = rule.keepsFirstVertex && count > 0 ? 1 : 0;
    const int rest = std::max(0, count - first - rule.lastVertices);
    const int tail = std::min(count - first, rule.lastVertices + rest % rule.period);
    int kept = 0;
    if (first) carried[kept++] = 0;
    for (int i = count - tail; i < count; ++i)
        carried[kept++] = i;
    return kept;
}

void startNextPiece(PrimitiveType type, VertexBatch& batch, PrimitivePiece& piece) {
    const int count = batch.size();
    int from[3];
    const int kept = carriedVertices(type, count, from);
    keepOnly(batch.objectPos, from, kept);
    keepOnly(batch.color, from, kept);
    keepOnly(batch.secondaryColor, from, kept);
    keepOnly(batch.fogCoord, from, kept);
    keepOnly(batch.normal, from, kept);
    keepOnly(batch.texCoord, from, kept);
    keepOnly(batch.edgeFlag, from, kept);
    keepMaterials(batch.materialChanges, from, kept, count);
    // This piece drew count - 2 triangles of the strip; the next one's first comes after them.
    if (type == PrimitiveType::TriangleStrip && count > 2) piece.oddFirstTriangle ^= ((count - 2) & 1) != 0;
    piece.first = false;
}

} // namespace swgl::geometry
