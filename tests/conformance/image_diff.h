// Per-scene difference figures between two images and the pass rule built on them.
#pragma once

#include "image.h"

#include <string>

namespace conformance {

struct DiffStats {
    bool comparable = false;   // false when a size differs; every other field is then meaningless
    int maxChannelDiff = 0;    // over R, G, B and A
    double shareDiffering = 0; // share of pixels with any channel different
    double shareOver1 = 0;     // share of pixels with a channel off by more than 1 LSB
    double shareOver8 = 0;     // share of pixels with a channel off by more than 8 LSB
    int pixelsOver1 = 0;       // how many pixels shareOver1 and shareOver8 count (exact, for the ratchet)
    int pixelsOver8 = 0;
    double psnr = 0; // dB over all four channels; infinite for identical images
};

DiffStats compareImages(const Image& reference, const Image& candidate);

// Differences scaled up so a 1 LSB error is visible; unchanged pixels show the reference dimmed.
Image amplifiedDifference(const Image& reference, const Image& candidate);

// The rule, per scene, against llvmpipe: a candidate may not differ from llvmpipe more often than
// softpipe (another correct implementation) does on the same scene, with small floors so that a
// scene where the two Mesa drivers agree exactly still tolerates a handful of edge pixels.
struct Allowance {
    double shareOver1 = 0;
    double shareOver8 = 0;
};
constexpr double kFloorShareOver1 = 0.0005; // 0.05 %
constexpr double kFloorShareOver8 = 0.0002; // 0.02 %

Allowance allowanceFrom(const DiffStats& softpipeVsLlvmpipe);

struct Verdict {
    bool pass = false;
    std::string reason; // why it failed, or a one-line summary when it passed
};

Verdict judge(const DiffStats& candidateVsLlvmpipe, const Allowance& allowance);

} // namespace conformance
