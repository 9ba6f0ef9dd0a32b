// A glBegin/glEnd longer than a block is drawn a block at a time (src/geometry/primitive_stream.h). These
// tests make the block small (SWGL_STREAM_BLOCK, 4..13 vertices, so that the leftovers a split hands on
// take every value each primitive type has, and strips split after an odd and an even triangle count)
// and check that every primitive type, under the states a split could break (flat shading's provoking
// vertex, polygon mode GL_LINE with stipple and GL_POINT with edge flags, culled strips, two-sided
// lighting), draws the bytes glDrawArrays draws with the same vertices in one batch; glDrawArrays of a
// strip, loop, fan or polygon streams the same way and is checked alike. Display lists,
// glMaterial between the vertices and evaluator meshes are checked against a context whose block holds
// the whole primitive. The last tests measure the peak memory of a 5M-point glBegin/glEnd, a 2M-vertex
// glDrawArrays(GL_LINE_STRIP) and a 2M-segment glEvalMesh1.

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr int kSize = 64;

struct Vertex {
    GLfloat position[3];
    GLfloat color[4];
    GLfloat normal[3];
    GLboolean edgeFlag;
};

// A random walk over the window and a little past it (some primitives are clipped), so that primitives
// stay small and most of them show in the image: a primitive drawn wrongly changes pixels.
std::vector<Vertex> randomVertices(int count, uint32_t seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> step(-0.3f, 0.3f), unit(0.0f, 1.0f), signedUnit(-1.0f, 1.0f);
    std::vector<Vertex> vertices(count);
    float x = 0, y = 0;
    for (Vertex& v : vertices) {
        x = std::clamp(x + step(random), -1.1f, 1.1f);
        y = std::clamp(y + step(random), -1.1f, 1.1f);
        v = {{x, y, signedUnit(random) * 0.9f},
             {unit(random), unit(random), unit(random), 1.0f},
             {signedUnit(random), signedUnit(random), 1.0f},
             unit(random) < 0.7f};
    }
    return vertices;
}

// An OSMesa context whose glBegin/glEnd draws its complete primitives each time it holds
// `blockVertices` (0: the default block).
class StreamingContext {
  public:
    explicit StreamingContext(int blockVertices) {
        if (blockVertices > 0) setenv("SWGL_STREAM_BLOCK", std::to_string(blockVertices).c_str(), 1);
        context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
        unsetenv("SWGL_STREAM_BLOCK");
        makeCurrent();
    }
    ~StreamingContext() {
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(context_);
    }
    StreamingContext(const StreamingContext&) = delete;
    StreamingContext& operator=(const StreamingContext&) = delete;

    void makeCurrent() { OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize); }

  private:
    OSMesaContext context_;
    std::vector<uint8_t> buffer_ = std::vector<uint8_t>(size_t(kSize) * kSize * 4);
};

std::vector<uint8_t> readImage() {
    std::vector<uint8_t> pixels(size_t(kSize) * kSize * 4);
    glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    return pixels;
}

int differingPixels(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    int count = 0;
    for (size_t i = 0; i < a.size(); i += 4)
        count += !std::equal(a.begin() + i, a.begin() + i + 4, b.begin() + i);
    return count;
}

void clearBuffers() {
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void drawImmediate(GLenum mode, const std::vector<Vertex>& vertices) {
    glBegin(mode);
    for (const Vertex& v : vertices) {
        glColor4fv(v.color);
        glNormal3fv(v.normal);
        glEdgeFlag(v.edgeFlag);
        glVertex3fv(v.position);
    }
    glEnd();
}

void drawArrays(GLenum mode, const std::vector<Vertex>& vertices) {
    constexpr GLsizei stride = sizeof(Vertex);
    glVertexPointer(3, GL_FLOAT, stride, vertices[0].position);
    glColorPointer(4, GL_FLOAT, stride, vertices[0].color);
    glNormalPointer(GL_FLOAT, stride, vertices[0].normal);
    glEdgeFlagPointer(stride, &vertices[0].edgeFlag);
    for (GLenum array : {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_EDGE_FLAG_ARRAY})
        glEnableClientState(array);
    glDrawArrays(mode, 0, GLsizei(vertices.size()));
    for (GLenum array : {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_EDGE_FLAG_ARRAY})
        glDisableClientState(array);
}

// The states a split must carry a primitive's progress through, each on top of a depth test.
struct StateSetup {
    const char* name;
    void (*apply)();
};

void stippleLines() {
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x3F19); // uneven runs, so an offset stipple position shows
}

