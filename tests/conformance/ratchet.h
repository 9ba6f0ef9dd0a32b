// The accuracy ratchet: every scene's pixels off llvmpipe by more than 1 LSB and by more than 8 LSB, as
// last committed in tests/conformance/ratchet.txt. Softpipe's spread (image_diff.h) says what Mesa's own
// drivers disagree on, up to several percent of a scene; the ratchet holds ours to what it already
// achieves, so a scene's figures may fall (lower the file's line) but never rise.
#pragma once

#include "image_diff.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace conformance {

struct RatchetEntry {
    int pixelsOver1 = 0;
    int pixelsOver8 = 0;
};

struct Ratchet {
    // GL_RENDERER of the llvmpipe run the figures were taken against ("llvmpipe (LLVM 15.0.6, 256
    // bits)"): another LLVM or vector width rounds differently, and then the ratchet does not apply.
    std::string llvmpipeRenderer;
    std::map<std::string, RatchetEntry> scenes;
};

// Lines: `# llvmpipe: RENDERER`, `scene over1 over8`, comments (#) and blank lines.
std::optional<Ratchet> readRatchet(const std::string& path, std::string* error);

// Pass when the candidate is no worse than the scene's entry; a scene without an entry fails (it must be
// recorded when it is added).
Verdict judgeAgainstRatchet(const std::string& scene, const DiffStats& candidate, const Ratchet& ratchet);

// The file as this run's figures would write it (the report folder's ratchet.txt: copy it over the
// committed one where scenes improved or were added).
std::string ratchetText(const std::string& llvmpipeRenderer,
                        const std::vector<std::pair<std::string, DiffStats>>& candidates);

} // namespace conformance
