// TriangleQueue::addShared queues a triangle by the numbers of its vertices, copying a vertex into a
// chunk once for every triangle there that names it; drawn, the triangles must give the bytes of the
// same triangles queued with copies of their vertices (add), across chunk boundaries (a chunk holds
// 1024 items), a change of shared vertices, other items in between, flat shading and both fragment
// paths, on one thread and three.

#include "raster/parallel_raster.h"
#include "test_framebuffer.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace swgl::raster {
namespace {

using test::TestFramebuffer;

constexpr int kSide = 64;

std::vector<RasterVertex> randomVertices(std::mt19937& random, int count) {
    std::uniform_real_distribution<float> position(-4.0f, float(kSide) + 4.0f), unit(0.0f, 1.0f);
    std::vector<RasterVertex> vertices;
    for (int i = 0; i < count; ++i)
        vertices.push_back(test::vertex(position(random), position(random), unit(random), unit(random),
                                        unit(random), unit(random), unit(random)));
    return vertices;
}

struct Triangle {
    int pool; // which vertex pool its numbers refer to
    int corner[3];
    int provoking;
};

// The triangles drawn through the queue on `threads` threads, by number or as copies; every 97th a
// line between two of its corners besides (an item of another kind in between).
std::vector<uint8_t> drawTriangles(const RasterState& state, const std::vector<RasterVertex> (&pools)[2],
                                   const std::vector<Triangle>& triangles, int threads, bool shared) {
    TestFramebuffer fb(kSide, kSide);
    TriangleQueue queue;
    queue.startThreads(threads);
    queue.setTarget(state, fb.view(), nullptr, 0);
    int currentPool = -1;
    for (size_t i = 0; i < triangles.size(); ++i) {
        const Triangle& triangle = triangles[i];
        const std::vector<RasterVertex>& pool = pools[triangle.pool];
        if (shared && triangle.pool != currentPool) queue.setSharedVertices(pool.data(), pool.size());
        currentPool = triangle.pool;
        const int* corner = triangle.corner;
        if (shared)
            queue.addShared(corner[0], corner[1], corner[2], triangle.provoking);
        else
            queue.add(pool[corner[0]], pool[corner[1]], pool[corner[2]], pool[triangle.provoking]);
        if (i % 97 == 0) queue.addLine(pool[corner[0]], pool[corner[1]], pool[triangle.provoking], 0);
    }
    queue.finish();
    return fb.colorAndDepthBytes();
}

TEST(QueuedShared, DrawsWhatCopiesDraw) {
    std::mt19937 random(2026);
    for (int trial = 0; trial < 12; ++trial) {
        RasterState state;
        state.depthTest = true;
        state.depthFunc = CompareFunc::Less;
        state.depthWrite = true;
        state.flatShading = trial % 3 == 0;
        state.blend.enabled = trial % 4 == 1; // the generic fragment path too
        const std::vector<RasterVertex> pools[2] = {randomVertices(random, 200), randomVertices(random, 50)};
        std::vector<Triangle> triangles;
        int pool = 0;
        for (int i = 0; i < 2500; ++i) {
            if (random() % 500 == 0) pool = 1 - pool;
            std::uniform_int_distribution<int> number(0, int(pools[pool].size()) - 1);
            triangles.push_back({pool, {number(random), number(random), number(random)}, number(random)});
        }
        const std::vector<uint8_t> copies = drawTriangles(state, pools, triangles, 1, false);
        ASSERT_EQ(drawTriangles(state, pools, triangles, 1, true), copies) << "trial " << trial;
        ASSERT_EQ(drawTriangles(state, pools, triangles, 3, true), copies) << "trial " << trial;
    }
}

} // namespace
} // namespace swgl::raster
