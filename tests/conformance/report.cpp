#include "report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace conformance {

namespace {

std::string percent(double share) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", 100 * share);
    return text;
}

std::string decibels(double psnr) {
    if (std::isinf(psnr)) return "inf";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", psnr);
    return text;
}

// The figures of one pair, in the column order shared by the CSV and Markdown tables.
std::vector<std::string> figures(const DiffStats& stats, bool present) {
    if (!present) return {"-", "-", "-", "-", "-"};
    if (!stats.comparable) return {"size", "size", "size", "size", "size"};
    return {std::to_string(stats.maxChannelDiff), percent(stats.shareDiffering), percent(stats.shareOver1),
            percent(stats.shareOver8), decibels(stats.psnr)};
}

std::string summary(const DiffStats& stats, bool present) {
    const auto cells = figures(stats, present);
    return "max " + cells[0] + ", >1: " + cells[2] + " %, >8: " + cells[3] + " %, PSNR " + cells[4] + " dB";
}

std::vector<std::string> row(const SceneComparison& c) {
    std::vector<std::string> cells{c.scene};
    for (auto& cell : figures(c.softpipeStats, c.llvmpipe && c.softpipe))
        cells.push_back(cell);
    for (auto& cell : figures(c.candidateStats, c.llvmpipe && c.candidate))
        cells.push_back(cell);
    cells.push_back(percent(c.allowance.shareOver1));
    cells.push_back(percent(c.allowance.shareOver8));
    cells.push_back(c.verdict.pass ? "pass" : "FAIL");
    return cells;
}

const std::vector<std::string> kHeader = {
    "scene",         "soft max",  "soft differ %", "soft >1 %", "soft >8 %",    "soft PSNR",    "ours max",
    "ours differ %", "ours >1 %", "ours >8 %",     "ours PSNR", "allowed >1 %", "allowed >8 %", "verdict"};

std::string joined(const std::vector<std::string>& cells, const char* separator, const char* ends) {
    std::string line = ends;
    for (std::size_t i = 0; i < cells.size(); ++i)
        line += (i ? separator : "") + cells[i];
    return line + ends + "\n";
}

void writeTables(const std::string& outDir, const std::vector<SceneComparison>& comparisons) {
    std::ofstream csv(outDir + "/conformance.csv");
    std::ofstream markdown(outDir + "/conformance.md");
    csv << joined(kHeader, ",", "");
    markdown << joined(kHeader, " | ", "|");
    markdown << joined(std::vector<std::string>(kHeader.size(), "---"), "|", "|");
    int passed = 0;
    for (const auto& comparison : comparisons) {
        csv << joined(row(comparison), ",", "");
        markdown << joined(row(comparison), " | ", "|");
        passed += comparison.verdict.pass;
    }
    markdown << "\n" << passed << " of " << comparisons.size() << " scenes pass.\n";
}

// One line per scene, read back by conformance_verdict (the per-scene CTest tests):
// "<scene>\t<pass|FAIL>\t<explanation>". Tabs and newlines never occur inside the fields.
void writeVerdicts(const std::string& outDir, const std::vector<SceneComparison>& comparisons) {
    std::ofstream verdicts(outDir + "/verdicts.txt");
    for (const auto& c : comparisons) {
        std::string explanation =
            "softpipe vs llvmpipe: " + summary(c.softpipeStats, c.llvmpipe && c.softpipe) +
            "; ours vs llvmpipe: " + summary(c.candidateStats, c.llvmpipe && c.candidate) + "; " +
            c.verdict.reason + "; " + c.loadErrors;
        for (char& ch : explanation)
            if (ch == '\n' || ch == '\t') ch = ' ';
        verdicts << c.scene << '\t' << (c.verdict.pass ? "pass" : "FAIL") << '\t' << explanation << '\n';
    }
}

