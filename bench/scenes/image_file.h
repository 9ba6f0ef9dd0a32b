// RGBA images as PAM files (netpbm P7, top row first), and the error figures between two of them.
// PAM keeps the benchmark free of image libraries and is read by most viewers and by PIL.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bench {

struct RgbaImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels; // top row first
};

// `bottomUpPixels` is OSMesa's default layout (first row at the bottom). Returns an error or "".
std::string writePam(const std::string& path, const std::uint8_t* bottomUpPixels, int width, int height);
std::string readPam(const std::string& path, RgbaImage& image);

struct ImageDifference {
    int maxChannelDifference = 0;
    double psnr = 0.0;           // over RGB; 999 when identical
    double shareOverOne = 0.0;   // share of pixels with some channel off by more than 1
    double shareOverEight = 0.0; // ... by more than 8
};

// Nothing when the sizes differ. Alpha is left out: OSMesa's alpha is not what the scenes measure.
std::optional<ImageDifference> compare(const RgbaImage& reference, const RgbaImage& candidate);

} // namespace bench
