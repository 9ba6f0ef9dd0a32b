// Filled triangles stay queued after the draw call (raster::TriangleQueue) and are drawn by several
// threads. These tests check that nothing can tell: whatever reads or writes pixels sees every earlier
// triangle, drawn with the state of its own draw call, in GL's order.

#include "gl_context_fixture.h"

#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <random>
#include <thread>
#include <vector>

namespace swgl::test {
namespace {

constexpr int kSize = 64; // two bands of 32 rows with three threads (twelve groups: bandShiftFor)

class QueuedDrawingTest : public SquareGlContextTest<kSize> {
  protected:
    void SetUp() override {
        // Three threads share the rows (read when the context draws first).
        setenv("SWGL_THREADS", "3", 1);
        SquareGlContextTest::SetUp();
        glMatrixMode(GL_PROJECTION);
        glOrtho(0, kSize, 0, kSize, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    void TearDown() override {
        SquareGlContextTest::TearDown();
        unsetenv("SWGL_THREADS");
    }

    std::array<uint8_t, 4> pixelAt(int x, int y) {
        std::array<uint8_t, 4> rgba{};
        glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        return rgba;
    }
};

void fillRect(float x0, float y0, float x1, float y1) {
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

// One-row strips over every row, many times over (several queue chunks); the last strip of each row
// wins. Its colour says which strip it was.
constexpr int kStrips = 3000;
std::array<uint8_t, 4> stripColor(int strip) {
    return {uint8_t(strip % 251), uint8_t(strip / 251), 7, 255};
}
void drawStrips() {
    for (int strip = 0; strip < kStrips; ++strip) {
        const std::array<uint8_t, 4> c = stripColor(strip);
        glColor4ub(c[0], c[1], c[2], c[3]);
        const int row = strip % kSize;
        fillRect(0, float(row), kSize, float(row + 1));
    }
}
std::array<uint8_t, 4> lastStripColorOfRow(int row) {
    int last = row;
    while (last + kSize < kStrips)
        last += kSize;
    return stripColor(last);
}

TEST_F(QueuedDrawingTest, ReadPixelsSeesEveryEarlierTriangleWithoutFinish) {
    drawStrips();
    for (int row = 0; row < kSize; row += 7) {
        EXPECT_EQ(pixelAt(0, row), lastStripColorOfRow(row)) << "row " << row;
        EXPECT_EQ(pixelAt(kSize - 1, row), lastStripColorOfRow(row)) << "row " << row;
    }
}

TEST_F(QueuedDrawingTest, ClearComesAfterTheQueuedTriangles) {
    drawStrips();
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    for (int row = 0; row < kSize; row += 5)
        EXPECT_EQ(pixelAt(kSize / 2, row), (std::array<uint8_t, 4>{0, 0, 255, 255})) << "row " << row;
}

TEST_F(QueuedDrawingTest, FlushPutsThemIntoTheUserBuffer) {
    drawStrips();
    glFlush();
    for (int row = 0; row < kSize; row += 9) {
        const uint8_t* pixel = &buffer_[size_t(row * kSize + 3) * 4]; // OSMesa rows are bottom-up
        EXPECT_EQ((std::array<uint8_t, 4>{pixel[0], pixel[1], pixel[2], pixel[3]}), lastStripColorOfRow(row));
    }
}

TEST_F(QueuedDrawingTest, CopyPixelsCopiesWhatWasJustDrawn) {
    drawStrips();
    glRasterPos2i(32, 0);
    glCopyPixels(0, 0, 8, kSize, GL_COLOR);
    for (int row = 0; row < kSize; row += 6)
        EXPECT_EQ(pixelAt(35, row), lastStripColorOfRow(row)) << "row " << row;
}

// Each queued draw keeps its own state: blending on for one, depth func and masks changed between.
TEST_F(QueuedDrawingTest, EachDrawKeepsTheStateItWasMadeWith) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3ub(200, 0, 0);
    for (int i = 0; i < 2000; ++i) // many triangles, so later draws share chunks with these
        fillRect(0, 0, kSize, kSize);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glDepthFunc(GL_ALWAYS);
    glColor3ub(0, 50, 0);
    fillRect(0, 0, kSize / 2, kSize); // left: red + green
    glDisable(GL_BLEND);
    glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_TRUE);
    glColor3ub(0, 0, 90);
    fillRect(kSize / 2, 0, kSize, kSize); // right: only blue written over red
    EXPECT_EQ(pixelAt(5, 40), (std::array<uint8_t, 4>{200, 50, 0, 255}));
    EXPECT_EQ(pixelAt(50, 20), (std::array<uint8_t, 4>{200, 0, 90, 255}));
}

// A texture changed after a textured draw does not reach that draw's pixels.
TEST_F(QueuedDrawingTest, TextureChangedAfterADrawLeavesThatDraw) {
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    const uint8_t red[4] = {255, 0, 0, 255}, green[4] = {0, 255, 0, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    fillRect(0, 0, kSize / 2, kSize);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, green);
    fillRect(kSize / 2, 0, kSize, kSize);
    EXPECT_EQ(pixelAt(10, 30), (std::array<uint8_t, 4>{255, 0, 0, 255}));
    EXPECT_EQ(pixelAt(50, 30), (std::array<uint8_t, 4>{0, 255, 0, 255}));
    glDeleteTextures(1, &texture);
}

// Queued triangles read their texels in place: a texture given new storage (glTexImage2D of another
// size) or deleted after a draw, its memory reused by a new texture, does not reach that draw's pixels.
TEST_F(QueuedDrawingTest, TextureReplacedOrDeletedAfterADrawLeavesThatDraw) {
    const auto makeTexture = [](int side, const uint8_t rgba[4]) {
        std::vector<uint8_t> texels(size_t(side) * side * 4);
        for (size_t i = 0; i < texels.size(); ++i)
            texels[i] = rgba[i % 4];
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, side, side, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    };
    const uint8_t red[4] = {255, 0, 0, 255}, green[4] = {0, 255, 0, 255}, blue[4] = {0, 0, 255, 255};
    GLuint first = 0;
    glGenTextures(1, &first);
    glBindTexture(GL_TEXTURE_2D, first);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    makeTexture(64, red);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    fillRect(0, 0, kSize / 4, kSize);
    makeTexture(2, green); // new storage
    fillRect(kSize / 4, 0, kSize / 2, kSize);
    glDeleteTextures(1, &first);
    GLuint second = 0;
    glGenTextures(1, &second);
    glBindTexture(GL_TEXTURE_2D, second);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    makeTexture(64, blue);
    fillRect(kSize / 2, 0, kSize, kSize);
    EXPECT_EQ(pixelAt(5, 30), (std::array<uint8_t, 4>{255, 0, 0, 255}));
    EXPECT_EQ(pixelAt(20, 30), (std::array<uint8_t, 4>{0, 255, 0, 255}));
    EXPECT_EQ(pixelAt(50, 30), (std::array<uint8_t, 4>{0, 0, 255, 255}));
    glDeleteTextures(1, &second);
}

// Per-pixel lighting reads its lights while the queue draws: a light changed after a draw does not
// reach that draw's pixels.
TEST_F(QueuedDrawingTest, LightChangedAfterAPerPixelLitDrawLeavesThatDraw) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_PHONG_WIN);
    const float white[4] = {1, 1, 1, 1}, noAmbient[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, noAmbient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, white);
    const float redLight[4] = {1, 0, 0, 1}, blueLight[4] = {0, 0, 1, 1};
    const float overhead[4] = {0, 0, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, overhead);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, redLight);
    glNormal3f(0, 0, 1);
    fillRect(0, 0, kSize / 2, kSize);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, blueLight);
    fillRect(kSize / 2, 0, kSize, kSize);
    EXPECT_EQ(pixelAt(10, 30), (std::array<uint8_t, 4>{255, 0, 0, 255}));
    EXPECT_EQ(pixelAt(50, 30), (std::array<uint8_t, 4>{0, 0, 255, 255}));
}