const StateSetup kSetups[] = {
    {"smooth", [] {}},
    {"flat", [] { glShadeModel(GL_FLAT); }},
    {"outlined_stippled_flat",
     [] {
         glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
         stippleLines();
         glShadeModel(GL_FLAT);
     }},
    {"dotted", [] { glPolygonMode(GL_FRONT_AND_BACK, GL_POINT); }},
    {"culled_back_cw",
     [] {
         glEnable(GL_CULL_FACE);
         glCullFace(GL_BACK);
         glFrontFace(GL_CW);
     }},
    {"two_sided_lit_back_outlined",
     [] {
         glEnable(GL_LIGHTING);
         glEnable(GL_LIGHT0);
         glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
         const GLfloat front[] = {0.9f, 0.3f, 0.1f, 1.0f}, back[] = {0.1f, 0.4f, 0.9f, 1.0f};
         glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
         glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
         glPolygonMode(GL_BACK, GL_LINE);
         stippleLines();
     }},
};

constexpr GLenum kPrimitiveTypes[] = {GL_POINTS,     GL_LINES,          GL_LINE_LOOP,    GL_LINE_STRIP,
                                      GL_TRIANGLES,  GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,
                                      GL_QUAD_STRIP, GL_POLYGON};

// Vertex counts several blocks long, each primitive type's incomplete trailing primitive of every size.
std::vector<int> countsFor(int blockVertices) {
    return {5 * blockVertices, 5 * blockVertices + 1, 5 * blockVertices + 2, 5 * blockVertices + 3};
}

// A block longer than every primitive these tests draw: the one-batch reference.
constexpr int kWholeBlock = 1 << 30;

// A context of `blockVertices` with the depth test and `setup`'s state.
std::unique_ptr<StreamingContext> preparedContext(int blockVertices, const StateSetup& setup) {
    auto context = std::make_unique<StreamingContext>(blockVertices);
    glEnable(GL_DEPTH_TEST);
    setup.apply();
    return context;
}

std::vector<uint8_t> imageOf(StreamingContext& context, void (*draw)(GLenum, const std::vector<Vertex>&),
                             GLenum mode, const std::vector<Vertex>& vertices) {
    context.makeCurrent();
    clearBuffers();
    draw(mode, vertices);
    return readImage();
}

// glBegin/glEnd and glDrawArrays (strips, loops, fans and polygons stream too) split into blocks,
// against glDrawArrays in one batch.
TEST(StreamedBeginEnd, EveryPrimitiveTypeSplitAtEveryResidueDrawsTheBytesOfOneBatch) {
    for (int block = 4; block <= 13; ++block) {
        for (const StateSetup& setup : kSetups) {
            const auto whole = preparedContext(kWholeBlock, setup), split = preparedContext(block, setup);
            for (GLenum mode : kPrimitiveTypes)
                for (int count : countsFor(block)) {
                    const std::vector<Vertex> vertices = randomVertices(count, 1000 * block + count);
                    const std::vector<uint8_t> reference = imageOf(*whole, drawArrays, mode, vertices);
                    const auto where = [&](const char* path) {
                        return std::string(setup.name) + ", mode " + std::to_string(mode) + ", block " +
                               std::to_string(block) + ", " + std::to_string(count) + " vertices, " + path;
                    };
                    EXPECT_EQ(differingPixels(imageOf(*split, drawImmediate, mode, vertices), reference), 0)
                        << where("glBegin/glEnd");
                    EXPECT_EQ(differingPixels(imageOf(*split, drawArrays, mode, vertices), reference), 0)
                        << where("glDrawArrays");
                }
        }
    }
}