std::string relativeTo(const std::string& outDir, const std::string& path) {
    return std::filesystem::relative(std::filesystem::absolute(path), std::filesystem::absolute(outDir))
        .string();
}

// Writes the amplified difference of `candidate` against llvmpipe; returns its path relative to outDir.
std::string writeDiffImage(const std::string& outDir, const std::string& name, const Image& llvmpipe,
                           const std::optional<Image>& candidate) {
    if (!candidate || candidate->width != llvmpipe.width || candidate->height != llvmpipe.height) return {};
    const std::string relative = "diff/" + name + ".png";
    writePng(outDir + "/" + relative, amplifiedDifference(llvmpipe, *candidate));
    return relative;
}

std::string escaped(const std::string& text) {
    std::string html;
    for (char ch : text)
        html += ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : ch == '&' ? "&amp;" : std::string(1, ch);
    return html;
}

std::string imageCell(const std::string& source) {
    if (source.empty()) return "<td class=missing>missing</td>";
    return "<td><img src=\"" + source + "\"></td>";
}

std::string htmlRow(const std::string& outDir, const ImageFolders& folders, const SceneComparison& c) {
    std::ostringstream html;
    const auto source = [&](const std::string& folder, const std::optional<Image>& image) {
        return image ? relativeTo(outDir, imagePath(folder, c.scene)) : std::string();
    };
    std::string softDiff, oursDiff;
    if (c.llvmpipe) {
        softDiff = writeDiffImage(outDir, c.scene + "_softpipe", *c.llvmpipe, c.softpipe);
        oursDiff = writeDiffImage(outDir, c.scene + "_candidate", *c.llvmpipe, c.candidate);
    }
    html << "<tr class=" << (c.verdict.pass ? "pass" : "fail") << "><th>" << c.scene << "<br>"
         << (c.verdict.pass ? "pass" : "FAIL") << "</th>" << imageCell(source(folders.llvmpipe, c.llvmpipe))
         << imageCell(source(folders.softpipe, c.softpipe)) << imageCell(softDiff)
         << imageCell(source(folders.candidate, c.candidate)) << imageCell(oursDiff)
         << "<td>softpipe: " << escaped(summary(c.softpipeStats, c.llvmpipe && c.softpipe))
         << "<br>ours: " << escaped(summary(c.candidateStats, c.llvmpipe && c.candidate)) << "<br>"
         << escaped(c.verdict.reason) << "</td></tr>\n";
    return html.str();
}

void writeHtml(const std::string& outDir, const ImageFolders& folders,
               const std::vector<SceneComparison>& comparisons) {
    std::ofstream html(outDir + "/index.html");
    html << "<!doctype html><meta charset=utf-8><title>swgl conformance</title>\n"
            "<style>body{font-family:sans-serif}img{width:320px;image-rendering:pixelated}"
            "tr.fail th{color:#b00}td,th{padding:4px;vertical-align:top;font-size:13px}"
            "td.missing{background:#fdd}</style>\n"
            "<h1>swgl conformance against Mesa llvmpipe</h1>\n"
            "<p>Difference images are amplified x32; unchanged pixels show the llvmpipe image dimmed.</p>\n"
            "<table><tr><th>scene</th><th>llvmpipe</th><th>softpipe</th><th>softpipe diff</th><th>ours</th>"
            "<th>ours diff</th><th>figures</th></tr>\n";
    for (const auto& comparison : comparisons)
        html << htmlRow(outDir, folders, comparison);
    html << "</table>\n";
}

} // namespace

std::string writeReport(const std::string& outDir, const ImageFolders& folders,
                        const std::vector<SceneComparison>& comparisons) {
    std::error_code error;
    std::filesystem::create_directories(outDir + "/diff", error);
    if (error) return "cannot create " + outDir + ": " + error.message();
    writeTables(outDir, comparisons);
    writeVerdicts(outDir, comparisons);
    writeHtml(outDir, folders, comparisons);
    return {};
}

} // namespace conformance
