#pragma once
// What one fuzzer input runs on: an OSMesa context current on a small colour buffer, and every block
// of client memory handed to GL. Blocks live until the session ends (after the context is destroyed)
// because GL keeps pointers to some of them (arrays, the select and feedback buffers, the surface);
// each is allocated with exactly the size asked for, so ASan sees the first byte read past it.

#include <GL/gl.h>
#include <GL/osmesa.h>

#include "gl_sizes.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

namespace swgl::fuzz {

// Bounds that keep one input to milliseconds and a few megabytes.
constexpr int kMaxSurfaceSide = 64;
constexpr size_t kMaxSessionBytes = 16u << 20;

struct Block {
    std::unique_ptr<uint8_t[]> bytes;
    size_t size;
};

// One client vertex array as GL reports it (GL 1.5 table 6.8), for checking a draw's reads.
struct ArraySource {
    bool enabled = false;
    int components = 0; // per element; GL_BGRA colours count 4
    size_t elementBytes = 0, stride = 0;
    const uint8_t* pointer = nullptr;
    GLuint buffer = 0;
    int64_t bufferSize = -1; // GL_BUFFER_SIZE of `buffer`; -1 where it names no buffer object
};

struct ArrayLayout {
    bool valid = false;
    std::vector<ArraySource> arrays;
};

class Session {
  public:
    Session();
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    // A block of exactly `size` bytes holding `fill` (cut or zero-padded), or nullptr past the
    // session's byte bound.
    uint8_t* allocate(size_t size, const std::vector<uint8_t>& fill = {});
    // The same for `count` values of T.
    template <class T> T* allocateValues(size_t count, const std::vector<T>& fill = {}) {
        std::vector<uint8_t> bytes(fill.size() * sizeof(T));
        if (!bytes.empty()) std::memcpy(bytes.data(), fill.data(), bytes.size());
        return reinterpret_cast<T*>(allocate(count * sizeof(T), bytes));
    }

    // Client memory the array decoders point into: the blocks made by the ClientData call.
    void addClientBlock(const std::vector<uint8_t>& bytes);
    const uint8_t* clientPointer(uint8_t blockIndex, uint16_t offset) const;
    // Whether [pointer, pointer + bytes) lies inside one client block.
    bool clientRangeFits(const uint8_t* pointer, uint64_t bytes) const;

    void newContext(uint8_t formatChoice, uint8_t depthChoice, uint8_t stencilChoice);
    void makeCurrent(uint8_t typeChoice, uint8_t width, uint8_t height);
    void finishFrame();

    // Between glBegin and glEnd glGet is refused (queriesAnswer), so what the decoders need to know
    // there is taken at glBegin: nothing they may call there changes it, but the calls that change
    // array state or pixel storage (refused there, unless a mistake lets them through) forget it.
    struct BeginState {
        ArrayLayout layout;
        bool compiling = false; // a list was being compiled: commands are recorded, data read
        bool pixelStoreKnown = false;
        PixelStoreModes unpack, pack;
    };
    BeginState atBegin;
    void enterBegin();
    // Whether a list is being compiled, the array layout, the pixel storage modes: queried, or as
    // taken at glBegin. pixelStore is false where the modes are not known (leave the call out).
    bool compiling() const;
    ArrayLayout arrayLayout() const;
    bool pixelStore(bool pack, PixelStoreModes& modes) const;
    // Whether a command is refused now without being recorded, so GL reads none of its data.
    bool refusedUnread() const;
    // List calls compiled into the list being defined: at most one, so executing a list costs at
    // most GL_MAX_LIST_NESTING times its own commands instead of growing exponentially.
    int listCallsInCompile = 0;

  private:
    OSMesaContext context_ = nullptr;
    GLenum surfaceFormat_ = OSMESA_RGBA;
    int width_ = 32, height_ = 32;
    std::vector<Block> blocks_;
    struct ClientBlock {
        const uint8_t* bytes;
        size_t size;
    };
    std::vector<ClientBlock> clientBlocks_;
    size_t allocatedBytes_ = 0;
};

// Whether glGet answers now: not between glBegin and glEnd, where it is refused (and glGetError,
// refused too, answers GL_NO_ERROR), so a query there leaves its buffer as it was.
bool queriesAnswer();

ArrayLayout queryArrayLayout();
// Whether drawing elements minIndex..maxIndex reads only memory GL may read: client arrays inside
// their blocks, buffer-object arrays inside their buffers (GL leaves reads past either undefined).
bool drawFits(const Session& session, const ArrayLayout& layout, int64_t minIndex, int64_t maxIndex);

} // namespace swgl::fuzz
