#include "raster/parallel_raster.h"

#include "raster/line_quad.h"
#include "raster/line_target.h"
#include "raster/lit_lanes_batch.h"
#include "raster/simple_span.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <system_error>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace swgl::raster {

// Where the system refuses more threads (std::system_error), the pool keeps the ones it has: fewer
// threads, the same results.
WorkerPool::WorkerPool(int threadCount) {
    try {
        for (int worker = 1; worker < threadCount; ++worker)
            threads_.emplace_back([this] { workerLoop(); });
    } catch (const std::system_error&) {
    }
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

void WorkerPool::forEachBlock(int count, int blockSize, const std::function<void(int, int)>& job) {
    if (count <= 0) return;
    blockSize = std::max(blockSize, 1);
    const int blockCount = int((int64_t(count) + blockSize - 1) / blockSize);
    if (threads_.empty() || blockCount == 1) {
        for (int64_t begin = 0; begin < count; begin += blockSize)
            job(int(begin), int(std::min<int64_t>(count, begin + blockSize)));
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        job_ = &job;
        count_ = count;
        blockSize_ = blockSize;
        blockCount_ = blockCount;
        nextBlock_.store(0, std::memory_order_relaxed);
        open_ = true;
        ++generation_;
    }
    wake_.notify_all();
    takeBlocks();
    // Every block is taken; close the job to latecomers and wait for the blocks still being done.
    std::unique_lock<std::mutex> lock(mutex_);
    open_ = false;
    done_.wait(lock, [this] { return inside_ == 0; });
    job_ = nullptr;
}

void WorkerPool::takeBlocks() {
    for (;;) {
        const int block = nextBlock_.fetch_add(1, std::memory_order_relaxed);
        if (block >= blockCount_) return;
        const int begin = block * blockSize_;
        (*job_)(begin, int(std::min<int64_t>(count_, int64_t(begin) + blockSize_)));
    }
}

void WorkerPool::workerLoop() {
    uint64_t seenGeneration = 0;
    for (;;) {
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stopping_ || generation_ != seenGeneration; });
            if (stopping_) return;
            seenGeneration = generation_;
            if (!open_) continue; // done before this thread ran
            ++inside_;
        }
        takeBlocks();
        std::lock_guard<std::mutex> lock(mutex_);
        if (--inside_ == 0) done_.notify_one();
    }
}

// The state one run of queued triangles is drawn with, copied so that the caller may change its own.
struct TriangleQueue::Target {
    RasterState state;
    FramebufferView fb;
    std::vector<unsigned char> shadingBlock; // state.shading.lighting points here when not empty
    int floatsPerVertex = 4; // x, y, z, 1/w, the varyings the rasterizer reads, padding to a multiple of 4
    bool flat = false;       // a fourth vertex, the provoking one, follows each triangle
    SimpleTriangleTarget simple; // its triangles' fast path, when usable
    bool litLanes = false;       // usesLitLanes: its triangles may share a LitLanesBatch
    LineTarget line;             // what its state decides for every line
};

// Up to kTrianglesPerChunk triangles with their targets; the unit handed to the workers. The storage
// is allocated once, uninitialised, and reused chunk after chunk.
struct TriangleQueue::Chunk {
    struct alignas(16) Item {
        uint32_t target;     // index into targets, or-ed with the item's kind (kKindBits, kOutline, kShared)
        uint32_t firstFloat; // into vertexFloats; for a clear, into clears
        uint64_t groups;     // bit g: the triangle may cover rows of band group g
    };
    // A kShared triangle's vertices lie where its record in vertexFloats says (the words in place of
    // four floats): its three corners and its provoking vertex, each copied once into the chunk for
    // all the triangles that share it. Any other triangle's lie one after another from firstFloat.
    struct CornerRecord {
        uint32_t firstFloat[4];
    };
    static constexpr size_t kFloatsPerVertexMax = 4 + kMaxVaryings;
    static constexpr size_t kRecordFloats = sizeof(CornerRecord) / sizeof(float);
    static constexpr size_t kFloatCapacity = kTrianglesPerChunk * (3 * kFloatsPerVertexMax + kRecordFloats);