// Destroying a context with triangles still queued (no glFinish) is safe, and a new one works.
TEST_F(QueuedDrawingTest, DestroyingTheContextWithQueuedTrianglesIsSafe) {
    drawStrips();
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(context_, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// Random triangles with the state changed at random between draws (blending, depth function, masks,
// scissor, shading, polygon offset, stipple), with lines (wide, stippled, in strips) and points (large)
// among them, and now and then a glClear of random buffers under the scissor and masks of the moment
// (all queued like the triangles). The queue copies each draw's state, or shares
// the previous copy when the state is unchanged; with a glFlush after every draw nothing is shared or queued
// across draws. Both ways, on one thread and on three, must give the same bytes.
std::vector<uint8_t> drawRandomScene(const char* threads, bool flushEveryDraw) {
    setenv("SWGL_THREADS", threads, 1);
    constexpr int kSide = 96;
    std::vector<uint8_t> pixels(kSide * kSide * 4);
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(context, pixels.data(), GL_UNSIGNED_BYTE, kSide, kSide));
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, kSide, 0, kSide, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.2f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    std::mt19937 random(1234);
    auto uniform = [&](float low, float high) {
        return std::uniform_real_distribution<float>(low, high)(random);
    };
    auto coin = [&] { return std::bernoulli_distribution(0.3)(random); };
    GLubyte stipple[128];
    for (GLubyte& byte : stipple)
        byte = GLubyte(random());
    glPolygonStipple(stipple);
    const GLenum depthFuncs[] = {GL_LESS, GL_LEQUAL, GL_GREATER, GL_ALWAYS, GL_NOTEQUAL};
    for (int draw = 0; draw < 600; ++draw) {
        if (coin()) (coin() ? glEnable : glDisable)(GL_BLEND);
        if (coin()) glBlendFunc(GL_SRC_ALPHA, coin() ? GL_ONE : GL_ONE_MINUS_SRC_ALPHA);
        if (coin()) glDepthFunc(depthFuncs[random() % 5]);
        if (coin()) glColorMask(coin(), GL_TRUE, coin(), GL_TRUE);
        if (coin()) (coin() ? glEnable : glDisable)(GL_SCISSOR_TEST);
        if (coin()) glScissor(int(random() % 40), int(random() % 40), 50, 50);
        if (coin()) glShadeModel(coin() ? GL_FLAT : GL_SMOOTH);
        if (coin()) (coin() ? glEnable : glDisable)(GL_POLYGON_OFFSET_FILL);
        if (coin()) glPolygonOffset(uniform(-2, 2), uniform(-2, 2));
        if (coin()) (coin() ? glEnable : glDisable)(GL_POLYGON_STIPPLE);
        if (random() % 16 == 0) {
            glClearColor(uniform(0.5f, 1), uniform(0, 1), uniform(0, 1), 1);
            glClearDepth(uniform(0, 1));
            glClear((coin() ? GL_COLOR_BUFFER_BIT : 0) | (coin() ? GL_DEPTH_BUFFER_BIT : 0) |
                    GL_STENCIL_BUFFER_BIT);
        }
        if (coin()) (coin() ? glEnable : glDisable)(GL_LINE_STIPPLE);
        if (coin()) glLineStipple(1 + int(random() % 3), GLushort(random()));
        if (coin()) glLineWidth(uniform(1, 6));
        if (coin()) glPointSize(uniform(1, 9));
        const GLenum primitives[] = {GL_TRIANGLES, GL_TRIANGLES,  GL_TRIANGLES,
                                     GL_LINES,     GL_LINE_STRIP, GL_POINTS};
        glBegin(primitives[random() % 6]);
        for (int vertex = 0; vertex < 3 * 4; ++vertex) {
            glColor4f(uniform(0, 1), uniform(0, 1), uniform(0, 1), uniform(0, 1));
            glVertex3f(uniform(-10, kSide + 10), uniform(-10, kSide + 10), uniform(-1, 1));
        }
        glEnd();
        if (flushEveryDraw) glFlush();
    }
    glFinish();
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context);
    unsetenv("SWGL_THREADS");
    return pixels;
}

