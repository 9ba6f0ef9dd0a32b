#pragma once
// Multi-threaded rasterization that gives the same pixels as one thread: a pool for work split evenly
// over threads (the vertex stage of large batches), and the queue the triangles of every draw go
// through on their way to the framebuffer.

#include "raster/raster.h"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace swgl::raster {

// Rows of one band, as a power of two: 1 << bandShiftFor(G) for G groups. Large, because every triangle
// that crosses into a second band is set up twice (lit_spheres 200k on two threads: 25.5 ms a frame
// with 16-row bands, 23.9 with 32, 64 no slower); small enough that a 1024-row frame still deals every
// group two bands to balance: 64 rows up to 8 groups, 32 up to 16, else 16.
constexpr int bandShiftFor(int groupCount) {
    return groupCount <= 8 ? 6 : groupCount <= 16 ? 5 : 4;
}

// A fixed set of threads that run one job at a time; the calling thread takes part as worker 0.
class WorkerPool {
  public:
    // threadCount includes the caller; at least 1.
    explicit WorkerPool(int threadCount);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    int threadCount() const { return int(threads_.size()) + 1; }
    // Runs job(begin, end) over [0, count) in blocks of blockSize, each block taken by whichever
    // thread is free first, the caller among them; returns when every block is done. A thread the
    // system has not run by the time the blocks are gone takes none: the caller never waits for a
    // thread to start (on two cores the rasterizer's worker may hold the other one for a while).
    void forEachBlock(int count, int blockSize, const std::function<void(int, int)>& job);

    // SWGL_THREADS when set (1 .. 64), else the number of cores.
    static int defaultThreadCount();

  private:
    void workerLoop();
    void takeBlocks();

    std::vector<std::thread> threads_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    // The job of the current forEachBlock; threads join it only while it is open.
    const std::function<void(int, int)>* job_ = nullptr;
    int count_ = 0, blockSize_ = 1, blockCount_ = 0;
    std::atomic<int> nextBlock_{0};
    bool open_ = false;
    int inside_ = 0; // threads other than the caller taking blocks now
    uint64_t generation_ = 0;
    bool stopping_ = false;
};

// One glClear for the queue: the buffers of the target's FramebufferView to clear, with their values and
// masks (the target's RasterState gives the scissor box and the colour write mask).
struct ClearRequest {
    bool color = false;
    uint8_t rgba[4] = {};
    bool depth = false;
    uint32_t depth24 = 0;
    bool stencil = false;
    uint8_t stencilValue = 0, stencilWriteMask = 0;
};

// The start corners of a triangle outline's edges in the order they are drawn (and their stipple counted):
// the closing edge first, as gallium's unfilled stage emits them.
constexpr int kOutlineEdgeOrder[3] = {2, 0, 1};

// Filled triangles (and lines, points, clears) on their way to the framebuffer, drawn in submission
// order by worker threads while the caller goes on with the next vertices, possibly across many draw
// calls.
//
// The framebuffer's bands of rows (bandShiftFor) are dealt round-robin into G groups. Whoever draws a
// queued chunk of triangles draws it for one group at a time, and each group takes the chunks in
// submission order, so every pixel sees its fragments in GL's order however the groups are shared
// out: 1 or N threads give the same bytes. Any thread may claim any idle group: the worker threads
// (one fewer than the thread count: the caller feeds them and must not be starved of a core) and the
// caller itself whenever it would otherwise wait (the queue is full, or finish()). glClear goes
// through the queue as well (addClear).
//
// Everything a queued triangle needs is copied into the queue: its vertices (only the varyings the
// rasterizer reads), its RasterState and FramebufferView, and the block the state's per-pixel
// lighting function reads. Textures are not copied: their texels, like the framebuffer's storage, must
// stay as they are until finish(), which whoever changes or frees a texture (glTexImage2D and the
// like, glDeleteTextures) or reads or writes the framebuffer other than through the queue calls
// first.
class TriangleQueue {
  public:
    TriangleQueue();
    ~TriangleQueue();
    TriangleQueue(const TriangleQueue&) = delete;
    TriangleQueue& operator=(const TriangleQueue&) = delete;

