// conformance_runner: renders catalogue scenes through the OSMesa API into PNG files.
//
//   conformance_runner --out DIR [--scene NAME]... [--expect-lib-dir DIR] [--expect-renderer TEXT]
//   conformance_runner --list
//
// Which OpenGL renders is decided by the dynamic loader: the binary needs libOSMesa.so.8, so
// LD_LIBRARY_PATH picks Mesa's or ours. --expect-lib-dir and --expect-renderer make a run fail when the
// environment did not pick the library it was meant to, instead of silently measuring the wrong one.
#include "catalogue.h"
#include "image.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <dlfcn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using conformance::Canvas;
using conformance::Scene;

struct Options {
    std::string outDir;
    std::vector<std::string> sceneNames;
    std::string expectLibDir;
    std::string expectRenderer;
    bool list = false;
};

// A scene that hangs (say, on a NaN vertex) must not stall the whole run.
constexpr unsigned kSceneTimeLimitSeconds = 20;

bool parseOptions(int argc, char** argv, Options& options) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool hasValue = i + 1 < argc;
        if (arg == "--list")
            options.list = true;
        else if (arg == "--out" && hasValue)
            options.outDir = argv[++i];
        else if (arg == "--scene" && hasValue)
            options.sceneNames.push_back(argv[++i]);
        else if (arg == "--expect-lib-dir" && hasValue)
            options.expectLibDir = argv[++i];
        else if (arg == "--expect-renderer" && hasValue)
            options.expectRenderer = argv[++i];
        else {
            std::fprintf(stderr, "unknown or incomplete argument: %s\n", arg.c_str());
            return false;
        }
    }
    return options.list || !options.outDir.empty();
}

// Every entry point the scenes use must come from a library in the expected folder; one OSMesa and one
// GL symbol stand in for them (ours keeps both in libswgl.so.0, Mesa's both in libOSMesa.so.8).
bool symbolsComeFrom(const std::string& expectedDir) {
    const void* probes[] = {reinterpret_cast<const void*>(&OSMesaCreateContextExt),
                            reinterpret_cast<const void*>(&glClear), reinterpret_cast<const void*>(&glBegin)};
    const auto expected = std::filesystem::weakly_canonical(expectedDir);
    for (const void* probe : probes) {
        Dl_info info{};
        if (!dladdr(probe, &info) || !info.dli_fname) {
            std::fprintf(stderr, "cannot tell which library provides a GL entry point\n");
            return false;
        }
        const auto actual = std::filesystem::weakly_canonical(info.dli_fname).parent_path();
        if (actual != expected) {
            std::fprintf(stderr, "GL comes from %s, expected a library in %s\n", info.dli_fname,
                         expected.c_str());
            return false;
        }
    }
    return true;
}

bool rendererMatches(const std::string& expected) {
    if (expected.empty()) return true;
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (renderer && std::strstr(renderer, expected.c_str())) return true;
    std::fprintf(stderr, "renderer is \"%s\", expected \"%s\"\n", renderer ? renderer : "(null)",
                 expected.c_str());
    return false;
}

// Runs in a child process: a fresh context per scene, so no state leaks from one scene to the next.
int renderScene(const Scene& scene, const Options& options) {
    const Canvas canvas;
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, scene.accumBits, nullptr);
    if (!context) {
        std::fprintf(stderr, "%s: OSMesaCreateContextExt failed\n", scene.name.data());
        return 2;
    }
    std::vector<std::uint8_t> pixels(std::size_t(canvas.width) * canvas.height * 4, 0);
    if (!OSMesaMakeCurrent(context, pixels.data(), GL_UNSIGNED_BYTE, canvas.width, canvas.height)) {
        std::fprintf(stderr, "%s: OSMesaMakeCurrent failed\n", scene.name.data());
        return 2;
    }
    scene.draw(canvas);
    glFinish();
    if (GLenum error = glGetError(); error != GL_NO_ERROR)
        std::fprintf(stderr, "%s: note: glGetError() = 0x%04x after drawing\n", scene.name.data(), error);
    // OSMesa's default Y_UP layout puts the bottom row first; PNG wants the top row first.
    const auto image = conformance::imageFromBottomUp(pixels.data(), canvas.width, canvas.height);
    const std::string path = options.outDir + "/" + std::string(scene.name) + ".png";
    if (auto error = conformance::writePng(path, image); !error.empty()) {
        std::fprintf(stderr, "%s: %s\n", scene.name.data(), error.c_str());
        return 2;
    }
    OSMesaDestroyContext(context);
    return 0;
}

