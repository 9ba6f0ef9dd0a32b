#include "fuzz_session.h"

#include "gl_sizes.h"

#include <GL/glext.h>

#include <algorithm>

namespace swgl::fuzz {

namespace {

constexpr GLenum kSurfaceFormats[] = {OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB,
                                      OSMESA_RGB,  OSMESA_BGR,  OSMESA_RGB_565};
constexpr GLenum kSurfaceTypes[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT, GL_UNSIGNED_SHORT_5_6_5};

size_t surfacePixelBytes(GLenum format, GLenum type) {
    if (format == OSMESA_RGB_565 || type == GL_UNSIGNED_SHORT_5_6_5) return 2;
    const size_t channels = format == OSMESA_RGB || format == OSMESA_BGR ? 3 : 4;
    return channels * (type == GL_FLOAT ? 4 : type == GL_UNSIGNED_SHORT ? 2 : 1);
}

GLenum defaultSurfaceType(GLenum format) {
    return format == OSMESA_RGB_565 ? GL_UNSIGNED_SHORT_5_6_5 : GL_UNSIGNED_BYTE;
}

// The queries behind one client array (GL 1.5 table 6.8); 0 where GL has no such state, and then
// `fixedComponents` components of GLboolean (edge flags) or of the array's type.
struct ArrayQueries {
    GLenum enable, size, type, stride, pointer, binding;
    int fixedComponents;
};
constexpr ArrayQueries kArrayQueries[] = {
    {GL_VERTEX_ARRAY, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE,
     GL_VERTEX_ARRAY_POINTER, GL_VERTEX_ARRAY_BUFFER_BINDING, 0},
    {GL_NORMAL_ARRAY, 0, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE, GL_NORMAL_ARRAY_POINTER,
     GL_NORMAL_ARRAY_BUFFER_BINDING, 3},
    {GL_COLOR_ARRAY, GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE, GL_COLOR_ARRAY_POINTER,
     GL_COLOR_ARRAY_BUFFER_BINDING, 0},
    {GL_SECONDARY_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY_SIZE, GL_SECONDARY_COLOR_ARRAY_TYPE,
     GL_SECONDARY_COLOR_ARRAY_STRIDE, GL_SECONDARY_COLOR_ARRAY_POINTER,
     GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, 0},
    {GL_TEXTURE_COORD_ARRAY, GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_TYPE,
     GL_TEXTURE_COORD_ARRAY_STRIDE, GL_TEXTURE_COORD_ARRAY_POINTER, GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, 0},
    {GL_FOG_COORD_ARRAY, 0, GL_FOG_COORD_ARRAY_TYPE, GL_FOG_COORD_ARRAY_STRIDE, GL_FOG_COORD_ARRAY_POINTER,
     GL_FOG_COORD_ARRAY_BUFFER_BINDING, 1},
    {GL_INDEX_ARRAY, 0, GL_INDEX_ARRAY_TYPE, GL_INDEX_ARRAY_STRIDE, GL_INDEX_ARRAY_POINTER,
     GL_INDEX_ARRAY_BUFFER_BINDING, 1},
    {GL_EDGE_FLAG_ARRAY, 0, 0, GL_EDGE_FLAG_ARRAY_STRIDE, GL_EDGE_FLAG_ARRAY_POINTER,
     GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, 1},
};

GLint getInteger(GLenum pname) {
    GLint value = 0;
    if (pname) glGetIntegerv(pname, &value);
    return value;
}

// GL_BUFFER_SIZE of buffer object `name`, or -1 where it names none.
int64_t bufferObjectSize(GLuint name) {
    if (!glIsBuffer(name)) return -1;
    const GLint bound = getInteger(GL_ARRAY_BUFFER_BINDING);
    glBindBuffer(GL_ARRAY_BUFFER, name);
    const GLint size = [] {
        GLint value = 0;
        glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &value);
        return value;
    }();
    glBindBuffer(GL_ARRAY_BUFFER, bound);
    return size;
}

ArraySource querySource(const ArrayQueries& queries) {
    ArraySource source;
    source.enabled = glIsEnabled(queries.enable);
    const GLint size = queries.size ? getInteger(queries.size) : queries.fixedComponents;
    source.components = size == GL_BGRA ? 4 : size;
    const size_t typeBytes = queries.type ? arrayTypeBytes(getInteger(queries.type)) : sizeof(GLboolean);
    source.elementBytes = size_t(std::max(source.components, 0)) * typeBytes;
    const GLint stride = getInteger(queries.stride);
    source.stride = stride > 0 ? size_t(stride) : source.elementBytes;
    void* pointer = nullptr;
    glGetPointerv(queries.pointer, &pointer);
    source.pointer = static_cast<const uint8_t*>(pointer);
    source.buffer = GLuint(getInteger(queries.binding));
    if (source.buffer != 0) source.bufferSize = bufferObjectSize(source.buffer);
    return source;
}

bool sourceFits(const Session& session, const ArraySource& source, int64_t maxIndex) {
    if (source.elementBytes == 0) return false; // a type GL refused: leave the draw out
    const uint64_t extent = uint64_t(maxIndex) * source.stride + source.elementBytes;
    if (source.buffer == 0) return session.clientRangeFits(source.pointer, extent);
    const int64_t size = source.bufferSize;
    const uint64_t offset = reinterpret_cast<uintptr_t>(source.pointer);
    return size >= 0 && offset <= uint64_t(size) && extent <= uint64_t(size) - offset;
}

} // namespace

