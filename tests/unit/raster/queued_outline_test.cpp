// TriangleQueue::addOutline queues a triangle's edges as one item; drawn, they must give the bytes of
// the same edges queued one addLine at a time, in the same order (2-0, 0-1, 1-2), the stipple counter
// running on from edge to edge.

#include "raster/parallel_raster.h"
#include "test_framebuffer.h"

#include <gtest/gtest.h>

#include <random>

namespace swgl::raster {
namespace {

using test::TestFramebuffer;

constexpr int kSide = 48;

struct Outline {
    RasterVertex corner[3];
    bool edgeFlags[3];
    RasterVertex provoking;
};

Outline randomOutline(std::mt19937& random) {
    std::uniform_real_distribution<float> position(-4.0f, float(kSide) + 4.0f), unit(0.0f, 1.0f);
    Outline outline;
    for (RasterVertex* v : {&outline.corner[0], &outline.corner[1], &outline.corner[2], &outline.provoking})
        *v = test::vertex(position(random), position(random), unit(random), unit(random), unit(random),
                          unit(random), 1.0f);
    for (bool& flag : outline.edgeFlags)
        flag = random() % 4 != 0;
    return outline;
}

// The outlines drawn through the queue on `threads` threads, as outline items or as lines.
std::vector<uint8_t> drawOutlines(const RasterState& state, const std::vector<Outline>& outlines, int threads,
                                  bool asOutlines) {
    TestFramebuffer fb(kSide, kSide);
    TriangleQueue queue;
    queue.startThreads(threads);
    queue.setTarget(state, fb.view(), nullptr, 0);
    int stippleCounter = 0;
    for (const Outline& outline : outlines) {
        if (asOutlines)
            queue.addOutline(outline.corner, outline.edgeFlags, outline.provoking, stippleCounter);
        for (const int from : {2, 0, 1}) {
            if (!outline.edgeFlags[from]) continue;
            const RasterVertex& a = outline.corner[from];
            const RasterVertex& b = outline.corner[(from + 1) % 3];
            if (!asOutlines) queue.addLine(a, b, outline.provoking, stippleCounter);
            stippleCounter += lineStippleAdvance(state, a, b);
        }
    }
    queue.finish();
    return fb.colorAndDepthBytes();
}

TEST(QueuedOutline, DrawsWhatItsLinesDraw) {
    std::mt19937 random(77);
    for (int trial = 0; trial < 60; ++trial) {
        RasterState state;
        state.depthTest = true;
        state.depthFunc = random() % 2 ? CompareFunc::Always : CompareFunc::LessEqual; // later edges win ties
        state.depthWrite = true;
        state.flatShading = random() % 3 == 0;
        state.lineWidth = float(1 + random() % 3);
        state.lineStipple = random() % 2 == 0;
        state.lineStippleFactor = 1 + int(random() % 3);
        state.lineStipplePattern = uint16_t(random());
        state.blend.enabled = random() % 3 == 0; // the generic fragment path too
        std::vector<Outline> outlines;
        for (int i = 0; i < 40; ++i)
            outlines.push_back(randomOutline(random));
        const std::vector<uint8_t> lines = drawOutlines(state, outlines, 1, false);
        ASSERT_EQ(drawOutlines(state, outlines, 1, true), lines) << "trial " << trial;
        ASSERT_EQ(drawOutlines(state, outlines, 3, true), lines) << "trial " << trial;
    }
}

// Plain lines (unstippled, so the queue sets their quads up four at a time) against drawLine one line
// at a time, straight into the framebuffer.
TEST(QueuedLines, DrawWhatDrawLineDraws) {
    std::mt19937 random(78);
    for (int trial = 0; trial < 40; ++trial) {
        RasterState state;
        state.depthTest = true;
        state.depthFunc = random() % 2 ? CompareFunc::Always : CompareFunc::LessEqual;
        state.depthWrite = true;
        state.flatShading = random() % 3 == 0;
        state.lineWidth = float(1 + random() % 3);
        state.blend.enabled = random() % 3 == 0; // the generic fragment path too
        std::vector<Outline> lines;              // corner 0 to corner 1, coloured by provoking when flat
        for (int i = 0; i < 60; ++i)
            lines.push_back(randomOutline(random));
        TestFramebuffer direct(kSide, kSide);
        for (const Outline& line : lines)
            drawLine(state, direct.view(), line.corner[0], line.corner[1], line.provoking);
        for (const int threads : {1, 3}) {
            TestFramebuffer queued(kSide, kSide);
            TriangleQueue queue;
            queue.startThreads(threads);
            queue.setTarget(state, queued.view(), nullptr, 0);
            for (const Outline& line : lines)
                queue.addLine(line.corner[0], line.corner[1], line.provoking, 0);
            queue.finish();
            ASSERT_EQ(queued.colorAndDepthBytes(), direct.colorAndDepthBytes())
                << "trial " << trial << ", " << threads << " threads";
        }
    }
}

} // namespace
} // namespace swgl::raster