// Creates a context only to read GL_RENDERER (run in a child like the scenes, see below), and writes
// it to OUT/renderer.txt: the comparer tells by it which llvmpipe the ratchet's figures apply to.
int checkRenderer(const std::string& expected, const std::string& outDir) {
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    std::uint8_t pixel[4] = {};
    if (!context || !OSMesaMakeCurrent(context, pixel, GL_UNSIGNED_BYTE, 1, 1)) {
        std::fprintf(stderr, "cannot create an OSMesa context\n");
        return 2;
    }
    const int result = rendererMatches(expected) ? 0 : 2;
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    std::ofstream(outDir + "/renderer.txt") << (renderer ? renderer : "") << '\n';
    OSMesaDestroyContext(context);
    return result;
}

// One process per scene: a crash in one scene costs only that scene's image, which then fails its test.
// The parent never creates a context, so each child starts from a process with no GL threads or state.
template <typename Work> bool runIsolated(const char* what, Work work) {
    std::fflush(nullptr);
    const pid_t child = fork();
    if (child < 0) return false;
    if (child == 0) {
        alarm(kSceneTimeLimitSeconds);
        _exit(work());
    }
    int status = 0;
    waitpid(child, &status, 0);
    if (WIFSIGNALED(status)) {
        std::fprintf(stderr, "%s: killed by signal %d (%s)\n", what, WTERMSIG(status),
                     strsignal(WTERMSIG(status)));
        return false;
    }
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

std::vector<const Scene*> selectScenes(const Options& options) {
    std::vector<const Scene*> selected;
    if (options.sceneNames.empty()) {
        for (const Scene& scene : conformance::allScenes())
            selected.push_back(&scene);
        return selected;
    }
    for (const auto& name : options.sceneNames) {
        const Scene* scene = conformance::findScene(name);
        if (!scene) {
            std::fprintf(stderr, "no scene named %s (see --list)\n", name.c_str());
            return {};
        }
        selected.push_back(scene);
    }
    return selected;
}

} // namespace

int main(int argc, char** argv) {
    Options options;
    if (!parseOptions(argc, argv, options)) {
        std::fprintf(stderr,
                     "usage: %s --out DIR [--scene NAME]... [--expect-lib-dir DIR] "
                     "[--expect-renderer TEXT] | --list\n",
                     argv[0]);
        return 2;
    }
    if (options.list) {
        for (const Scene& scene : conformance::allScenes())
            std::printf("%.*s\n", int(scene.name.size()), scene.name.data());
        return 0;
    }
    if (!options.expectLibDir.empty() && !symbolsComeFrom(options.expectLibDir)) return 2;
    std::filesystem::create_directories(options.outDir);
    if (!options.expectRenderer.empty() &&
        !runIsolated("renderer check", [&] { return checkRenderer(options.expectRenderer, options.outDir); }))
        return 2;
    const auto scenes = selectScenes(options);
    if (scenes.empty()) return 2;

    // Stale images from an earlier run must never stand in for a scene that fails now.
    for (const Scene* scene : scenes)
        std::filesystem::remove(options.outDir + "/" + std::string(scene->name) + ".png");

    int failures = 0;
    for (const Scene* scene : scenes)
        if (!runIsolated(scene->name.data(), [&] { return renderScene(*scene, options); })) ++failures;
    std::printf("rendered %zu of %zu scenes into %s\n", scenes.size() - failures, scenes.size(),
                options.outDir.c_str());
    // A scene that crashed leaves no image and fails its own test; the run as a whole still succeeds
    // so that the other scenes are compared.
    return 0;
}
