#include "raster/parallel_raster.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace swgl::raster {

WorkerPool::WorkerPool(int threadCount) {
    for (int worker = 1; worker < threadCount; ++worker)
        threads_.emplace_back([this, worker] { workerLoop(worker); });
}

WorkerPool::~WorkerPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& thread : threads_)
        thread.join();
}

int WorkerPool::defaultThreadCount() {
    if (const char* requested = std::getenv("SWGL_THREADS")) {
        const int count = std::atoi(requested);
        if (count >= 1 && count <= 64) return count;
    }
    return std::clamp(int(std::thread::hardware_concurrency()), 1, 64);
}

void WorkerPool::run(const std::function<void(int)>& job) {
    if (threads_.empty()) return job(0);
    {
        std::lock_guard<std::mutex> lock(mutex_);
        job_ = &job;
        running_ = int(threads_.size());
        ++generation_;
    }
    wake_.notify_all();
    job(0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return running_ == 0; });
    job_ = nullptr;
}

void WorkerPool::workerLoop(int worker) {
    uint64_t seenGeneration = 0;
    for (;;) {
        const std::function<void(int)>* job;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stopping_ || generation_ != seenGeneration; });
            if (stopping_) return;
            seenGeneration = generation_;
            job = job_;
        }
        (*job)(worker);
        std::lock_guard<std::mutex> lock(mutex_);
        if (--running_ == 0) done_.notify_one();
    }
}

namespace {

// Pixels in the triangle's bounding box: a cheap upper bound of its cost.
int64_t boundingBoxPixels(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c) {
    const float width = std::max({a.x, b.x, c.x}) - std::min({a.x, b.x, c.x});
    const float height = std::max({a.y, b.y, c.y}) - std::min({a.y, b.y, c.y});
    if (!(width >= 0.0f) || !(height >= 0.0f)) return 0; // NaN: the rasterizer rejects it anyway
    return int64_t(std::min(width + 1.0f, 65536.0f)) * int64_t(std::min(height + 1.0f, 65536.0f));
}

} // namespace

void TriangleQueue::add(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
                        const RasterVertex& v1, const RasterVertex& v2, const RasterVertex& provoking) {
    const size_t first = copies_.size();
    copies_.push_back(v0);
    copies_.push_back(v1);
    copies_.push_back(v2);
    copies_.push_back(provoking);
    addShared(state, fb, copies_[first], copies_[first + 1], copies_[first + 2], copies_[first + 3]);
}

void TriangleQueue::addShared(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
                              const RasterVertex& v1, const RasterVertex& v2, const RasterVertex& provoking) {
    items_.push_back({&state, fb, {&v0, &v1, &v2}, &provoking});
    estimatedPixels_ += boundingBoxPixels(v0, v1, v2);
}

void TriangleQueue::flush(WorkerPool* pool) {
    if (items_.empty()) return;
    const bool parallel = pool && pool->threadCount() > 1 && estimatedPixels_ >= kParallelPixelThreshold;
    const int workerCount = parallel ? pool->threadCount() : 1;
    auto drawRows = [&](int worker) {
        const RowSubset rows{worker, workerCount, kBandHeight};
        for (const Item& item : items_)
            drawTriangle(*item.state, item.fb, *item.corners[0], *item.corners[1], *item.corners[2],
                         *item.provoking, rows);
    };
    if (parallel)
        pool->run(drawRows);
    else
        drawRows(0);
    items_.clear();
    copies_.clear();
    estimatedPixels_ = 0;
}

} // namespace swgl::raster
