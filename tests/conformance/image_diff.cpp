#include "image_diff.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace conformance {

DiffStats compareImages(const Image& reference, const Image& candidate) {
    DiffStats stats;
    if (reference.width != candidate.width || reference.height != candidate.height) return stats;
    stats.comparable = true;
    const std::size_t pixelCount = std::size_t(reference.width) * reference.height;
    std::size_t differing = 0, over1 = 0, over8 = 0;
    double squaredErrorSum = 0;
    for (std::size_t i = 0; i < pixelCount; ++i) {
        int pixelMax = 0;
        for (int c = 0; c < 4; ++c) {
            const int diff = std::abs(int(reference.rgba[i * 4 + c]) - int(candidate.rgba[i * 4 + c]));
            pixelMax = std::max(pixelMax, diff);
            squaredErrorSum += double(diff) * diff;
        }
        stats.maxChannelDiff = std::max(stats.maxChannelDiff, pixelMax);
        differing += pixelMax > 0;
        over1 += pixelMax > 1;
        over8 += pixelMax > 8;
    }
    const double count = pixelCount ? double(pixelCount) : 1.0;
    stats.shareDiffering = differing / count;
    stats.shareOver1 = over1 / count;
    stats.shareOver8 = over8 / count;
    stats.pixelsOver1 = int(over1);
    stats.pixelsOver8 = int(over8);
    const double meanSquaredError = squaredErrorSum / (count * 4);
    stats.psnr = meanSquaredError == 0 ? std::numeric_limits<double>::infinity()
                                       : 10.0 * std::log10(255.0 * 255.0 / meanSquaredError);
    return stats;
}

Image amplifiedDifference(const Image& reference, const Image& candidate) {
    Image out{reference.width, reference.height, std::vector<std::uint8_t>(reference.rgba.size())};
    if (reference.width != candidate.width || reference.height != candidate.height) return out;
    // x32: a 1 LSB error becomes 32, an 8 LSB error saturates.
    constexpr int kGain = 32;
    for (std::size_t i = 0; i < reference.rgba.size(); i += 4) {
        int colourMax = 0;
        for (int c = 0; c < 3; ++c)
            colourMax =
                std::max(colourMax, std::abs(int(reference.rgba[i + c]) - int(candidate.rgba[i + c])));
        const int alphaDiff = std::abs(int(reference.rgba[i + 3]) - int(candidate.rgba[i + 3]));
        for (int c = 0; c < 3; ++c) {
            const int diff = std::abs(int(reference.rgba[i + c]) - int(candidate.rgba[i + c]));
            // An alpha-only difference shows as grey, so that it is not invisible.
            const int shown = colourMax == 0 ? alphaDiff : diff;
            out.rgba[i + c] = colourMax || alphaDiff ? std::uint8_t(std::min(255, shown * kGain))
                                                     : std::uint8_t(reference.rgba[i + c] / 6);
        }
        out.rgba[i + 3] = 255;
    }
    return out;
}

Allowance allowanceFrom(const DiffStats& softpipeVsLlvmpipe) {
    return {std::max(softpipeVsLlvmpipe.shareOver1, kFloorShareOver1),
            std::max(softpipeVsLlvmpipe.shareOver8, kFloorShareOver8)};
}

Verdict judge(const DiffStats& candidate, const Allowance& allowance) {
    if (!candidate.comparable) return {false, "image sizes differ"};
    char text[256];
    const bool over1Ok = candidate.shareOver1 <= allowance.shareOver1;
    const bool over8Ok = candidate.shareOver8 <= allowance.shareOver8;
    std::snprintf(text, sizeof text,
                  "off by >1 LSB: %.3f %% (allowed %.3f %%)%s; off by >8 LSB: %.3f %% "
                  "(allowed %.3f %%)%s",
                  100 * candidate.shareOver1, 100 * allowance.shareOver1, over1Ok ? "" : " FAIL",
                  100 * candidate.shareOver8, 100 * allowance.shareOver8, over8Ok ? "" : " FAIL");
    return {over1Ok && over8Ok, text};
}

} // namespace conformance
