// Loads one scene's three images (llvmpipe, softpipe, candidate) and judges the candidate.
#pragma once

#include "image_diff.h"
#include "ratchet.h"

#include <optional>
#include <string>

namespace conformance {

struct ImageFolders {
    std::string llvmpipe;
    std::string softpipe;
    std::string candidate; // ours, normally
};

struct SceneComparison {
    std::string scene;
    std::optional<Image> llvmpipe, softpipe, candidate;
    std::string loadErrors;   // one line per image that could not be read
    DiffStats softpipeStats;  // softpipe vs llvmpipe: sets the allowance
    DiffStats candidateStats; // candidate vs llvmpipe: what is judged
    Allowance allowance;
    Verdict verdict;
};

std::string imagePath(const std::string& folder, const std::string& scene);

// ratchet: where given, the candidate must also hold the scene's recorded figures (ratchet.h).
SceneComparison compareScene(const std::string& scene, const ImageFolders& folders,
                             const Ratchet* ratchet = nullptr);

} // namespace conformance