TEST(QueuedDrawing, RandomStateChangesGiveTheSameBytesQueuedOrNotOnOneOrThreeThreads) {
    const std::vector<uint8_t> oneThread = drawRandomScene("1", true);
    EXPECT_EQ(oneThread, drawRandomScene("1", false));
    EXPECT_EQ(oneThread, drawRandomScene("3", false));
    EXPECT_EQ(oneThread, drawRandomScene("3", true));
    int drawnPixels = 0; // not the clear colour (26, 51, 77)
    for (size_t i = 0; i < oneThread.size(); i += 4)
        drawnPixels += oneThread[i] != 26 || oneThread[i + 1] != 51 || oneThread[i + 2] != 77;
    EXPECT_GT(drawnPixels, int(oneThread.size() / 4 / 2));
}

// Two of the rasterizer's shortcuts keep to writeFragment's results: per-pixel lit triangles of one
// draw call share batches of eight fragments across triangles (raster::LitLanesBatch: depth written as
// fragments pass, colours later, in order), and textured, fogged, colour-summed fragments followed by
// nothing but the depth test store their colour directly. Random overlapping triangles in perspective
// under several depth states, with unlit quads drawn among them, must give the same bytes as the
// one-fragment-at-a-time path, which blending with (GL_ONE, GL_ZERO) takes without changing a value.
enum class Shading { phong, texturedFogged };
void useTextureFogAndColorSum() {
    const uint8_t texels[4 * 4 * 4] = {255, 255, 255, 255, 40,  90,  200, 255, 200, 60,  30,  128, 10,
                                       250, 10,  255, 90,  40,  160, 255, 255, 0,   0,   255, 0,   0,
                                       255, 255, 128, 128, 128, 0,   30,  200, 90,  255, 5,   5,   5,
                                       255, 250, 250, 0,   255, 60,  70,  80,  90,  255, 128, 0,   255,
                                       0,   128, 255, 255, 77,  77,  77,  255, 200, 100, 50,  25};
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.2f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
}