// GL_FEEDBACK and GL_SELECT record a split primitive a piece at a time too: the tokens, vertices and
// hit depths are those of one batch (no GL_LINE_RESET_TOKEN at a split, no polygon edge lost), in
// every polygon mode.
std::vector<GLfloat> feedbackOf(StreamingContext& context, GLenum mode, const std::vector<Vertex>& vertices,
                                const StateSetup& setup) {
    context.makeCurrent();
    setup.apply();
    std::vector<GLfloat> buffer(1 << 16, -1.0f);
    glFeedbackBuffer(GLsizei(buffer.size()), GL_3D_COLOR, buffer.data());
    glRenderMode(GL_FEEDBACK);
    drawImmediate(mode, vertices);
    const GLint used = glRenderMode(GL_RENDER);
    buffer.resize(used < 0 ? buffer.size() : size_t(used));
    return buffer;
}

std::vector<GLuint> selectionOf(StreamingContext& context, GLenum mode, const std::vector<Vertex>& vertices) {
    context.makeCurrent();
    std::vector<GLuint> buffer(64, 0);
    glSelectBuffer(GLsizei(buffer.size()), buffer.data());
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(7);
    drawImmediate(mode, vertices);
    glRenderMode(GL_RENDER);
    return buffer;
}

TEST(StreamedBeginEnd, FeedbackAndSelectionOfASplitPrimitiveAreThoseOfOneBatch) {
    constexpr int kBlock = 5;
    for (const StateSetup& setup : kSetups) {
        const auto whole = std::make_unique<StreamingContext>(kWholeBlock);
        const auto split = std::make_unique<StreamingContext>(kBlock);
        for (GLenum mode : kPrimitiveTypes)
            for (int count : countsFor(kBlock)) {
                const std::vector<Vertex> vertices = randomVertices(count, 77 * count + mode);
                EXPECT_EQ(feedbackOf(*split, mode, vertices, setup),
                          feedbackOf(*whole, mode, vertices, setup))
                    << setup.name << ", mode " << mode << ", " << count << " vertices";
                EXPECT_EQ(selectionOf(*split, mode, vertices), selectionOf(*whole, mode, vertices))
                    << setup.name << ", mode " << mode << ", " << count << " vertices";
            }
    }
}

// The default block: a primitive of 20000 vertices is drawn in five pieces.
TEST(StreamedBeginEnd, LongPrimitivesInTheDefaultBlockDrawTheBytesOfOneBatch) {
    const StateSetup stippled{"stippled", stippleLines};
    const auto whole = preparedContext(kWholeBlock, stippled), split = preparedContext(0, stippled);
    for (GLenum mode : {GL_LINE_STRIP, GL_TRIANGLE_STRIP, GL_POLYGON, GL_QUADS}) {
        const std::vector<Vertex> vertices = randomVertices(20001, 7);
        const std::vector<uint8_t> reference = imageOf(*whole, drawArrays, mode, vertices);
        EXPECT_EQ(differingPixels(imageOf(*split, drawImmediate, mode, vertices), reference), 0)
            << "mode " << mode;
        EXPECT_EQ(differingPixels(imageOf(*split, drawArrays, mode, vertices), reference), 0)
            << "mode " << mode;
    }
}

// glArrayElement between glBegin and glEnd feeds the same streamed batch as glVertex.
TEST(StreamedBeginEnd, ArrayElementsSplitDrawTheBytesOfOneBatch) {
    const StateSetup& outlined = kSetups[2];
    for (int block = 4; block <= 7; ++block) {
        const auto whole = preparedContext(kWholeBlock, outlined), split = preparedContext(block, outlined);
        for (GLenum mode : kPrimitiveTypes) {
            const std::vector<Vertex> vertices = randomVertices(6 * block + 2, 77 + mode);
            const std::vector<uint8_t> reference = imageOf(*whole, drawArrays, mode, vertices);
            split->makeCurrent();
            clearBuffers();
            constexpr GLsizei stride = sizeof(Vertex);
            glVertexPointer(3, GL_FLOAT, stride, vertices[0].position);
            glColorPointer(4, GL_FLOAT, stride, vertices[0].color);
            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_COLOR_ARRAY);
            glBegin(mode);
            for (size_t i = 0; i < vertices.size(); ++i) {
                glEdgeFlag(vertices[i].edgeFlag);
                glArrayElement(GLint(i));
            }
            glEnd();
            glDisableClientState(GL_VERTEX_ARRAY);
            glDisableClientState(GL_COLOR_ARRAY);
            EXPECT_EQ(differingPixels(readImage(), reference), 0) << "mode " << mode << ", block " << block;
        }
    }
}