    std::vector<Target> targets; // the first targetCount are in use; the rest keep their capacity
    size_t targetCount = 0;
    std::unique_ptr<float[]> vertexFloats{new float[kFloatCapacity]}; // 16-byte aligned
    size_t floatCount = 0;
    std::unique_ptr<Item[]> items{new Item[kTrianglesPerChunk]};
    size_t itemCount = 0;
    std::vector<ClearRequest> clears;
    int groupsLeft = 0; // groups yet to draw it; guarded by the queue's mutex

    // What an item is, in the top bits of Item::target. A line's vertices (two, or an outline's three)
    // are followed, when its target stipples, by a slot whose x carries the stipple counter's bits, then
    // by the provoking vertex when flat shading wants one.
    static constexpr uint32_t kTriangleItem = 0, kLineItem = 1u << 30, kPointItem = 2u << 30,
                              kClearItem = 3u << 30, kKindBits = 3u << 30;
    // A line item holding a triangle's outline (addOutline), bit k of the field at kOutlineEdgeShift
    // set when the edge from corner k is drawn; the target index lies below.
    static constexpr uint32_t kOutline = 1u << 29, kOutlineEdgeShift = 26, kTargetBits = (1u << 26) - 1;
    // A triangle item whose firstFloat leads to a CornerRecord (addShared). kOutline's bit: that one
    // means something on line items only.
    static constexpr uint32_t kShared = 1u << 29;

    void clear() {
        targetCount = 0;
        floatCount = 0;
        itemCount = 0;
        clears.clear();
    }
    // Full unless any next triangle fits, whatever its state (four vertices of the most varyings and
    // its record).
    bool full() const {
        return itemCount == kTrianglesPerChunk ||
               floatCount + 4 * kFloatsPerVertexMax + kRecordFloats > kFloatCapacity;
    }
    // Where the vertices of triangle item `item` start: its corners, then the provoking vertex.
    CornerRecord cornersOf(const Item& item, int floatsPerVertex) const {
        CornerRecord record;
        if (item.target & kShared) {
            std::memcpy(&record, vertexFloats.get() + item.firstFloat, sizeof(record));
            return record;
        }
        for (int k = 0; k < 4; ++k)
            record.firstFloat[k] = item.firstFloat + uint32_t(k * floatsPerVertex);
        return record;
    }
};

