// swgl_bench: times one benchmark scene through the OSMesa API and writes its last frame.
//
//   swgl_bench --scene NAME [--param N] [--size S] [--frames N] [--max-seconds S] [--out FILE.pam] [--hints
//   fastest] swgl_bench --list swgl_bench --compare REFERENCE.pam CANDIDATE.pam
//
// Like the conformance runner, the binary needs only libOSMesa.so.8: LD_LIBRARY_PATH decides whether
// Mesa's or ours renders. Results go to stdout as one JSON object, so the driver needs no parser of ours.
#include "image_file.h"
#include "scene.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

struct Options {
    std::string scene;
    long parameter = -1;
    int size = 1024;
    int frames = 10;
    double maxSeconds = 20.0;
    std::string out;
    bool fastestHints = false; // --hints fastest: swgl's accuracy modes (Mesa rejects GL_PHONG_HINT_WIN)
};

bool parseOptions(int argc, char** argv, Options& options) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (i + 1 >= argc) return false;
        const char* value = argv[++i];
        if (arg == "--scene")
            options.scene = value;
        else if (arg == "--param")
            options.parameter = std::atol(value);
        else if (arg == "--size")
            options.size = std::atoi(value);
        else if (arg == "--frames")
            options.frames = std::max(1, std::atoi(value));
        else if (arg == "--max-seconds")
            options.maxSeconds = std::atof(value);
        else if (arg == "--out")
            options.out = value;
        else if (arg == "--hints" && std::string(value) == "fastest")
            options.fastestHints = true;
        else
            return false;
    }
    return !options.scene.empty();
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t middle = values.size() / 2;
    return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Quotes nothing: notes and renderer strings hold no quotes or backslashes.
void printResult(const Options& options, const bench::SceneFacts& facts, bench::FrameSize size,
                 const std::vector<double>& frameTimes, double setUpMs) {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    std::printf("{\"scene\": \"%s\", \"param\": %ld, \"width\": %d, \"height\": %d, \"triangles\": %ld, "
                "\"lights\": %d, \"frames\": %zu, \"median_ms\": %.4f, \"min_ms\": %.4f, \"setup_ms\": %.3f, "
                "\"renderer\": \"%s\", \"note\": \"%s\", \"gl_error\": %u}\n",
                options.scene.c_str(), options.parameter, size.width, size.height, facts.triangles,
                facts.lights, frameTimes.size(), median(frameTimes),
                *std::min_element(frameTimes.begin(), frameTimes.end()), setUpMs, renderer ? renderer : "?",
                facts.note.c_str(), unsigned(glGetError()));
}

int runScene(Options options) {
    const bench::SceneKind* kind = bench::findSceneKind(options.scene);
    if (!kind) {
        std::fprintf(stderr, "no scene named %s (see --list)\n", options.scene.c_str());
        return 2;
    }
    if (options.parameter < 0) options.parameter = kind->defaultParameter;
    const int side = kind->parameterIsResolution ? int(options.parameter) : options.size;
    const bench::FrameSize size{side, side};
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    std::vector<std::uint8_t> pixels(std::size_t(size.width) * size.height * 4, 0);
    if (!context || !OSMesaMakeCurrent(context, pixels.data(), GL_UNSIGNED_BYTE, size.width, size.height)) {
        std::fprintf(stderr, "cannot create a %dx%d OSMesa context\n", size.width, size.height);
        return 2;
    }
    glViewport(0, 0, size.width, size.height);
    if (options.fastestHints) {
        glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST);
        glHint(GL_FOG_HINT, GL_FASTEST);
        glHint(GL_PHONG_HINT_WIN, GL_FASTEST);
    }
    const auto setUpStart = std::chrono::steady_clock::now();
    std::unique_ptr<bench::Scene> scene(kind->make(options.parameter));
    const bench::SceneFacts facts = scene->setUp(size);
    // The warm-up frame also pays for first-use costs (shader compiles in llvmpipe, buffer allocation).
    scene->draw();
    glFinish();
    const double setUpMs = millisecondsSince(setUpStart);

    std::vector<double> frameTimes;
    const auto runStart = std::chrono::steady_clock::now();
    while (int(frameTimes.size()) < options.frames) {
        const auto frameStart = std::chrono::steady_clock::now();
        scene->draw();
        glFinish();
        frameTimes.push_back(millisecondsSince(frameStart));
        // A slow implementation stops early, but always after at least three frames.
        if (frameTimes.size() >= 3 && millisecondsSince(runStart) > 1000.0 * options.maxSeconds) break;
    }
    printResult(options, facts, size, frameTimes, setUpMs);
    if (!options.out.empty()) {
        if (auto error = bench::writePam(options.out, pixels.data(), size.width, size.height);
            !error.empty()) {
            std::fprintf(stderr, "%s\n", error.c_str());
            return 2;
        }
    }
    OSMesaDestroyContext(context);
    return 0;
}

int compareImages(const char* referencePath, const char* candidatePath) {
    bench::RgbaImage reference, candidate;
    for (auto [path, image] : {std::pair{referencePath, &reference}, std::pair{candidatePath, &candidate}})
        if (auto error = bench::readPam(path, *image); !error.empty()) {
            std::fprintf(stderr, "%s\n", error.c_str());
            return 2;
        }
    const auto difference = bench::compare(reference, candidate);
    if (!difference) {
        std::fprintf(stderr, "images differ in size\n");
        return 2;
    }
    std::printf("{\"max_diff\": %d, \"psnr_db\": %.3f, \"share_over_1\": %.6f, \"share_over_8\": %.6f}\n",
                difference->maxChannelDifference, difference->psnr, difference->shareOverOne,
                difference->shareOverEight);
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    if (argc == 2 && std::strcmp(argv[1], "--list") == 0) {
        for (const auto& kind : bench::sceneKinds())
            std::printf("%.*s\t--param: %.*s (default %ld)\n", int(kind.name.size()), kind.name.data(),
                        int(kind.parameterMeaning.size()), kind.parameterMeaning.data(),
                        kind.defaultParameter);
        return 0;
    }
    if (argc == 4 && std::strcmp(argv[1], "--compare") == 0) return compareImages(argv[2], argv[3]);
    Options options;
    if (!parseOptions(argc, argv, options)) {
        std::fprintf(stderr,
                     "usage: %s --scene NAME [--param N] [--size S] [--frames N] [--max-seconds S] "
                     "[--out FILE.pam] [--hints fastest] | --list | --compare A.pam B.pam\n",
                     argv[0]);
        return 2;
    }
    return runScene(options);
}
