// Out of memory (GL 1.5 section 2.5): under an address-space limit set a little above what the process
// already uses, requests too large for what is left give GL_OUT_OF_MEMORY (GL_FALSE from
// OSMesaMakeCurrent), leave the state as it was, and the context draws on, as Mesa does. Each case runs
// in a child process (fork): the limit and what the case leaves behind stay there, and the child's
// verdict comes back as text. The limit is relative to the child's own use, so the verdict does not
// depend on the machine's memory.

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace {

// Under a sanitizer the address space is the sanitizer's (its shadow memory reserves terabytes), so
// no limit can be set: the cases are skipped there.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

constexpr size_t kMiB = size_t(1) << 20;
// What the child may allocate beyond what it uses when the limit is set: room for several 64 MiB
// textures, far less than a 16384 x 16384 framebuffer or image.
constexpr size_t kHeadroom = 384 * kMiB;
constexpr int kSize = 32;

size_t addressSpaceInUse() {
    unsigned long pages = 0;
    if (FILE* statm = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(statm, "%lu", &pages) != 1) pages = 0;
        std::fclose(statm);
    }
    return size_t(pages) * size_t(sysconf(_SC_PAGESIZE));
}

bool limitAddressSpace(size_t headroom) {
    rlimit limit{};
    getrlimit(RLIMIT_AS, &limit);
    limit.rlim_cur = addressSpaceInUse() + headroom;
    return setrlimit(RLIMIT_AS, &limit) == 0;
}

// Reserved, never touched, before the limit: a source for images larger than the limit leaves room for.
const void* untouchedBytes(size_t bytes) {
    void* mapped = mmap(nullptr, bytes, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    return mapped == MAP_FAILED ? nullptr : mapped;
}

// The checks a child makes; the first failures are its verdict.
struct Verdict {
    std::string failures;
    void check(bool holds, const std::string& what) {
        if (!holds) failures += what + "\n";
    }
};

// A 32 x 32 context drawing a quad with a 2 x 2 texture (texture 1, GL_NEAREST) over a cleared frame.
struct Scene {
    OSMesaContext context = nullptr;
    std::vector<uint8_t> buffer = std::vector<uint8_t>(kSize * kSize * 4);
    std::vector<uint8_t> reference;
    GLuint texture = 0;

    bool open(Verdict& verdict) {
        context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
        verdict.check(context != nullptr, "no context");
        if (!context || !OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, kSize, kSize))
            return false;
        const uint8_t texels[2 * 2 * 4] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
        glGenTextures(1, &texture);
        glBindTexture(GL_TEXTURE_2D, texture);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        reference = draw();
        verdict.check(glGetError() == GL_NO_ERROR, "error in the reference draw");
        return true;
    }

    std::vector<uint8_t> draw() const {
        glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glBindTexture(GL_TEXTURE_2D, texture);
        glEnable(GL_TEXTURE_2D);
        glBegin(GL_TRIANGLE_STRIP);
        glTexCoord2f(0, 0), glVertex2f(-0.8f, -0.8f);
        glTexCoord2f(1, 0), glVertex2f(0.8f, -0.8f);
        glTexCoord2f(0, 1), glVertex2f(-0.8f, 0.8f);
        glTexCoord2f(1, 1), glVertex2f(0.8f, 0.8f);
        glEnd();
        glDisable(GL_TEXTURE_2D);
        return readBack();
    }

    static std::vector<uint8_t> readBack() {
        std::vector<uint8_t> pixels(kSize * kSize * 4);
        glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        return pixels;
    }

    // The context still works: the reference scene draws the same pixels, without an error.
    void checkDrawsOn(Verdict& verdict) const {
        verdict.check(draw() == reference, "the scene drew other pixels after GL_OUT_OF_MEMORY");
        verdict.check(glGetError() == GL_NO_ERROR, "an error drawing after GL_OUT_OF_MEMORY");
    }
};

// Runs `body` in a child process with the scene open and the limit set; the child's verdict, or how
// it died.
std::string inLimitedChild(const std::function<void(Scene&, Verdict&)>& body) {
    int pipeEnds[2];
    if (pipe(pipeEnds) != 0) return "no pipe";
    const pid_t child = fork();
    if (child == 0) {
        close(pipeEnds[0]);
        alarm(60); // a hang is a failure too
        Verdict verdict;
        Scene scene;
        try { // an exception through a C caller would end the process: none may leave the library
            if (scene.open(verdict)) {
                verdict.check(limitAddressSpace(kHeadroom), "setrlimit refused");
                body(scene, verdict);
            }
        } catch (const std::exception& thrown) {
            verdict.check(false, std::string("an exception left the library: ") + thrown.what());
        }
        const ssize_t written = write(pipeEnds[1], verdict.failures.data(), verdict.failures.size());
        _exit(written == ssize_t(verdict.failures.size()) && verdict.failures.empty() ? 0 : 1);
    }
    close(pipeEnds[1]);
    std::string verdict;
    char chunk[256];
    for (ssize_t got; (got = read(pipeEnds[0], chunk, sizeof chunk)) > 0;)
        verdict.append(chunk, size_t(got));
    close(pipeEnds[0]);
    int status = 0;
    waitpid(child, &status, 0);
    if (WIFSIGNALED(status))
        verdict += "the child died of signal " + std::to_string(WTERMSIG(status));
    else if (WEXITSTATUS(status) != 0 && verdict.empty())
        verdict = "the child failed";
    return verdict;
}

