// Soak: the demo scenes drawn for 10,000 frames while contexts, display lists and textures are created
// and deleted in the loop, as a long-running host program would. After a warm-up the process's peak
// memory must stay flat, and no file descriptor or thread may be left behind by a destroyed context.
#include "scene_gears.h"
#include "scene_lighting.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <dirent.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace {

constexpr int kSize = 64;
constexpr int kFrames = 10000;
constexpr int kWarmUpFrames = 2000; // every kind of work below has run many times by then
constexpr int kFramesPerContext = 500;
// Growth of the peak resident set allowed after the warm-up (measured: 44-76 KiB). Contexts that are
// never freed (one each kFramesPerContext frames) add 31 MiB and 28 threads by the end (measured with
// OSMesaDestroyContext left out).
constexpr long kAllowedPeakGrowthKiB = 4096;

long statusKiB(const char* field) {
    FILE* status = std::fopen("/proc/self/status", "r");
    char line[256];
    long value = -1;
    while (status && std::fgets(line, sizeof line, status))
        if (std::strncmp(line, field, std::strlen(field)) == 0) value = std::atol(line + std::strlen(field));
    if (status) std::fclose(status);
    return value;
}

int entriesIn(const char* folder) {
    DIR* directory = opendir(folder);
    int count = 0;
    while (directory && readdir(directory))
        ++count;
    if (directory) closedir(directory);
    return count;
}

// A texture made, drawn on a quad and deleted.
void drawThrowawayTexture(int frame) {
    std::vector<unsigned char> texels(64 * 64 * 4, static_cast<unsigned char>(frame));
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0), glVertex2f(-0.2f, -0.2f);
    glTexCoord2f(1, 0), glVertex2f(0.2f, -0.2f);
    glTexCoord2f(1, 1), glVertex2f(0.2f, 0.2f);
    glTexCoord2f(0, 1), glVertex2f(-0.2f, 0.2f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &texture);
}

// A display list compiled, called and deleted.
void drawThrowawayList() {
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 64; ++i)
        glVertex2f(-0.9f + i * 0.02f, (i % 2) ? -0.9f : -0.8f);
    glEnd();
    glEndList();
    glCallList(list);
    glDeleteLists(list, 1);
}

struct Resources {
    long peakAfterWarmUpKiB = 0;
    int descriptorsAfterWarmUp = 0, threadsAfterWarmUp = 0;
};

TEST(Soak, TenThousandFramesWithContextsListsAndTexturesChurnedKeepMemoryDescriptorsAndThreadsFlat) {
    std::vector<unsigned char> pixels(kSize * kSize * 4);
    Resources warm;
    OSMesaContext context = nullptr;
    std::unique_ptr<demos::LightingScene> lighting;
    std::unique_ptr<demos::GearsScene> gears;
    for (int frame = 0; frame < kFrames; ++frame) {
        if (frame % kFramesPerContext == 0) {
            lighting.reset(), gears.reset();
            if (context) OSMesaDestroyContext(context);
            context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
            ASSERT_TRUE(context && OSMesaMakeCurrent(context, pixels.data(), GL_UNSIGNED_BYTE, kSize, kSize));
            lighting = std::make_unique<demos::LightingScene>();
            gears = std::make_unique<demos::GearsScene>();
        }
        if (frame % 2) {
            demos::LightingOptions options;
            options.spinDegrees = float(frame % 360);
            lighting->draw(options, kSize, kSize);
        } else {
            gears->draw(float(frame % 360), kSize, kSize);
        }
        if (frame % 10 == 0) drawThrowawayTexture(frame), drawThrowawayList();
        glFinish();
        ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "frame " << frame;
        if (frame == kWarmUpFrames) {
            warm = {statusKiB("VmHWM:"), entriesIn("/proc/self/fd"), entriesIn("/proc/self/task")};
        }
    }
    lighting.reset(), gears.reset();
    OSMesaDestroyContext(context);
    const long peakGrowthKiB = statusKiB("VmHWM:") - warm.peakAfterWarmUpKiB;
    std::printf("peak %ld KiB after the warm-up, %ld KiB growth since; %d descriptors, %d threads\n",
                warm.peakAfterWarmUpKiB, peakGrowthKiB, entriesIn("/proc/self/fd"),
                entriesIn("/proc/self/task"));
    EXPECT_LE(peakGrowthKiB, kAllowedPeakGrowthKiB);
    EXPECT_EQ(entriesIn("/proc/self/fd"), warm.descriptorsAfterWarmUp);
    // Frame kWarmUpFrames ran inside a context, the end is after the last one's destruction: a context's
    // threads, if it keeps any, are gone again, so there may be fewer, never more.
    EXPECT_LE(entriesIn("/proc/self/task"), warm.threadsAfterWarmUp);
}

} // namespace