// Draws `drawSplit()` in a context of small blocks and `drawWhole()` in one whose block holds the whole
// primitive, expecting the same image.
template <class Setup, class DrawSplit, class DrawWhole>
void expectSameImages(int block, Setup setup, DrawSplit drawSplit, DrawWhole drawWhole) {
    std::vector<uint8_t> images[2];
    for (int k = 0; k < 2; ++k) {
        StreamingContext context(k == 0 ? block : kWholeBlock);
        glEnable(GL_DEPTH_TEST);
        setup();
        clearBuffers();
        k == 0 ? drawSplit() : drawWhole();
        images[k] = readImage();
    }
    EXPECT_EQ(differingPixels(images[0], images[1]), 0) << "block " << block;
}

template <class Setup, class Draw> void expectSplitDrawsAsWhole(int block, Setup setup, Draw draw) {
    expectSameImages(block, setup, draw, draw);
}

// A list of a glBegin/glEnd and a glDrawArrays (its vertices read at compile time), split, against the
// same calls made directly in one batch each.
TEST(StreamedBeginEnd, DisplayListsPlayThroughTheSplitWithTheBytesOfOneBatch) {
    for (int block = 4; block <= 7; ++block)
        for (GLenum mode : kPrimitiveTypes) {
            const std::vector<Vertex> immediate = randomVertices(6 * block + 1, mode),
                                      arrays = randomVertices(5 * block + 2, mode + 100);
            const auto drawBoth = [&] {
                drawImmediate(mode, immediate);
                drawArrays(mode, arrays);
            };
            const auto drawFromList = [&] {
                const GLuint list = glGenLists(1);
                glNewList(list, GL_COMPILE);
                drawBoth();
                glEndList();
                glCallList(list);
                glDeleteLists(list, 1);
            };
            expectSameImages(
                block, [] { glShadeModel(GL_FLAT); }, drawFromList, drawBoth);
        }
}

// glMaterial between the vertices: each vertex keeps the material current when it was given, on
// whichever side of a split it falls.
TEST(StreamedBeginEnd, MaterialChangesBetweenVerticesSurviveTheSplit) {
    const auto lit = [] {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
    };
    for (int block = 4; block <= 9; ++block)
        for (GLenum mode : {GL_POINTS, GL_TRIANGLE_STRIP, GL_POLYGON, GL_QUADS})
            expectSplitDrawsAsWhole(block, lit, [&] {
                const std::vector<Vertex> vertices = randomVertices(8 * block, block);
                glBegin(mode);
                for (size_t i = 0; i < vertices.size(); ++i) {
                    if (i % 3 == 0)
                        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, vertices[i].color);
                    glNormal3fv(vertices[i].normal);
                    glVertex3fv(vertices[i].position);
                }
                glEnd();
            });
}

// Evaluator meshes generate into the same streamed batch: curves and surfaces longer than a block.
TEST(StreamedBeginEnd, EvaluatorMeshesSplitDrawTheBytesOfOneBatch) {
    const GLfloat curve[] = {-0.9f, -0.8f, 0, 0.2f, 1.9f, 0.5f, 0.5f, -2.0f, -0.5f, 0.9f, 0.7f, 0};
    const GLfloat surface[] = {-0.8f, -0.8f, 0,    0, -0.9f, 0.3f, 0.8f, -0.7f, 0,    -0.9f, 0,    0.3f, 0, 0,
                               0.9f,  0.9f,  0.1f, 0, -0.7f, 0.8f, 0,    0,     0.9f, 0.3f,  0.8f, 0.7f, 0};
    const auto maps = [&] {
        glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, curve);
        glEnable(GL_MAP1_VERTEX_3);
        glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 3, 0, 1, 9, 3, surface);
        glEnable(GL_MAP2_VERTEX_3);
        stippleLines();
    };
    for (int block = 4; block <= 7; ++block) {
        expectSplitDrawsAsWhole(block, maps, [] {
            glMapGrid1f(97, 0, 1);
            glEvalMesh1(GL_LINE, 0, 97);
            glEvalMesh1(GL_POINT, 0, 97);
        });
        expectSplitDrawsAsWhole(block, maps, [] {
            glMapGrid2f(23, 0, 1, 9, 0, 1);
            glColor3f(0.2f, 0.8f, 0.4f);
            glEvalMesh2(GL_FILL, 0, 23, 0, 9);
            glColor3f(0.9f, 0.1f, 0.4f);
            glEvalMesh2(GL_LINE, 0, 23, 0, 9);
        });
    }
}