constexpr const char* kNoLimitUnderSanitizers = "a sanitizer's shadow memory leaves no address-space limit";

// A 4096 x 4096 RGBA image (64 MiB) per texture until one is refused: that texture has no image, texture
// 1 refused a huge image keeps its 2 x 2 one, and the scene draws as before.
TEST(OutOfMemory, TexturesUntilRefusedKeepTheOldImagesAndTheContextDrawsOn) {
    if (kSanitized) GTEST_SKIP() << kNoLimitUnderSanitizers;
    EXPECT_EQ(inLimitedChild([](Scene& scene, Verdict& verdict) {
                  GLenum error = GL_NO_ERROR;
                  GLuint name = 0;
                  for (int i = 0; i < 64 && error == GL_NO_ERROR; ++i) {
                      glGenTextures(1, &name);
                      glBindTexture(GL_TEXTURE_2D, name);
                      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4096, 4096, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                                   nullptr);
                      error = glGetError();
                  }
                  verdict.check(error == GL_OUT_OF_MEMORY, "no GL_OUT_OF_MEMORY from 64 textures of 64 MiB");
                  GLint width = -1;
                  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
                  verdict.check(width == 0, "the refused texture has an image");
                  glBindTexture(GL_TEXTURE_2D, scene.texture);
                  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8192, 8192, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
                  verdict.check(glGetError() == GL_OUT_OF_MEMORY, "an 8192 x 8192 image was not refused");
                  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
                  verdict.check(width == 2, "the refused image changed texture 1's width");
                  scene.checkDrawsOn(verdict);
              }),
              "");
}

// glBufferData larger than what is left: the buffer keeps its size and contents.
TEST(OutOfMemory, HugeBufferDataKeepsTheOldContents) {
    if (kSanitized) GTEST_SKIP() << kNoLimitUnderSanitizers;
    EXPECT_EQ(inLimitedChild([](Scene& scene, Verdict& verdict) {
                  GLuint buffer = 0;
                  glGenBuffers(1, &buffer);
                  glBindBuffer(GL_ARRAY_BUFFER, buffer);
                  const uint8_t contents[8] = {1, 2, 3, 4, 5, 6, 7, 8};
                  glBufferData(GL_ARRAY_BUFFER, sizeof contents, contents, GL_STATIC_DRAW);
                  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(2 * kHeadroom), nullptr, GL_STATIC_DRAW);
                  verdict.check(glGetError() == GL_OUT_OF_MEMORY, "a huge glBufferData was not refused");
                  GLint size = 0;
                  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
                  uint8_t read[8] = {};
                  glGetBufferSubData(GL_ARRAY_BUFFER, 0, sizeof read, read);
                  verdict.check(size == 8 && std::equal(read, read + 8, contents),
                                "the buffer's contents changed");
                  glBindBuffer(GL_ARRAY_BUFFER, 0);
                  scene.checkDrawsOn(verdict);
              }),
              "");
}

// A list compiled until it cannot grow keeps the commands it took: it is a list, and calling it runs
// them (the current colour they set).
TEST(OutOfMemory, DisplayListCompiledUntilRefusedKeepsItsCommands) {
    if (kSanitized) GTEST_SKIP() << kNoLimitUnderSanitizers;
    EXPECT_EQ(inLimitedChild([](Scene& scene, Verdict& verdict) {
                  const GLuint list = glGenLists(1);
                  glNewList(list, GL_COMPILE);
                  GLenum error = GL_NO_ERROR;
                  for (int i = 0; i < (1 << 26) && error == GL_NO_ERROR; ++i) {
                      glColor3f(0.0f, 0.0f, 1.0f);
                      if (i % 4096 == 0) error = glGetError();
                  }
                  glEndList();
                  verdict.check(error == GL_OUT_OF_MEMORY, "64M commands compiled without GL_OUT_OF_MEMORY");
                  verdict.check(glGetError() == GL_NO_ERROR && glIsList(list), "the list was not kept");
                  glColor3f(1.0f, 0.0f, 0.0f);
                  glCallList(list);
                  GLfloat color[4] = {};
                  glGetFloatv(GL_CURRENT_COLOR, color);
                  verdict.check(color[0] == 0.0f && color[2] == 1.0f,
                                "calling the list did not run its commands");
                  glDeleteLists(list, 1);
                  glColor3f(1.0f, 1.0f, 1.0f);
                  scene.checkDrawsOn(verdict);
              }),
              "");
}

