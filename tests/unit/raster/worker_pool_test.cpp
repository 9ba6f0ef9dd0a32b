// WorkerPool::forEachBlock (raster/parallel_raster.h): every index of the range done exactly once, in
// blocks no larger than asked, with any number of threads, and the pool usable again at once.
#include "raster/parallel_raster.h"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <vector>

namespace swgl::raster {
namespace {

TEST(WorkerPool, EveryIndexOnceInBlocksOfTheSize) {
    for (int threads : {1, 2, 3, 5}) {
        WorkerPool pool(threads);
        for (int count : {0, 1, 7, 1000, 4097}) {
            for (int blockSize : {1, 16, 1024, 5000}) {
                std::unique_ptr<std::atomic<int>[]> visits(new std::atomic<int>[size_t(count) + 1]);
                for (int i = 0; i <= count; ++i)
                    visits[i] = 0;
                std::atomic<bool> oversized{false};
                pool.forEachBlock(count, blockSize, [&](int begin, int end) {
                    if (end - begin > blockSize || begin >= end) oversized = true;
                    for (int i = begin; i < end; ++i)
                        ++visits[i];
                });
                EXPECT_FALSE(oversized) << threads << " threads, " << count << " by " << blockSize;
                for (int i = 0; i < count; ++i)
                    ASSERT_EQ(visits[i].load(), 1) << threads << " threads, index " << i << " of " << count;
                EXPECT_EQ(visits[count].load(), 0);
            }
        }
    }
}

// Many short jobs one after another: a thread that wakes late for one job must not take part in the
// next one's blocks with the old job, nor keep the caller waiting.
TEST(WorkerPool, BackToBackJobs) {
    WorkerPool pool(4);
    std::vector<int> out(64);
    for (int round = 0; round < 2000; ++round) {
        pool.forEachBlock(int(out.size()), 4, [&](int begin, int end) {
            for (int i = begin; i < end; ++i)
                out[size_t(i)] = round;
        });
        for (int value : out)
            ASSERT_EQ(value, round);
    }
}

} // namespace
} // namespace swgl::raster