// Peak resident memory, in KiB, the kernel recorded for this process.
long peakResidentKiB() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
    return -1;
}

// In a child process, so that nothing this process did before counts: how far the peak resident
// memory rises while `draw()` runs (after a small glBegin/glEnd has set up threads, queue and batch), in
// KiB.
template <class Draw> long peakGrowthKiB(Draw draw) {
    int result[2];
    if (pipe(result) != 0) return -1;
    const pid_t child = fork();
    if (child == 0) {
        long growth = -1;
        {
            StreamingContext context(0);
            drawImmediate(GL_POINTS, randomVertices(10000, 1));
            glFinish();
            // Resets VmHWM to the present size where the kernel allows; otherwise it is the peak so far.
            std::ofstream("/proc/self/clear_refs") << "5";
            const long before = peakResidentKiB();
            draw();
            glFinish();
            growth = peakResidentKiB() - before;
        }
        (void)!write(result[1], &growth, sizeof growth);
        _exit(0);
    }
    long growth = -1;
    close(result[1]);
    if (read(result[0], &growth, sizeof growth) != sizeof growth) growth = -1;
    close(result[0]);
    waitpid(child, nullptr, 0);
    return growth;
}

TEST(StreamedBeginEnd, FiveMillionPointsInOneBeginEndStayWithinSixtyFourMegabytes) {
    const long growthKiB = peakGrowthKiB([] {
        glBegin(GL_POINTS);
        for (int i = 0; i < 5'000'000; ++i) {
            glColor3f(float(i % 7) / 7, float(i % 11) / 11, 0.5f);
            glVertex2f(float(i % 1999) / 1000 - 1, float(i % 1997) / 1000 - 1);
        }
        glEnd();
    });
    ASSERT_GE(growthKiB, 0);
    EXPECT_LT(growthKiB, 64 * 1024) << "peak resident memory rose by " << growthKiB / 1024 << " MiB";
}

TEST(StreamedBeginEnd, AGlDrawArraysLineStripOfTwoMillionVerticesStaysWithinSixtyFourMegabytes) {
    // Made before the measurement starts: the program's own 16 MB do not count.
    std::vector<GLfloat> positions(2 * 2'000'000);
    for (size_t i = 0; i < positions.size(); ++i)
        positions[i] = float(i % 1999) / 1000 - 1;
    const long growthKiB = peakGrowthKiB([&] {
        glVertexPointer(2, GL_FLOAT, 0, positions.data());
        glEnableClientState(GL_VERTEX_ARRAY);
        glDrawArrays(GL_LINE_STRIP, 0, 2'000'000);
    });
    ASSERT_GE(growthKiB, 0);
    EXPECT_LT(growthKiB, 64 * 1024) << "peak resident memory rose by " << growthKiB / 1024 << " MiB";
}

TEST(StreamedBeginEnd, AnEvaluatorCurveOfTwoMillionSegmentsStaysWithinSixtyFourMegabytes) {
    const long growthKiB = peakGrowthKiB([] {
        const GLfloat curve[] = {-0.9f, -0.8f, 0, 0.2f, 1.9f, 0, 0.5f, -2.0f, 0, 0.9f, 0.7f, 0};
        glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, curve);
        glEnable(GL_MAP1_VERTEX_3);
        glMapGrid1f(2'000'000, 0, 1);
        glEvalMesh1(GL_LINE, 0, 2'000'000);
    });
    ASSERT_GE(growthKiB, 0);
    EXPECT_LT(growthKiB, 64 * 1024) << "peak resident memory rose by " << growthKiB / 1024 << " MiB";
}

} // namespace
