#include "context/array_fetch.h"

#include "context/attribute_conversion.h"

#include <algorithm>
#include <cstring>

namespace swgl::context {

namespace {

// memcpy, not a cast: a user stride need not keep the components aligned.
template <class T, bool Normalize> Vec4 readComponents(const unsigned char* element, int size, Vec4 fill) {
    float values[4] = {fill.x, fill.y, fill.z, fill.w};
    for (int i = 0; i < size; ++i) {
        T component;
        std::memcpy(&component, element + i * sizeof(T), sizeof(T));
        values[i] = Normalize ? normalized(component) : asFloat(component);
    }
    return {values[0], values[1], values[2], values[3]};
}

template <class T, bool Normalize, int Size>
void readFixedSizeRange(const unsigned char* first, size_t stride, Vec4 fill, size_t count, Vec4* out) {
    for (size_t i = 0; i < count; ++i)
        out[i] = readComponents<T, Normalize>(first + i * stride, Size, fill);
}

// The component count as a constant, so that each element's reads unroll into plain loads (a loop over
// a run-time size cost a lit frame 2 % of its vertex stage).
template <class T, bool Normalize>
void readComponentRange(const unsigned char* first, size_t stride, int size, Vec4 fill, size_t count,
                        Vec4* out) {
    switch (size) {
    case 1:
        return readFixedSizeRange<T, Normalize, 1>(first, stride, fill, count, out);
    case 2:
        return readFixedSizeRange<T, Normalize, 2>(first, stride, fill, count, out);
    case 3:
        return readFixedSizeRange<T, Normalize, 3>(first, stride, fill, count, out);
    default:
        return readFixedSizeRange<T, Normalize, 4>(first, stride, fill, count, out);
    }
}

// Edge flags are GLbooleans: any non-zero byte is true (GL 1.5 section 2.6.2).
Vec4 readEdgeFlag(const unsigned char* element, int, Vec4) {
    return {*element != 0 ? 1.0f : 0.0f, 0, 0, 1};
}

void readEdgeFlagRange(const unsigned char* first, size_t stride, int size, Vec4 fill, size_t count,
                       Vec4* out) {
    for (size_t i = 0; i < count; ++i)
        out[i] = readEdgeFlag(first + i * stride, size, fill);
}

struct ComponentType {
    GLenum type;
    size_t bytes;
    ComponentReader asIs;
    ComponentReader normalizing; // table 2.9 conversion, for colours and normals
    ComponentRangeReader asIsRange;
    ComponentRangeReader normalizingRange;
};

template <class T> constexpr ComponentType componentType(GLenum type) {
    return {type,
            sizeof(T),
            readComponents<T, false>,
            readComponents<T, true>,
            readComponentRange<T, false>,
            readComponentRange<T, true>};
}

const ComponentType kComponentTypes[] = {
    componentType<GLbyte>(GL_BYTE),   componentType<GLubyte>(GL_UNSIGNED_BYTE),
    componentType<GLshort>(GL_SHORT), componentType<GLushort>(GL_UNSIGNED_SHORT),
    componentType<GLint>(GL_INT),     componentType<GLuint>(GL_UNSIGNED_INT),
    componentType<GLfloat>(GL_FLOAT), componentType<GLdouble>(GL_DOUBLE),
};

const ComponentType* findComponentType(GLenum type) {
    for (const ComponentType& entry : kComponentTypes)
        if (entry.type == type) return &entry;
    return nullptr;
}

// A disabled array, or an enabled one without data (a null client pointer, an offset past the end of
// its buffer), reads nothing: the attribute keeps its current value instead of crashing.
AttributeSource makeSource(const ArrayBinding& binding, bool normalize, Vec4 fill) {
    AttributeSource source;
    const ComponentType* type = findComponentType(binding.type);
    if (!binding.enabled || !type) return source;
    source.base = resolveArrayPointer(binding.buffer, binding.pointer);
    if (!source.base) return source;
    source.size = binding.size;
    source.stride = binding.stride != 0 ? static_cast<size_t>(binding.stride) : type->bytes * binding.size;
    source.fill = fill;
    source.read = normalize ? type->normalizing : type->asIs;
    source.readRange = normalize ? type->normalizingRange : type->asIsRange;
    return source;
}

AttributeSource makeEdgeFlagSource(const ArrayBinding& binding) {
    AttributeSource source;
    if (!binding.enabled) return source;
    source.base = resolveArrayPointer(binding.buffer, binding.pointer);
    if (!source.base) return source;
    source.size = 1;
    source.stride = binding.stride != 0 ? static_cast<size_t>(binding.stride) : sizeof(GLboolean);
    source.read = readEdgeFlag;
    source.readRange = readEdgeFlagRange;
    return source;
}

Vec3 xyz(Vec4 v) {
    return {v.x, v.y, v.z};
}

// out[0 .. count - 1] from `source` (elements first ...), converted by toOut, or `current` for every
// vertex when the array is off. Read through a small block so that one indirect call serves many.
template <class Out, class ToOut>
void fetchAttribute(const AttributeSource& source, size_t first, size_t count, const Out& current, Out* out,
                    ToOut toOut) {
    if (!source) return void(std::fill_n(out, count, current));
    constexpr size_t kBlock = 64;
    Vec4 block[kBlock];
    for (size_t done = 0; done < count; done += kBlock) {
        const size_t n = std::min(kBlock, count - done);
        source.range(first + done, n, block);
        for (size_t i = 0; i < n; ++i)
            out[done + i] = toOut(block[i]);
    }
}

// A dense index list (the usual mesh) fetches the vertices it spans once each and keeps the indices,
// so the geometry stage transforms and lights every vertex once. A sparse one (a few indices far apart)
// fetches vertex by vertex instead of spanning a huge range.
template <class Index>
void fetchIndices(const ArrayFetcher& fetcher, const CurrentState& current, const void* indices, size_t count,
                  geometry::VertexBatch& batch) {
    const auto* bytes = static_cast<const unsigned char*>(indices);
    std::vector<uint32_t>& elementIndices = batch.indices;
    elementIndices.resize(count);
    uint32_t lowest = ~0u, highest = 0;
    for (size_t i = 0; i < count; ++i) {
        Index index;
        std::memcpy(&index, bytes + i * sizeof(Index), sizeof(Index));
        elementIndices[i] = index;
        lowest = std::min<uint32_t>(lowest, index);
        highest = std::max<uint32_t>(highest, index);
    }
    if (count == 0) return elementIndices.clear();
    const size_t span = size_t(highest) - lowest + 1;
    if (span > 2 * count + 64) {
        elementIndices.clear();
        for (size_t i = 0; i < count; ++i) {
            Index index;
            std::memcpy(&index, bytes + i * sizeof(Index), sizeof(Index));
            fetcher.appendVertex(index, current, batch);
        }
        return;
    }
    fetcher.appendRange(lowest, span, current, batch);
    for (uint32_t& index : elementIndices)
        index -= lowest;
}

} // namespace

size_t componentBytes(GLenum type) {
    const ComponentType* entry = findComponentType(type);
    return entry ? entry->bytes : 0;
}

// Unspecified components default to 0, 0, 0, 1 for positions, colours and texture coordinates
// (GL 1.5 section 2.7).
ArrayFetcher::ArrayFetcher(const ClientArrayState& arrays)
    : position_(makeSource(arrays.vertex, false, {0, 0, 0, 1})),
      color_(makeSource(arrays.color, true, {0, 0, 0, 1})),
      secondaryColor_(makeSource(arrays.secondaryColor, true, {0, 0, 0, 1})),
      fogCoord_(makeSource(arrays.fogCoord, false, {0, 0, 0, 1})),
      normal_(makeSource(arrays.normal, true, {0, 0, 0, 0})),
      texCoord_(makeSource(arrays.texCoord, false, {0, 0, 0, 1})),
      edgeFlag_(makeEdgeFlagSource(arrays.edgeFlag)) {}

ArraySourcedAttributes ArrayFetcher::sourced() const {
    return {static_cast<bool>(color_),  static_cast<bool>(secondaryColor_), static_cast<bool>(fogCoord_),
            static_cast<bool>(normal_), static_cast<bool>(texCoord_),       static_cast<bool>(edgeFlag_)};
}

ArrayElementValues ArrayFetcher::element(size_t index) const {
    ArrayElementValues values;
    if (color_) values.color = color_.at(index);
    if (secondaryColor_) values.secondaryColor = secondaryColor_.at(index);
    if (fogCoord_) values.fogCoord = fogCoord_.at(index).x;
    if (normal_) values.normal = xyz(normal_.at(index));
    if (texCoord_) values.texCoord = texCoord_.at(index);
    if (edgeFlag_) values.edgeFlag = edgeFlag_.at(index).x != 0.0f;
    if (position_) values.position = position_.at(index);
    return values;
}

void ArrayFetcher::appendVertex(size_t index, const CurrentState& current,
                                geometry::VertexBatch& batch) const {
    batch.append(position_.at(index), color_ ? color_.at(index) : current.color,
                 secondaryColor_ ? secondaryColor_.at(index) : current.secondaryColor,
                 fogCoord_ ? fogCoord_.at(index).x : current.fogCoord,
                 normal_ ? xyz(normal_.at(index)) : current.normal,
                 texCoord_ ? texCoord_.at(index) : current.texCoord,
                 edgeFlag_ ? edgeFlag_.at(index).x != 0.0f : current.edgeFlag);
}

void ArrayFetcher::appendRange(size_t first, size_t count, const CurrentState& current,
                               geometry::VertexBatch& batch) const {
    if (count == 0) return; // &batch.color[start] would index one past the end (UB: found by tests/fuzz)
    const size_t start = batch.objectPos.size();
    batch.resize(start + count);
    const auto asIs = [](const Vec4& v) { return v; };
    fetchAttribute(position_, first, count, Vec4{0, 0, 0, 1}, &batch.objectPos[start], asIs);
    fetchAttribute(color_, first, count, current.color, &batch.color[start], asIs);
    fetchAttribute(secondaryColor_, first, count, current.secondaryColor, &batch.secondaryColor[start], asIs);
    fetchAttribute(fogCoord_, first, count, current.fogCoord, &batch.fogCoord[start],
                   [](const Vec4& v) { return v.x; });
    fetchAttribute(normal_, first, count, current.normal, &batch.normal[start], xyz);
    fetchAttribute(texCoord_, first, count, current.texCoord, &batch.texCoord[start], asIs);
    fetchAttribute(edgeFlag_, first, count, uint8_t(current.edgeFlag ? 1 : 0), &batch.edgeFlag[start],
                   [](const Vec4& v) { return uint8_t(v.x != 0.0f ? 1 : 0); });
}

void fetchRange(const ArrayFetcher& fetcher, const CurrentState& current, size_t first, size_t count,
                geometry::VertexBatch& batch) {
    fetcher.appendRange(first, count, current, batch);
}

void fetchIndexed(const ArrayFetcher& fetcher, const CurrentState& current, GLenum indexType,
                  const void* indices, size_t count, geometry::VertexBatch& batch) {
    switch (indexType) {
    case GL_UNSIGNED_BYTE:
        return fetchIndices<GLubyte>(fetcher, current, indices, count, batch);
    case GL_UNSIGNED_SHORT:
        return fetchIndices<GLushort>(fetcher, current, indices, count, batch);
    case GL_UNSIGNED_INT:
        return fetchIndices<GLuint>(fetcher, current, indices, count, batch);
    default:
        return;
    }
}

} // namespace swgl::context