std::vector<uint8_t> drawShadedTriangles(Shading shading, bool blendOneZero) {
    setenv("SWGL_THREADS", "3", 1);
    constexpr int kSide = 96;
    std::vector<uint8_t> pixels(kSide * kSide * 4);
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(context, pixels.data(), GL_UNSIGNED_BYTE, kSide, kSide));
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.1f, 0.2f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (blendOneZero) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ZERO);
    }
    if (shading == Shading::phong) {
        glShadeModel(GL_PHONG_WIN);
    } else {
        useTextureFogAndColorSum();
    }
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    const float pointLight[4] = {0.5f, 1, 0, 1}, spotDirection[3] = {0, 0, -1}, shininess = 20;
    const float specular[4] = {1, 1, 1, 1}, diffuse[4] = {0.8f, 0.5f, 0.3f, 0.7f};
    glLightfv(GL_LIGHT1, GL_POSITION, pointLight);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, spotDirection);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 60);
    glLightfv(GL_LIGHT1, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
    std::mt19937 random(4321);
    auto uniform = [&](float low, float high) {
        return std::uniform_real_distribution<float>(low, high)(random);
    };
    const GLenum depthFuncs[] = {GL_LESS, GL_LEQUAL, GL_ALWAYS, GL_GREATER};
    for (int draw = 0; draw < 40; ++draw) {
        glEnable(GL_LIGHTING);
        const bool depthTest = draw % 5 != 4;
        if (depthTest) {
            glEnable(GL_DEPTH_TEST);
        } else {
            glDisable(GL_DEPTH_TEST);
        }
        glDepthFunc(depthFuncs[(draw / 5) % 4]);
        glDepthMask(draw % 3 != 2);
        // Tiny triangles piled on one spot (a few pixels each: a batch holds fragments of several
        // of them on the same pixels), and a large one now and then.
        const float centreX = uniform(-1, 1), centreY = uniform(-1, 1);
        glBegin(GL_TRIANGLES);
        for (int triangle = 0; triangle < 60; ++triangle) {
            const float reach = triangle % 20 == 19 ? 2.0f : 0.3f;
            for (int vertex = 0; vertex < 3; ++vertex) {
                const float z = uniform(-4.5f, -3.5f);
                glNormal3f(uniform(-1, 1), uniform(-1, 1), uniform(0.2f, 1));
                glTexCoord2f(uniform(-2, 2), uniform(-2, 2));
                glVertex3f(centreX + uniform(-reach, reach), centreY + uniform(-reach, reach), z);
            }
        }
        glEnd();
        // An unlit quad over the same spot, drawn after the lit triangles queued before it.
        glDisable(GL_LIGHTING);
        glColor3f(uniform(0, 1), uniform(0, 1), uniform(0, 1));
        const float z = uniform(-4.5f, -3.5f);
        glBegin(GL_QUADS);
        glVertex3f(centreX - 0.2f, centreY - 0.2f, z), glVertex3f(centreX + 0.2f, centreY - 0.2f, z);
        glVertex3f(centreX + 0.2f, centreY + 0.2f, z), glVertex3f(centreX - 0.2f, centreY + 0.2f, z);
        glEnd();
    }
    glFinish();
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context);
    unsetenv("SWGL_THREADS");
    return pixels;
}

