// conformance_compare: judges scene images against Mesa's and writes the report.
//
//   conformance_compare check --scene NAME --llvmpipe DIR --softpipe DIR --candidate DIR
//       exit 0 when the candidate's image of NAME obeys the rule (see image_diff.h), 1 otherwise
//   conformance_compare report --scene-list FILE --llvmpipe DIR --softpipe DIR --candidate DIR --out DIR
//                              [--ratchet FILE]
//       writes conformance.csv, conformance.md and index.html for every scene in FILE; with --ratchet,
//       each scene must also hold its line of FILE (ratchet.h) where FILE was recorded against the
//       llvmpipe of this run (DIR/renderer.txt), and OUT/ratchet.txt has this run's figures
//   conformance_compare identical --dir DIR --scene A --scene B...
//       exit 0 when all the named images in DIR have byte-identical pixels
#include "report.h"
#include "scene_comparison.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace conformance;

struct Arguments {
    std::string mode;
    std::vector<std::string> scenes;
    ImageFolders folders;
    std::string sceneList, outDir, dir, ratchetFile;
};

bool parse(int argc, char** argv, Arguments& args) {
    if (argc < 2) return false;
    args.mode = argv[1];
    for (int i = 2; i + 1 < argc; i += 2) {
        const std::string key = argv[i], value = argv[i + 1];
        if (key == "--scene")
            args.scenes.push_back(value);
        else if (key == "--llvmpipe")
            args.folders.llvmpipe = value;
        else if (key == "--softpipe")
            args.folders.softpipe = value;
        else if (key == "--candidate")
            args.folders.candidate = value;
        else if (key == "--scene-list")
            args.sceneList = value;
        else if (key == "--out")
            args.outDir = value;
        else if (key == "--dir")
            args.dir = value;
        else if (key == "--ratchet")
            args.ratchetFile = value;
        else
            return false;
    }
    return argc % 2 == 0;
}

void printStats(const char* label, const DiffStats& stats) {
    std::printf("%-22s max %3d  differ %7.3f %%  >1 LSB %7.3f %%  >8 LSB %7.3f %%  PSNR %6.1f dB\n", label,
                stats.maxChannelDiff, 100 * stats.shareDiffering, 100 * stats.shareOver1,
                100 * stats.shareOver8, stats.psnr);
}

int check(const Arguments& args) {
    if (args.scenes.size() != 1) return 2;
    const auto comparison = compareScene(args.scenes[0], args.folders);
    std::fputs(comparison.loadErrors.c_str(), stdout);
    if (comparison.llvmpipe && comparison.softpipe)
        printStats("softpipe vs llvmpipe:", comparison.softpipeStats);
    if (comparison.llvmpipe && comparison.candidate)
        printStats("candidate vs llvmpipe:", comparison.candidateStats);
    std::printf("%s: %s\n", comparison.verdict.pass ? "pass" : "FAIL", comparison.verdict.reason.c_str());
    return comparison.verdict.pass ? 0 : 1;
}

std::string firstLine(const std::string& path) {
    std::ifstream file(path);
    std::string line;
    std::getline(file, line);
    return line;
}

// The ratchet to hold this run to: none without --ratchet or where it was recorded against another
// llvmpipe (then said once, and softpipe's rule alone judges).
std::optional<Ratchet> ratchetFor(const Arguments& args, const std::string& llvmpipeRenderer,
                                  bool* unreadable) {
    if (args.ratchetFile.empty()) return std::nullopt;
    std::string error;
    auto ratchet = readRatchet(args.ratchetFile, &error);
    if (!ratchet) {
        std::fprintf(stderr, "%s\n", error.c_str());
        *unreadable = true;
        return std::nullopt;
    }
    if (ratchet->llvmpipeRenderer != llvmpipeRenderer) {
        std::printf("ratchet not applied: recorded against \"%s\", this run's llvmpipe is \"%s\"\n",
                    ratchet->llvmpipeRenderer.c_str(), llvmpipeRenderer.c_str());
        return std::nullopt;
    }
    return ratchet;
}

int report(const Arguments& args) {
    std::ifstream list(args.sceneList);
    if (!list || args.outDir.empty()) {
        std::fprintf(stderr, "cannot read the scene list %s\n", args.sceneList.c_str());
        return 2;
    }
    const std::string llvmpipeRenderer = firstLine(args.folders.llvmpipe + "/renderer.txt");
    bool unreadable = false;
    const auto ratchet = ratchetFor(args, llvmpipeRenderer, &unreadable);
    if (unreadable) return 2;
    std::vector<SceneComparison> comparisons;
    std::vector<std::pair<std::string, DiffStats>> figures;
    int passed = 0;
    for (std::string scene; std::getline(list, scene);) {
        if (scene.empty()) continue;
        comparisons.push_back(compareScene(scene, args.folders, ratchet ? &*ratchet : nullptr));
        passed += comparisons.back().verdict.pass;
        figures.emplace_back(scene, comparisons.back().candidateStats);
    }
    if (auto error = writeReport(args.outDir, args.folders, comparisons); !error.empty()) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 2;
    }
    std::ofstream(args.outDir + "/ratchet.txt") << ratchetText(llvmpipeRenderer, figures);
    std::printf("%d of %zu scenes pass; report in %s/index.html\n", passed, comparisons.size(),
                args.outDir.c_str());
    return 0;
}

int identical(const Arguments& args) {
    if (args.scenes.size() < 2) return 2;
    std::string error;
    const auto first = readPng(imagePath(args.dir, args.scenes[0]), &error);
    if (!first) {
        std::printf("%s\n", error.c_str());
        return 1;
    }
    int result = 0;
    for (std::size_t i = 1; i < args.scenes.size(); ++i) {
        const auto other = readPng(imagePath(args.dir, args.scenes[i]), &error);
        if (!other) {
            std::printf("%s\n", error.c_str());
            result = 1;
            continue;
        }
        const DiffStats stats = compareImages(*first, *other);
        const bool same = stats.comparable && stats.maxChannelDiff == 0;
        std::printf("%s vs %s: %s", args.scenes[0].c_str(), args.scenes[i].c_str(),
                    same ? "identical\n" : "");
        if (!same) printStats("DIFFERENT", stats);
        result |= !same;
    }
    return result;
}

} // namespace

int main(int argc, char** argv) {
    Arguments args;
    if (!parse(argc, argv, args)) {
        std::fprintf(stderr, "usage: see the comment at the top of compare_main.cpp\n");
        return 2;
    }
    if (args.mode == "check") return check(args);
    if (args.mode == "report") return report(args);
    if (args.mode == "identical") return identical(args);
    std::fprintf(stderr, "unknown mode %s\n", args.mode.c_str());
    return 2;
}
