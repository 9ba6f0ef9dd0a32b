#include "ratchet.h"

#include <fstream>
#include <sstream>

namespace conformance {

namespace {

constexpr const char* kRendererPrefix = "# llvmpipe: ";

} // namespace

std::optional<Ratchet> readRatchet(const std::string& path, std::string* error) {
    std::ifstream file(path);
    if (!file) {
        *error = "cannot read the ratchet " + path;
        return std::nullopt;
    }
    Ratchet ratchet;
    for (std::string line; std::getline(file, line);) {
        if (line.rfind(kRendererPrefix, 0) == 0) {
            ratchet.llvmpipeRenderer = line.substr(std::string(kRendererPrefix).size());
            continue;
        }
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        std::string scene;
        RatchetEntry entry;
        if (!(fields >> scene >> entry.pixelsOver1 >> entry.pixelsOver8)) {
            *error = path + ": cannot read the line \"" + line + "\"";
            return std::nullopt;
        }
        ratchet.scenes[scene] = entry;
    }
    return ratchet;
}

Verdict judgeAgainstRatchet(const std::string& scene, const DiffStats& candidate, const Ratchet& ratchet) {
    const auto entry = ratchet.scenes.find(scene);
    if (entry == ratchet.scenes.end())
        return {false, "no line in tests/conformance/ratchet.txt: add \"" + scene + " " +
                           std::to_string(candidate.pixelsOver1) + " " +
                           std::to_string(candidate.pixelsOver8) + "\""};
    const RatchetEntry& recorded = entry->second;
    const bool over1Ok = candidate.pixelsOver1 <= recorded.pixelsOver1;
    const bool over8Ok = candidate.pixelsOver8 <= recorded.pixelsOver8;
    std::string reason = "ratchet: >1 LSB " + std::to_string(candidate.pixelsOver1) + " px (recorded " +
                         std::to_string(recorded.pixelsOver1) + ")" + (over1Ok ? "" : " FAIL") + ", >8 LSB " +
                         std::to_string(candidate.pixelsOver8) + " px (recorded " +
                         std::to_string(recorded.pixelsOver8) + ")" + (over8Ok ? "" : " FAIL");
    if (over1Ok && over8Ok &&
        (candidate.pixelsOver1 < recorded.pixelsOver1 || candidate.pixelsOver8 < recorded.pixelsOver8))
        reason += "; better than recorded: lower the line";
    return {over1Ok && over8Ok, reason};
}

std::string ratchetText(const std::string& llvmpipeRenderer,
                        const std::vector<std::pair<std::string, DiffStats>>& candidates) {
    std::ostringstream text;
    text << "# Per conformance scene: pixels of ours off llvmpipe by more than 1 LSB and by more than 8 LSB\n"
            "# (of 160x120). A change may lower a line, never raise it (tests/conformance/ratchet.h).\n"
         << kRendererPrefix << llvmpipeRenderer << "\n";
    for (const auto& [scene, stats] : candidates)
        text << scene << ' ' << stats.pixelsOver1 << ' ' << stats.pixelsOver8 << '\n';
    return text.str();
}

} // namespace conformance