    // Rasterizes on `threadCount` threads, the caller included (at least 1; with 1 the caller draws
    // each chunk as it fills). Call before the first add(); later calls keep the first count.
    void startThreads(int threadCount);

    // The state the following add() calls draw with; read at this call and at later add() calls
    // until the next setTarget (the caller keeps them unchanged in between). `shadingBlock` is the
    // state.shading.lighting block (null when none), `shadingBlockBytes` its size; the queued copy of
    // the state points at a queued copy of it.
    void setTarget(const RasterState& state, const FramebufferView& fb, const void* shadingBlock,
                   size_t shadingBlockBytes);
    // Queues a copy of the triangle (the provoking vertex matters only for flat shading).
    void add(const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
             const RasterVertex& provoking);
    // The vertices addShared() names by number: `count` of them (a batch's window vertices), unchanged
    // until the next setSharedVertices or setTarget call.
    void setSharedVertices(const RasterVertex* vertices, size_t count);
    // add(shared[i0], shared[i1], shared[i2], shared[provoking]), where a vertex that several
    // triangles of a chunk name is copied into it once (a mesh's vertex serves about six).
    void addShared(int i0, int i1, int i2, int provoking);
    // Queues a line, the stipple counter at its start given (drawLine's), and a point; drawn in order
    // with the triangles.
    void addLine(const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& provoking,
                 int stippleCounter);
    // Queues a triangle's outline: its edges from corner k to k + 1 (mod 3), k in kOutlineEdgeOrder,
    // where edgeFlags[k] is set, as that many addLine calls would, the stipple counter running on from
    // one to the next. One item of three vertices instead of three of two.
    void addOutline(const RasterVertex corner[3], const bool edgeFlags[3], const RasterVertex& provoking,
                    int stippleCounter);
    void addPoint(const RasterVertex& v);
    // Queues a clear of the target's buffers, in order with the triangles: each group clears its own
    // rows, so the clear runs on the workers too and overlaps the caller's next vertices.
    void addClear(const ClearRequest& request);
    // Returns when every queued triangle is in the framebuffer.
    void finish();

  private:
    struct Target;
    struct Chunk;
    static constexpr size_t kTrianglesPerChunk = 1024;
    static constexpr size_t kMaxChunksInFlight = 32; // bounds the queue's memory