namespace {

static_assert(std::is_trivially_copyable_v<RasterState>, "queued states are copied and compared as bytes");

// Copies keep the padding bytes, so an unchanged state compares equal byte for byte.
bool sameBytes(const RasterState& a, const RasterState& b) {
    return std::memcmp(&a, &b, sizeof(RasterState)) == 0;
}

bool sameView(const FramebufferView& a, const FramebufferView& b) {
    return a.width == b.width && a.height == b.height && a.color == b.color && a.depth == b.depth &&
           a.stencil == b.stencil;
}

// Writes x, y, z, 1/w and the varyings rounded up to four (kMaxVaryings is a multiple of 4) to
// 16-byte aligned `out`. With `streaming`, non-temporal stores: another core reads them next, so
// there is no use in pulling the lines into this core's cache first (measured: plain stores to the
// recycled chunk cost the producing thread a third of its time). Without worker threads this thread
// reads them back at once, from its cache.
float* appendVertex(const RasterVertex& vertex, int floatsPerVertex, bool streaming, float* out) {
    static_assert(kMaxVaryings % 4 == 0);
#if defined(__SSE2__)
    if (streaming) {
        _mm_stream_ps(out, _mm_setr_ps(vertex.x, vertex.y, vertex.z, vertex.invW));
        for (int i = 0; i + 4 < floatsPerVertex; i += 4)
            _mm_stream_ps(out + 4 + i, _mm_loadu_ps(vertex.varyings + i));
        return out + floatsPerVertex;
    }
#endif
    out[0] = vertex.x;
    out[1] = vertex.y;
    out[2] = vertex.z;
    out[3] = vertex.invW;
    std::copy_n(vertex.varyings, floatsPerVertex - 4, out + 4);
    return out + floatsPerVertex;
}

// Four floats at a time (floatsPerVertex is a multiple of 4): a few vectors, where a call to memmove
// for 16 or 32 bytes cost more than the copy (2-4 % of a lit frame).
const float* readVertex(const float* in, int floatsPerVertex, RasterVertex* vertex) {
    vertex->x = in[0];
    vertex->y = in[1];
    vertex->z = in[2];
    vertex->invW = in[3];
#if defined(__SSE2__)
    for (int i = 0; i + 4 < floatsPerVertex; i += 4)
        _mm_storeu_ps(vertex->varyings + i, _mm_load_ps(in + 4 + i));
#else
    std::copy_n(in + 4, floatsPerVertex - 4, vertex->varyings);
#endif
    return in + floatsPerVertex;
}

// A triangle's corner record (Chunk::CornerRecord) at 16-byte aligned `out`, streamed as appendVertex
// streams. Assembled in a register from the four words: as storeItem found, a 16-byte load of a
// record just stored word by word stalls (half of the producer's queueing time).
float* appendRecord(uint32_t corner0, uint32_t corner1, uint32_t corner2, uint32_t provoking, bool streaming,
                    float* out) {
#if defined(__SSE2__)
    if (streaming) {
        const __m128i words = _mm_setr_epi32(int(corner0), int(corner1), int(corner2), int(provoking));
        _mm_stream_si128(reinterpret_cast<__m128i*>(out), words);
        return out + 4;
    }
#endif
    const uint32_t words[4] = {corner0, corner1, corner2, provoking};
    std::memcpy(out, words, sizeof(words));
    return out + 4;
}

template <class Item> void storeItem(const Item& item, bool streaming, Item* out) {
#if defined(__SSE2__)
    static_assert(sizeof(item) == 16 && offsetof(Item, firstFloat) == 4 && offsetof(Item, groups) == 8);
    if (streaming) {
        // Assembled in a register from the fields: a 16-byte load of the item just stored field by
        // field stalled (store forwarding fails), half of endItem's time on lit_spheres 200k.
        const __m128i bytes = _mm_set_epi64x(
            int64_t(item.groups), int64_t(uint64_t(item.firstFloat) << 32 | uint64_t(item.target)));
        _mm_stream_si128(reinterpret_cast<__m128i*>(out), bytes);
        return;
    }
#endif
    *out = item;
}

void clearRows(const RasterState& state, const FramebufferView& fb, const ClearRequest& request,
               const RowSubset& rows) {
    if (request.color) clearColor(state, fb, request.rgba, rows);
    if (request.depth) clearDepth(state, fb, request.depth24, rows);
    if (request.stencil) clearStencil(state, fb, request.stencilValue, request.stencilWriteMask, rows);
}

// Non-temporal stores are weakly ordered: they must be visible before the chunk is handed over.
void fenceStreamedStores() {
#if defined(__SSE2__)
    _mm_sfence();
#endif
}

} // namespace

TriangleQueue::TriangleQueue() = default;

TriangleQueue::~TriangleQueue() {
    finish();
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    for (std::thread& thread : threads_)
        thread.join();
}

void TriangleQueue::startThreads(int threadCount) {
    if (!groupNextSequence_.empty()) return;
    threadCount = std::clamp(threadCount, 1, 64);
    // The workers wait for the lock until the groups are set up.
    std::lock_guard<std::mutex> lock(mutex_);
    try {
        for (int worker = 1; worker < threadCount; ++worker)
            threads_.emplace_back([this] { workerLoop(); });
    } catch (const std::system_error&) {
        // The system refuses more threads: fewer workers, the same pixels; none, the caller draws alone.
    }
    // Two groups per thread, so that a thread finding its group's work done finds another's. Four per
    // thread drew scattered small triangles slower on two threads (tiny 200k about 15 % and immediate
    // 100k about 10 % longer frames, outlined 50k 3 %, lit_spheres 200k and 1M 1 to 3 %; gears alone
    // a little faster).
    groupCount_ = threads_.empty() ? 1 : std::min(64, 2 * (int(threads_.size()) + 1));
    bandShift_ = bandShiftFor(groupCount_);
    groupNextSequence_.assign(groupCount_, 0);
}