// glDrawPixels of a 16384 x 16384 image (unpacked as 4 GiB of floats): refused, nothing drawn, the
// raster position where it was.
TEST(OutOfMemory, HugeDrawPixelsDrawsNothingAndKeepsTheRasterPosition) {
    if (kSanitized) GTEST_SKIP() << kNoLimitUnderSanitizers;
    const void* source = untouchedBytes(size_t(16384) * 16384 * 4);
    ASSERT_NE(source, nullptr);
    EXPECT_EQ(inLimitedChild([source](Scene& scene, Verdict& verdict) {
                  glRasterPos2f(-0.5f, -0.5f);
                  GLfloat before[4] = {}, after[4] = {};
                  glGetFloatv(GL_CURRENT_RASTER_POSITION, before);
                  glDrawPixels(16384, 16384, GL_RGBA, GL_UNSIGNED_BYTE, source);
                  verdict.check(glGetError() == GL_OUT_OF_MEMORY, "a huge glDrawPixels was not refused");
                  verdict.check(Scene::readBack() == scene.reference, "the refused glDrawPixels drew");
                  glGetFloatv(GL_CURRENT_RASTER_POSITION, after);
                  verdict.check(std::equal(before, before + 4, after), "the raster position moved");
                  scene.checkDrawsOn(verdict);
              }),
              "");
    munmap(const_cast<void*>(source), size_t(16384) * 16384 * 4);
}

// OSMesaMakeCurrent onto a 16384 x 16384 buffer (a 2.25 GiB framebuffer): GL_FALSE, the context stays
// current on its old surface with its pixels; a new context refused the same stays not current.
TEST(OutOfMemory, MakeCurrentOnAHugeBufferFailsAndKeepsTheOldSurface) {
    if (kSanitized) GTEST_SKIP() << kNoLimitUnderSanitizers;
    void* huge = const_cast<void*>(untouchedBytes(size_t(16384) * 16384 * 4));
    ASSERT_NE(huge, nullptr);
    EXPECT_EQ(inLimitedChild([huge](Scene& scene, Verdict& verdict) {
                  verdict.check(!OSMesaMakeCurrent(scene.context, huge, GL_UNSIGNED_BYTE, 16384, 16384),
                                "OSMesaMakeCurrent took a 16384 x 16384 buffer");
                  verdict.check(OSMesaGetCurrentContext() == scene.context,
                                "the context is no longer current");
                  verdict.check(Scene::readBack() == scene.reference, "the old surface lost its pixels");
                  OSMesaContext other = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
                  verdict.check(other && !OSMesaMakeCurrent(other, huge, GL_UNSIGNED_BYTE, 16384, 16384),
                                "a new context took a 16384 x 16384 buffer");
                  verdict.check(OSMesaGetCurrentContext() == scene.context, "the current context changed");
                  OSMesaDestroyContext(other);
                  verdict.check(
                      OSMesaMakeCurrent(scene.context, scene.buffer.data(), GL_UNSIGNED_BYTE, kSize, kSize),
                      "the old buffer was refused");
                  scene.checkDrawsOn(verdict);
              }),
              "");
    munmap(huge, size_t(16384) * 16384 * 4);
}

// 16M vertices (1.3 GiB held at once) between glBegin and glEnd, and an evaluator mesh of 16M points:
// both stream through a block at a time (context/begin_end.h), so under the limit they draw with no
// error at all, and the scene draws as before.
TEST(OutOfMemory, VertexBatchesAndEvaluatorMeshesLongerThanTheLimitStreamWithinIt) {
    if (kSanitized) GTEST_SKIP() << kNoLimitUnderSanitizers;
    EXPECT_EQ(inLimitedChild([](Scene& scene, Verdict& verdict) {
                  glBegin(GL_POINTS);
                  for (int i = 0; i < (1 << 24); ++i)
                      glVertex2f(2.0f, 2.0f); // outside the view
                  glEnd();
                  verdict.check(glGetError() == GL_NO_ERROR, "16M vertices were not streamed");
                  scene.checkDrawsOn(verdict);
                  const GLfloat corners[4 * 3] = {2, 2, 0, 3, 2, 0, 2, 3, 0, 3, 3, 0};
                  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, corners);
                  glEnable(GL_MAP2_VERTEX_3);
                  glMapGrid2f(4000, 0, 1, 4000, 0, 1);
                  glEvalMesh2(GL_POINT, 0, 4000, 0, 4000);
                  verdict.check(glGetError() == GL_NO_ERROR, "a mesh of 16M points was not streamed");
                  glDisable(GL_MAP2_VERTEX_3);
                  scene.checkDrawsOn(verdict);
              }),
              "");
}

} // namespace