    Chunk& chunkForNextTriangle();
    // The current chunk (with room for one more item), its target's vertex layout, and where the next
    // item's vertices go.
    struct ItemStart {
        Chunk& chunk;
        int floatsPerVertex;
        bool flat; // a provoking vertex follows
        size_t firstFloat;
        bool streaming; // non-temporal stores (worker threads read the chunk)
    };
    ItemStart beginItem();
    // Copies the vertices into the current chunk and queues them as one item of `kind` covering rows
    // [yMin, yMax] (give or take two).
    void addItem(uint32_t kind, const RasterVertex* const* vertices, int count, float yMin, float yMax);
    // addItem for a line or outline of `endCount` (2 or 3) ends, with the stipple slot and provoking
    // vertex its target needs, covering the rows the ends' line width reaches.
    void addLineItem(uint32_t kind, const RasterVertex* const* ends, int endCount,
                     const RasterVertex& provoking, int stippleCounter);
    // Records the item whose vertices lie from firstFloat to `end` of the current chunk, with a
    // non-temporal store when `streaming`.
    void endItem(Chunk& chunk, uint32_t kind, size_t firstFloat, const float* end, float yMin, float yMax,
                 bool streaming);
    // Where shared vertex `index` lies in the current chunk, copied there at `out` first if this chunk
    // does not hold it yet (then `out` moves past it).
    uint32_t floatOfShared(const ItemStart& start, int index, float*& out) {
        const SharedPlace place = sharedPlaces_[index];
        return place.stamp == sharedStampNow_ ? place.firstFloat : copyShared(start, index, out);
    }
    uint32_t copyShared(const ItemStart& start, int index, float*& out);
    // No shared vertex is in the current chunk any more (a new chunk, target or batch).
    void forgetSharedVertices();
    // Draws the line item (itemTarget: its Item::target) whose vertices start at `in` (addLine's or
    // addOutline's layout) one line at a time, as a stippled line must be.
    void drawQueuedLine(const Target& target, uint32_t itemTarget, const float* in,
                        const RowSubset& rows) const;
    void submitCurrentChunk();
    uint64_t groupMaskOf(float yMin, float yMax) const;
    void drawChunk(const Chunk& chunk, int group) const;
    // Item `first` (one of this group's) and the group's next items with the same Item::target, at most
    // `most`: their indices into itemIndex; returns how many.
    static int runOfTarget(const Chunk& chunk, size_t first, uint64_t groupBit, int most, size_t itemIndex[]);
    // Draws the simple triangle item `first` and the group's next ones of its target, set up
    // together; returns the index of the last item it drew.
    size_t drawSimpleTriangles(const Chunk& chunk, size_t first, uint64_t groupBit,
                               const RowSubset& rows) const;
    // Draws the unstippled line or outline item `first` and the group's next ones of its target (up to
    // kLineLanes items), their quads set up together; returns the index of the last item it drew.
    size_t drawSolidLineItems(const Chunk& chunk, size_t first, uint64_t groupBit,
                              const RowSubset& rows) const;
    // Item `itemIndex` of `chunk`, any kind but a clear, on its own; a per-pixel lit triangle's
    // fragments go to litLanes when given (drawTriangle).
    void drawItem(const Chunk& chunk, size_t itemIndex, const RowSubset& rows,
                  LitLanesBatch* litLanes = nullptr) const;
    // With the lock held: draws one chunk for one group if any group has one waiting and is idle
    // (`preferredGroup` first, updated to the group drawn). Returns false when there was nothing.
    bool drawWaitingChunk(std::unique_lock<std::mutex>& lock, int& preferredGroup);
    bool groupHasWork(int group) const;
    void workerLoop();

    int groupCount_ = 1; // G; at most 64, a bit each in Chunk::Item::groups
    int bandShift_ = bandShiftFor(1);
    // The target of setTarget, not yet copied into the current chunk.
    const RasterState* targetState_ = nullptr;
    FramebufferView targetFramebuffer_;
    const void* targetShadingBlock_ = nullptr;
    size_t targetShadingBlockBytes_ = 0;
    bool targetCopied_ = false;
    // setSharedVertices' vertices, and where in the current chunk each lies: at firstFloat where its
    // stamp is sharedStampNow_ (a stamp instead of clearing the table at every chunk).
    struct SharedPlace {
        uint32_t stamp = 0;
        uint32_t firstFloat = 0;
    };
    const RasterVertex* shared_ = nullptr;
    std::vector<SharedPlace> sharedPlaces_;
    uint32_t sharedStampNow_ = 1;

    std::unique_ptr<Chunk> current_; // being filled by the caller

    // Guarded by mutex_; `changed_` is signalled whenever a chunk is submitted or drawn for a group.
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<std::unique_ptr<Chunk>> inFlight_; // submitted, oldest first, not yet drawn by every group
    uint64_t firstInFlightSequence_ = 0;          // sequence number of inFlight_.front()
    std::vector<uint64_t> groupNextSequence_;     // per group: the next chunk it draws
    uint64_t busyGroups_ = 0;                     // bit g: a thread is drawing for group g
    std::vector<std::unique_ptr<Chunk>> spare_;   // drawn chunks, kept for their capacity
    std::vector<std::thread> threads_;
    bool stopping_ = false;
};

} // namespace swgl::raster