void TriangleQueue::setTarget(const RasterState& state, const FramebufferView& fb, const void* shadingBlock,
                              size_t shadingBlockBytes) {
    targetState_ = &state;
    targetFramebuffer_ = fb;
    targetShadingBlock_ = shadingBlock;
    targetShadingBlockBytes_ = shadingBlock ? shadingBlockBytes : 0;
    shared_ = nullptr;
    // Consecutive draws with the same state (one glDrawElements per mesh, one glBegin per triangle)
    // share one copy.
    targetCopied_ = false;
    if (current_ && current_->targetCount > 0 && targetShadingBlockBytes_ == 0) {
        const Target& last = current_->targets[current_->targetCount - 1];
        targetCopied_ = last.shadingBlock.empty() && sameBytes(last.state, state) && sameView(last.fb, fb);
    }
}

TriangleQueue::Chunk& TriangleQueue::chunkForNextTriangle() {
    if (!current_) {
        std::unique_lock<std::mutex> lock(mutex_);
        if (!spare_.empty()) {
            current_ = std::move(spare_.back());
            spare_.pop_back();
        }
        lock.unlock();
        if (!current_) current_ = std::make_unique<Chunk>();
        current_->clear();
        targetCopied_ = false;
    }
    Chunk& chunk = *current_;
    if (targetCopied_) return chunk;
    forgetSharedVertices(); // a new chunk, or vertices of another layout
    if (chunk.targetCount == chunk.targets.size()) chunk.targets.emplace_back();
    Target& target = chunk.targets[chunk.targetCount++];
    std::memcpy(&target.state, targetState_, sizeof(RasterState));
    target.fb = targetFramebuffer_;
    const auto* block = static_cast<const unsigned char*>(targetShadingBlock_);
    target.shadingBlock.assign(block, block + targetShadingBlockBytes_);
    if (!target.shadingBlock.empty()) target.state.shading.lighting = target.shadingBlock.data();
    target.floatsPerVertex = 4 + (triangleVaryingCount(target.state) + 3) / 4 * 4;
    target.flat = target.state.flatShading;
    target.simple = simpleTriangleTargetOf(target.state, target.fb);
    target.litLanes = usesLitLanes(target.state, target.fb);
    target.line = lineTargetOf(target.state, target.fb);
    targetCopied_ = true;
    return chunk;
}

uint64_t TriangleQueue::groupMaskOf(float yMin, float yMax) const {
    const uint64_t all = groupCount_ == 64 ? ~uint64_t(0) : (uint64_t(1) << groupCount_) - 1;
    if (groupCount_ == 1 || !(yMin >= -1e6f && yMax <= 1e6f)) return all; // NaN: drawTriangle rejects it
    // A row y is covered only where y + 0.5 lies between the snapped vertices: two rows of margin
    // beyond truncation are plenty.
    const int firstBand = std::max(0, int(yMin) - 2) >> bandShift_;
    const int lastBand = std::max(0, int(yMax) + 2) >> bandShift_;
    if (lastBand - firstBand + 1 >= groupCount_) return all;
    uint64_t mask = 0;
    const RowSubset groups{0, groupCount_, bandShift_};
    for (int band = firstBand, group = groups.ownerOfBand(firstBand); band <= lastBand; ++band) {
        mask |= uint64_t(1) << group;
        group = group + 1 == groupCount_ ? 0 : group + 1; // band % groupCount_, one owner lookup per item
    }
    return mask;
}

TriangleQueue::ItemStart TriangleQueue::beginItem() {
    if (groupNextSequence_.empty()) startThreads(1);
    Chunk& chunk = chunkForNextTriangle();
    const Target& target = chunk.targets[chunk.targetCount - 1];
    return {chunk, target.floatsPerVertex, target.flat, chunk.floatCount, !threads_.empty()};
}

// Lines and points stream too, as add() does. When an outlined triangle was three line items, their
// bursts filled the write-combining buffers and plain stores won (outlined 50k, two threads: 42 -> 37
// ms); as one outline item, plain stores stalled the producer on the recycled chunk's lines instead
// (21.9 -> 21.0 ms streamed).
void TriangleQueue::addItem(uint32_t kind, const RasterVertex* const* vertices, int count, float yMin,
                            float yMax) {
    const ItemStart start = beginItem();
    float* out = start.chunk.vertexFloats.get() + start.firstFloat;
    for (int k = 0; k < count; ++k)
        out = appendVertex(*vertices[k], start.floatsPerVertex, start.streaming, out);
    endItem(start.chunk, kind, start.firstFloat, out, yMin, yMax, start.streaming);
}

