#include "scene_comparison.h"

namespace conformance {

std::string imagePath(const std::string& folder, const std::string& scene) {
    return folder + "/" + scene + ".png";
}

namespace {

std::optional<Image> load(const std::string& folder, const std::string& scene, const char* role,
                          std::string& errors) {
    std::string error;
    auto image = readPng(imagePath(folder, scene), &error);
    if (!image) errors += std::string(role) + ": no image (" + error + ")\n";
    return image;
}

} // namespace

SceneComparison compareScene(const std::string& scene, const ImageFolders& folders, const Ratchet* ratchet) {
    SceneComparison result;
    result.scene = scene;
    result.llvmpipe = load(folders.llvmpipe, scene, "llvmpipe", result.loadErrors);
    result.softpipe = load(folders.softpipe, scene, "softpipe", result.loadErrors);
    result.candidate = load(folders.candidate, scene, "candidate", result.loadErrors);
    if (!result.llvmpipe || !result.softpipe) {
        result.verdict = {false, "reference images missing, so there is no allowance"};
        return result;
    }
    result.softpipeStats = compareImages(*result.llvmpipe, *result.softpipe);
    result.allowance = allowanceFrom(result.softpipeStats);
    if (!result.candidate) {
        result.verdict = {false, "candidate rendered no image (crashed, hung or failed to start)"};
        return result;
    }
    result.candidateStats = compareImages(*result.llvmpipe, *result.candidate);
    result.verdict = judge(result.candidateStats, result.allowance);
    if (ratchet) {
        const Verdict held = judgeAgainstRatchet(scene, result.candidateStats, *ratchet);
        result.verdict = {result.verdict.pass && held.pass, result.verdict.reason + "; " + held.reason};
    }
    return result;
}

} // namespace conformance