Session::Session() {
    newContext(0, 2, 1);
}

Session::~Session() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
}

uint8_t* Session::allocate(size_t size, const std::vector<uint8_t>& fill) {
    if (size > kMaxSessionBytes - allocatedBytes_) return nullptr;
    allocatedBytes_ += size;
    Block block{std::unique_ptr<uint8_t[]>(new uint8_t[size]), size};
    std::fill_n(block.bytes.get(), size, 0);
    std::copy_n(fill.begin(), std::min(size, fill.size()), block.bytes.get());
    blocks_.push_back(std::move(block));
    return blocks_.back().bytes.get();
}

void Session::addClientBlock(const std::vector<uint8_t>& bytes) {
    if (const uint8_t* block = allocate(bytes.size(), bytes)) clientBlocks_.push_back({block, bytes.size()});
}

const uint8_t* Session::clientPointer(uint8_t blockIndex, uint16_t offset) const {
    if (clientBlocks_.empty()) return nullptr;
    const ClientBlock& block = clientBlocks_[blockIndex % clientBlocks_.size()];
    return block.bytes + std::min<size_t>(offset, block.size);
}

bool Session::clientRangeFits(const uint8_t* pointer, uint64_t bytes) const {
    for (const ClientBlock& block : clientBlocks_) {
        if (pointer < block.bytes || pointer > block.bytes + block.size) continue;
        return bytes <= uint64_t(block.bytes + block.size - pointer);
    }
    return false;
}

void Session::newContext(uint8_t formatChoice, uint8_t depthChoice, uint8_t stencilChoice) {
    static constexpr int kDepthBits[] = {0, 16, 24, 32};
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
    surfaceFormat_ = kSurfaceFormats[formatChoice % std::size(kSurfaceFormats)];
    context_ = OSMesaCreateContextExt(surfaceFormat_, kDepthBits[depthChoice % 4], stencilChoice % 2 ? 8 : 0,
                                      0, nullptr);
    atBegin = {};
    const GLenum type = defaultSurfaceType(surfaceFormat_);
    void* buffer = allocate(size_t(width_) * height_ * surfacePixelBytes(surfaceFormat_, type));
    if (context_ && buffer) OSMesaMakeCurrent(context_, buffer, type, width_, height_);
}

void Session::makeCurrent(uint8_t typeChoice, uint8_t width, uint8_t height) {
    const GLenum type = kSurfaceTypes[typeChoice % std::size(kSurfaceTypes)];
    width_ = 1 + width % kMaxSurfaceSide;
    height_ = 1 + height % kMaxSurfaceSide;
    void* buffer = allocate(size_t(width_) * height_ * surfacePixelBytes(surfaceFormat_, type));
    if (context_ && buffer) OSMesaMakeCurrent(context_, buffer, type, width_, height_);
}

void Session::finishFrame() {
    glFinish();
    PixelStoreModes modes;
    if (!pixelStore(true, modes)) return;
    const size_t bytes = imageBytes(modes, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE);
    if (uint8_t* pixels = allocate(bytes))
        glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
}

void Session::enterBegin() {
    atBegin.layout = queryArrayLayout();
    atBegin.compiling = compiling();
    atBegin.pixelStoreKnown = queryPixelStore(false, atBegin.unpack) && queryPixelStore(true, atBegin.pack);
}

bool Session::compiling() const {
    if (!queriesAnswer()) return atBegin.compiling;
    GLint list = 0;
    glGetIntegerv(GL_LIST_INDEX, &list);
    return list != 0;
}

ArrayLayout Session::arrayLayout() const {
    return queriesAnswer() ? queryArrayLayout() : atBegin.layout;
}

bool Session::pixelStore(bool pack, PixelStoreModes& modes) const {
    if (queriesAnswer()) return queryPixelStore(pack, modes);
    modes = pack ? atBegin.pack : atBegin.unpack;
    return atBegin.pixelStoreKnown;
}

bool Session::refusedUnread() const {
    return !queriesAnswer() && !atBegin.compiling;
}

bool queriesAnswer() {
    GLint maxTextureSize = -1;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTextureSize);
    return maxTextureSize != -1;
}

ArrayLayout queryArrayLayout() {
    ArrayLayout layout;
    for (const ArrayQueries& queries : kArrayQueries)
        layout.arrays.push_back(querySource(queries));
    layout.valid = queriesAnswer();
    return layout;
}

bool drawFits(const Session& session, const ArrayLayout& layout, int64_t minIndex, int64_t maxIndex) {
    if (!layout.valid || minIndex < 0) return false;
    for (const ArraySource& source : layout.arrays)
        if (source.enabled && !sourceFits(session, source, maxIndex)) return false;
    return true;
}

} // namespace swgl::fuzz
