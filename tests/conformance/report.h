// Writes the comparison of every scene as CSV, Markdown and an HTML page with difference images.
#pragma once

#include "scene_comparison.h"

#include <string>
#include <vector>

namespace conformance {

// Returns an error message, empty on success. Writes conformance.csv, conformance.md, index.html,
// verdicts.txt (read by conformance_verdict) and diff/<scene>_{softpipe,candidate}.png into outDir.
std::string writeReport(const std::string& outDir, const ImageFolders& folders,
                        const std::vector<SceneComparison>& comparisons);

} // namespace conformance