void TriangleQueue::endItem(Chunk& chunk, uint32_t kind, size_t firstFloat, const float* end, float yMin,
                            float yMax, bool streaming) {
    chunk.floatCount = size_t(end - chunk.vertexFloats.get());
    storeItem({uint32_t(chunk.targetCount - 1) | kind, uint32_t(firstFloat), groupMaskOf(yMin, yMax)},
              streaming, &chunk.items[chunk.itemCount++]);
    if (chunk.full()) submitCurrentChunk();
}

// Written out for three or four vertices (a loop over vertex pointers cost lit_spheres 200k 1.2 % more
// instructions).
void TriangleQueue::add(const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2,
                        const RasterVertex& provoking) {
    const ItemStart start = beginItem();
    float* out = start.chunk.vertexFloats.get() + start.firstFloat;
    out = appendVertex(v0, start.floatsPerVertex, start.streaming, out);
    out = appendVertex(v1, start.floatsPerVertex, start.streaming, out);
    out = appendVertex(v2, start.floatsPerVertex, start.streaming, out);
    if (start.flat) out = appendVertex(provoking, start.floatsPerVertex, start.streaming, out);
    endItem(start.chunk, Chunk::kTriangleItem, start.firstFloat, out, std::min({v0.y, v1.y, v2.y}),
            std::max({v0.y, v1.y, v2.y}), start.streaming);
}

void TriangleQueue::setSharedVertices(const RasterVertex* vertices, size_t count) {
    shared_ = vertices;
    if (sharedPlaces_.size() < count) sharedPlaces_.resize(count);
    forgetSharedVertices();
}

void TriangleQueue::forgetSharedVertices() {
    if (++sharedStampNow_ != 0) return;
    // After 2^32 chunks and batches the stamps come round again: no old one may pass for the new.
    std::fill(sharedPlaces_.begin(), sharedPlaces_.end(), SharedPlace{});
    sharedStampNow_ = 1;
}

uint32_t TriangleQueue::copyShared(const ItemStart& start, int index, float*& out) {
    const uint32_t first = uint32_t(out - start.chunk.vertexFloats.get());
    out = appendVertex(shared_[index], start.floatsPerVertex, start.streaming, out);
    sharedPlaces_[index] = {sharedStampNow_, first};
    return first;
}

// The hot path: a mesh's triangles, each corner copied into the chunk the first time it is named there.
void TriangleQueue::addShared(int i0, int i1, int i2, int provoking) {
    const ItemStart start = beginItem(); // may begin a chunk, which forgets the shared vertices
    float* out = start.chunk.vertexFloats.get() + start.firstFloat;
    const uint32_t corner0 = floatOfShared(start, i0, out);
    const uint32_t corner1 = floatOfShared(start, i1, out);
    const uint32_t corner2 = floatOfShared(start, i2, out);
    const uint32_t provokingFloat = start.flat ? floatOfShared(start, provoking, out) : corner0;
    const size_t recordFloat = size_t(out - start.chunk.vertexFloats.get());
    out = appendRecord(corner0, corner1, corner2, provokingFloat, start.streaming, out);
    const float y0 = shared_[i0].y, y1 = shared_[i1].y, y2 = shared_[i2].y;
    endItem(start.chunk, Chunk::kTriangleItem | Chunk::kShared, recordFloat, out, std::min({y0, y1, y2}),
            std::max({y0, y1, y2}), start.streaming);
}

void TriangleQueue::addLine(const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& provoking,
                            int stippleCounter) {
    const RasterVertex* ends[2] = {&v0, &v1};
    addLineItem(Chunk::kLineItem, ends, 2, provoking, stippleCounter);
}

void TriangleQueue::addOutline(const RasterVertex corner[3], const bool edgeFlags[3],
                               const RasterVertex& provoking, int stippleCounter) {
    uint32_t edges = 0;
    for (int k = 0; k < 3; ++k)
        edges |= uint32_t(edgeFlags[k]) << k;
    if (edges == 0) return;
    const RasterVertex* ends[3] = {&corner[0], &corner[1], &corner[2]};
    addLineItem(Chunk::kLineItem | Chunk::kOutline | edges << Chunk::kOutlineEdgeShift, ends, 3, provoking,
                stippleCounter);
}

