#pragma once
// Multi-threaded rasterization that gives the same pixels as one thread. The framebuffer is cut into
// bands of rows dealt out round-robin to the workers; every worker walks the same triangles in the same
// order but touches only its own rows, so each pixel sees its fragments in submission order and no two
// threads ever write the same pixel.

#include "raster/raster.h"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace swgl::raster {

// Rows of one band: small enough to balance the load between workers, large enough to keep a
// worker's rows of one triangle together in cache.
constexpr int kBandHeight = 16;

// A fixed set of threads that run one job at a time; the calling thread takes part as worker 0.
class WorkerPool {
  public:
    // threadCount includes the caller; at least 1.
    explicit WorkerPool(int threadCount);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    int threadCount() const { return int(threads_.size()) + 1; }
    // Runs job(worker) for every worker 0 .. threadCount() - 1 and returns when all have finished.
    void run(const std::function<void(int)>& job);

    // SWGL_THREADS when set (1 .. 64), else the number of cores.
    static int defaultThreadCount();

  private:
    void workerLoop(int worker);

    std::vector<std::thread> threads_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(int)>* job_ = nullptr;
    uint64_t generation_ = 0;
    int running_ = 0;
    bool stopping_ = false;
};

// Triangles waiting to be rasterized, in submission order. The states they point to must stay
// unchanged until flush(), which the geometry stage calls before anything else touches the framebuffer.
class TriangleQueue {
  public:
    // Queues a copy of the vertices.
    void add(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
             const RasterVertex& v1, const RasterVertex& v2, const RasterVertex& provoking);
    // Queues references: the vertices must stay where they are, unchanged, until flush().
    void addShared(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
                   const RasterVertex& v1, const RasterVertex& v2, const RasterVertex& provoking);
    bool empty() const { return items_.empty(); }
    // Queued triangles past which add() callers should flush, to bound the queue's memory.
    bool full() const { return items_.size() >= kCapacity; }
    // Draws everything queued, split over the pool's workers when there is enough work, then empties.
    void flush(WorkerPool* pool);

  private:
    static constexpr size_t kCapacity = 4096;
    // Below this many covered pixels (estimated from bounding boxes) one thread is faster than waking more.
    static constexpr int64_t kParallelPixelThreshold = 32 * 1024;

    struct Item {
        const RasterState* state;
        FramebufferView fb;
        const RasterVertex* corners[3];
        const RasterVertex* provoking;
    };
    std::vector<Item> items_;
    std::deque<RasterVertex> copies_; // the vertices add() copied; a deque keeps their addresses
    int64_t estimatedPixels_ = 0;
};

} // namespace swgl::raster