void expectTheBytesOfOneFragmentAtATime(Shading shading) {
    const std::vector<uint8_t> shortcut = drawShadedTriangles(shading, false);
    EXPECT_EQ(shortcut, drawShadedTriangles(shading, true));
    int drawnPixels = 0; // not the clear colour (26, 51, 77)
    for (size_t i = 0; i < shortcut.size(); i += 4)
        drawnPixels += shortcut[i] != 26 || shortcut[i + 1] != 51 || shortcut[i + 2] != 77;
    EXPECT_GT(drawnPixels, int(shortcut.size() / 4 / 4));
}

TEST(QueuedDrawing, PerPixelLitTrianglesInLanesGiveTheBytesOfOneFragmentAtATime) {
    expectTheBytesOfOneFragmentAtATime(Shading::phong);
}

TEST(QueuedDrawing, TexturedFoggedTrianglesStoredDirectlyGiveTheBytesOfOneFragmentAtATime) {
    expectTheBytesOfOneFragmentAtATime(Shading::texturedFogged);
}

// A lit spiral of 60k vertices (one batch the vertex workers share out) drawn three frames on its own
// context; the frame read back.
std::vector<uint8_t> spiralFrames(int seed) {
    constexpr int kSide = 128, kVertices = 60000;
    std::vector<uint8_t> buffer(kSide * kSide * 4), pixels(kSide * kSide * 4);
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!context || !OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, kSide, kSide)) return {};
    std::vector<float> positions, normals;
    for (int i = 0; i < kVertices; ++i) {
        const float angle = float(i) * 0.001f + float(seed),
                    radius = 0.2f + 0.7f * float(i * 37 % 1000) / 1000;
        positions.insert(positions.end(),
                         {radius * std::cos(angle), radius * std::sin(angle), 0.001f * (i % 997)});
        normals.insert(normals.end(), {std::cos(angle), std::sin(angle), 1.0f});
    }
    glEnable(GL_LIGHTING), glEnable(GL_LIGHT0), glEnable(GL_DEPTH_TEST), glEnable(GL_NORMALIZE);
    glEnableClientState(GL_VERTEX_ARRAY), glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions.data());
    glNormalPointer(GL_FLOAT, 0, normals.data());
    for (int frame = 0; frame < 3; ++frame) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glRotatef(10, 0, 0, 1);
        glDrawArrays(GL_TRIANGLES, 0, kVertices);
    }
    glReadPixels(0, 0, kSide, kSide, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    if (glGetError() != GL_NO_ERROR) pixels.clear();
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context);
    return pixels;
}

// Three contexts drawing at once on three threads, each with the rasterizer's and the vertex stage's
// worker threads (what a SWGL_SANITIZE=thread build runs to look for races): each frame is the one the
// same context draws alone.
TEST(QueuedDrawing, ContextsOnThreeThreadsDrawWhatEachDrawsAlone) {
    setenv("SWGL_THREADS", "3", 1);
    std::vector<uint8_t> alone[3], together[3];
    for (int i = 0; i < 3; ++i)
        alone[i] = spiralFrames(i);
    std::vector<std::thread> threads;
    for (int i = 0; i < 3; ++i)
        threads.emplace_back([i, &together] { together[i] = spiralFrames(i); });
    for (std::thread& thread : threads)
        thread.join();
    unsetenv("SWGL_THREADS");
    for (int i = 0; i < 3; ++i) {
        EXPECT_GT(alone[i].size() - size_t(std::count(alone[i].begin(), alone[i].end(), 0)), 0u) << i; // lit
        EXPECT_EQ(together[i], alone[i]) << i;
    }
}

} // namespace
} // namespace swgl::test