void TriangleQueue::addLineItem(uint32_t kind, const RasterVertex* const* ends, int endCount,
                                const RasterVertex& provoking, int stippleCounter) {
    // With stipple on, the counter rides in the x of a vertex slot between the ends and the provoking
    // vertex (drawQueuedLine); without, the slot is left out, and the vertex is not cleared (a
    // microcoded rep stos of its whole size on every line item).
    RasterVertex counter;
    const RasterVertex* vertices[5];
    float yMin = ends[0]->y, yMax = ends[0]->y;
    for (int k = 0; k < endCount; ++k) {
        vertices[k] = ends[k];
        yMin = std::min(yMin, ends[k]->y);
        yMax = std::max(yMax, ends[k]->y);
    }
    int count = endCount;
    if (targetState_->lineStipple) {
        counter = RasterVertex{};
        std::memcpy(&counter.x, &stippleCounter, sizeof(float));
        vertices[count++] = &counter;
    }
    if (targetState_->flatShading) vertices[count++] = &provoking;
    // A wide line reaches half its width beyond its ends across them (a pixel of margin besides).
    const float reach = std::min(targetState_->lineWidth, 1.0e6f) / 2 + 1;
    addItem(kind, vertices, count, yMin - reach, yMax + reach);
}

void TriangleQueue::addPoint(const RasterVertex& v) {
    const RasterVertex* vertices[1] = {&v};
    const float reach = std::min(targetState_->pointSize, 1.0e6f) / 2 + 1;
    addItem(Chunk::kPointItem, vertices, 1, v.y - reach, v.y + reach);
}

void TriangleQueue::addClear(const ClearRequest& request) {
    Chunk& chunk = beginItem().chunk;
    const uint32_t target = uint32_t(chunk.targetCount - 1) | Chunk::kClearItem;
    chunk.items[chunk.itemCount++] = {target, uint32_t(chunk.clears.size()), ~uint64_t(0)}; // every group
    chunk.clears.push_back(request);
    if (chunk.full()) submitCurrentChunk();
}

void TriangleQueue::submitCurrentChunk() {
    if (!current_ || current_->itemCount == 0) return;
    targetCopied_ = false; // the next chunk needs its own copy
    fenceStreamedStores();
    if (threads_.empty()) {
        drawChunk(*current_, 0);
        current_->clear();
        return;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    int group = 0;
    while (inFlight_.size() >= kMaxChunksInFlight)
        if (!drawWaitingChunk(lock, group)) changed_.wait(lock);
    current_->groupsLeft = groupCount_;
    inFlight_.push_back(std::move(current_));
    lock.unlock();
    changed_.notify_all();
}

void TriangleQueue::finish() {
    submitCurrentChunk();
    if (threads_.empty()) return;
    std::unique_lock<std::mutex> lock(mutex_);
    int group = 0;
    while (!inFlight_.empty())
        if (!drawWaitingChunk(lock, group)) changed_.wait(lock);
}

void TriangleQueue::drawChunk(const Chunk& chunk, int group) const {
    const RowSubset rows{group, groupCount_, bandShift_};
    const uint64_t groupBit = uint64_t(1) << group;
    // Shared by the per-pixel lit triangles of one target in a row; flushed before anything else draws.
    std::optional<LitLanesBatch> litLanes;
    const Target* litLanesTarget = nullptr;
    for (size_t i = 0; i < chunk.itemCount; ++i) {
        const Chunk::Item& item = chunk.items[i];
        if (!(item.groups & groupBit)) continue;
        const uint32_t kind = item.target & Chunk::kKindBits;
        const Target& target = chunk.targets[item.target & Chunk::kTargetBits];
        const bool litTriangle = kind == Chunk::kTriangleItem && target.litLanes;
        if (litLanesTarget && (!litTriangle || litLanesTarget != &target)) {
            litLanes.reset(); // written out
            litLanesTarget = nullptr;
        }
        if (litTriangle) {
            if (!litLanesTarget) {
                litLanes.emplace(target.state, target.fb);
                litLanesTarget = &target;
            }
            drawItem(chunk, i, rows, &*litLanes);
        } else if (kind == Chunk::kClearItem) {
            clearRows(target.state, target.fb, chunk.clears[item.firstFloat], rows);
        } else if (kind == Chunk::kTriangleItem && target.simple.usable) {
            i = drawSimpleTriangles(chunk, i, groupBit, rows);
        } else if (kind == Chunk::kLineItem && !target.state.lineStipple) {
            i = drawSolidLineItems(chunk, i, groupBit, rows);
        } else {
            drawItem(chunk, i, rows);
        }
    }
}

int TriangleQueue::runOfTarget(const Chunk& chunk, size_t first, uint64_t groupBit, int most,
                               size_t itemIndex[]) {
    const uint32_t itemTarget = chunk.items[first].target;
    int count = 0;
    for (size_t i = first; i < chunk.itemCount && count < most; ++i) {
        const Chunk::Item& item = chunk.items[i];
        if (!(item.groups & groupBit)) continue;
        if (item.target != itemTarget) break; // another kind of item, or another target
        itemIndex[count++] = i;
    }
    return count;
}

size_t TriangleQueue::drawSimpleTriangles(const Chunk& chunk, size_t first, uint64_t groupBit,
                                          const RowSubset& rows) const {
    // The group's triangles of this target from `first` on, up to a batch of them.
    const Target& target = chunk.targets[chunk.items[first].target & Chunk::kTargetBits];
    const float* corners[kSimpleTriangleBatch][3];
    const float* provoking[kSimpleTriangleBatch];
    size_t itemIndex[kSimpleTriangleBatch];
    const int count = runOfTarget(chunk, first, groupBit, kSimpleTriangleBatch, itemIndex);
    const float* floats = chunk.vertexFloats.get();
    for (int n = 0; n < count; ++n) {
        const Chunk::CornerRecord record = chunk.cornersOf(chunk.items[itemIndex[n]], target.floatsPerVertex);
        for (int k = 0; k < 3; ++k)
            corners[n][k] = floats + record.firstFloat[k];
        provoking[n] = floats + record.firstFloat[3];
    }
    const int drawn = drawSimpleTrianglesEightWide(target.simple, corners, provoking, count, rows);
    if (drawn == count) return itemIndex[count - 1];
    // One the set-up leaves to drawTriangle; the batch's later triangles wait for the next batch.
    drawItem(chunk, itemIndex[drawn], rows);
    return itemIndex[drawn];
}

size_t TriangleQueue::drawSolidLineItems(const Chunk& chunk, size_t first, uint64_t groupBit,
                                         const RowSubset& rows) const {
    // The group's lines (or outlines) of this target from `first` on, their quads set up together.
    constexpr int kMostItems = kLineLanes;
    const Target& target = chunk.targets[chunk.items[first].target & Chunk::kTargetBits];
    const bool outline = chunk.items[first].target & Chunk::kOutline;
    RasterVertex ends[kMostItems][3], provoking[kMostItems];
    SolidLine lines[kMostItems * 3];
    size_t itemIndex[kMostItems];
    const int count = runOfTarget(chunk, first, groupBit, kMostItems, itemIndex);
    int lineCount = 0;
    for (int n = 0; n < count; ++n) {
        const Chunk::Item& item = chunk.items[itemIndex[n]];
        const float* in = chunk.vertexFloats.get() + item.firstFloat;
        for (int k = 0; k < (outline ? 3 : 2); ++k)
            in = readVertex(in, target.floatsPerVertex, &ends[n][k]);
        if (target.flat) readVertex(in, target.floatsPerVertex, &provoking[n]);
        const auto lineFrom = [&](int from, int to) {
            lines[lineCount++] = {&ends[n][from], &ends[n][to], target.flat ? &provoking[n] : &ends[n][from]};
        };
        if (!outline) {
            lineFrom(0, 1);
            continue;
        }
        const uint32_t edges = item.target >> Chunk::kOutlineEdgeShift;
        for (const int from : kOutlineEdgeOrder)
            if ((edges >> from) & 1) lineFrom(from, (from + 1) % 3);
    }
    drawSolidLines(target.state, target.fb, target.line, lines, lineCount, rows);
    return itemIndex[count - 1];
}

void TriangleQueue::drawItem(const Chunk& chunk, size_t itemIndex, const RowSubset& rows,
                             LitLanesBatch* litLanes) const {
    const Chunk::Item& item = chunk.items[itemIndex];
    const Target& target = chunk.targets[item.target & Chunk::kTargetBits];
    const uint32_t kind = item.target & Chunk::kKindBits;
    const float* in = chunk.vertexFloats.get() + item.firstFloat;
    RasterVertex corners[4];
    if (kind == Chunk::kLineItem) {
        drawQueuedLine(target, item.target, in, rows);
    } else if (kind == Chunk::kPointItem) {
        readVertex(in, target.floatsPerVertex, &corners[0]);
        drawPoint(target.state, target.fb, corners[0], rows);
    } else {
        const Chunk::CornerRecord record = chunk.cornersOf(item, target.floatsPerVertex);
        for (int k = 0; k < (target.flat ? 4 : 3); ++k)
            readVertex(chunk.vertexFloats.get() + record.firstFloat[k], target.floatsPerVertex, &corners[k]);
        const RasterVertex& provoking = target.flat ? corners[3] : corners[0];
        drawTriangle(target.state, target.fb, corners[0], corners[1], corners[2], provoking, rows, litLanes);
    }
}

void TriangleQueue::drawQueuedLine(const Target& target, uint32_t itemTarget, const float* in,
                                   const RowSubset& rows) const {
    const bool outline = itemTarget & Chunk::kOutline;
    RasterVertex corners[3], provoking;
    for (int k = 0; k < (outline ? 3 : 2); ++k)
        in = readVertex(in, target.floatsPerVertex, &corners[k]);
    int stippleCounter = 0;
    if (target.state.lineStipple) {
        std::memcpy(&stippleCounter, in, sizeof(int));
        in += target.floatsPerVertex;
    }
    if (target.flat) readVertex(in, target.floatsPerVertex, &provoking);
    if (!outline) {
        drawLine(target.state, target.fb, target.line, corners[0], corners[1],
                 target.flat ? provoking : corners[0], &stippleCounter, rows);
        return;
    }
    const uint32_t edges = itemTarget >> Chunk::kOutlineEdgeShift;
    for (const int from : kOutlineEdgeOrder) {
        if (!((edges >> from) & 1)) continue;
        const RasterVertex& start = corners[from];
        drawLine(target.state, target.fb, target.line, start, corners[(from + 1) % 3],
                 target.flat ? provoking : start, &stippleCounter, rows);
    }
}

bool TriangleQueue::groupHasWork(int group) const {
    return !((busyGroups_ >> group) & 1) &&
           groupNextSequence_[group] < firstInFlightSequence_ + inFlight_.size();
}

bool TriangleQueue::drawWaitingChunk(std::unique_lock<std::mutex>& lock, int& preferredGroup) {
    // Staying with one group keeps its rows of the framebuffer in this thread's cache.
    int group = preferredGroup;
    if (!groupHasWork(group)) {
        group = -1;
        for (int g = 0; g < groupCount_ && group < 0; ++g)
            if (groupHasWork(g)) group = g;
        if (group < 0) return false;
    }
    busyGroups_ |= uint64_t(1) << group;
    Chunk* chunk = inFlight_[groupNextSequence_[group] - firstInFlightSequence_].get();
    lock.unlock();
    drawChunk(*chunk, group);
    lock.lock();
    busyGroups_ &= ~(uint64_t(1) << group);
    ++groupNextSequence_[group];
    --chunk->groupsLeft;
    // Every group goes in order, so chunks are finished by all groups in order too.
    while (!inFlight_.empty() && inFlight_.front()->groupsLeft == 0) {
        spare_.push_back(std::move(inFlight_.front()));
        inFlight_.pop_front();
        ++firstInFlightSequence_;
    }
    preferredGroup = group;
    changed_.notify_all();
    return true;
}

void TriangleQueue::workerLoop() {
    int group = 0;
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stopping_)
        if (!drawWaitingChunk(lock, group)) changed_.wait(lock);
}

} // namespace swgl::raster
