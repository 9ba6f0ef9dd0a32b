#include "image_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

namespace bench {

namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

} // namespace

std::string writePam(const std::string& path, const std::uint8_t* bottomUpPixels, int width, int height) {
    File file(std::fopen(path.c_str(), "wb"), std::fclose);
    if (!file) return "cannot write " + path;
    std::fprintf(file.get(), "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n",
                 width, height);
    const std::size_t rowBytes = std::size_t(width) * 4;
    for (int row = height - 1; row >= 0; --row)
        if (std::fwrite(bottomUpPixels + rowBytes * std::size_t(row), 1, rowBytes, file.get()) != rowBytes)
            return "short write to " + path;
    return "";
}

std::string readPam(const std::string& path, RgbaImage& image) {
    File file(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!file) return "cannot read " + path;
    int depth = 0, maxValue = 0;
    char line[128];
    if (!std::fgets(line, sizeof line, file.get()) || std::string(line) != "P7\n")
        return path + ": not a PAM";
    while (std::fgets(line, sizeof line, file.get()) && std::string(line) != "ENDHDR\n") {
        std::sscanf(line, "WIDTH %d", &image.width);
        std::sscanf(line, "HEIGHT %d", &image.height);
        std::sscanf(line, "DEPTH %d", &depth);
        std::sscanf(line, "MAXVAL %d", &maxValue);
    }
    if (depth != 4 || maxValue != 255 || image.width <= 0 || image.height <= 0)
        return path + ": not an 8-bit RGBA PAM";
    image.pixels.resize(std::size_t(image.width) * image.height * 4);
    if (std::fread(image.pixels.data(), 1, image.pixels.size(), file.get()) != image.pixels.size())
        return path + ": truncated";
    return "";
}

std::optional<ImageDifference> compare(const RgbaImage& reference, const RgbaImage& candidate) {
    if (reference.width != candidate.width || reference.height != candidate.height) return std::nullopt;
    ImageDifference difference;
    double squaredErrorSum = 0.0;
    std::size_t overOne = 0, overEight = 0;
    const std::size_t pixelCount = reference.pixels.size() / 4;
    for (std::size_t pixel = 0; pixel < pixelCount; ++pixel) {
        int pixelMax = 0;
        for (std::size_t channel = 0; channel < 3; ++channel) {
            const int delta = std::abs(int(reference.pixels[pixel * 4 + channel]) -
                                       int(candidate.pixels[pixel * 4 + channel]));
            pixelMax = std::max(pixelMax, delta);
            squaredErrorSum += double(delta) * delta;
        }
        difference.maxChannelDifference = std::max(difference.maxChannelDifference, pixelMax);
        overOne += pixelMax > 1;
        overEight += pixelMax > 8;
    }
    const double meanSquaredError = squaredErrorSum / double(pixelCount * 3);
    difference.psnr = meanSquaredError == 0.0 ? 999.0 : 10.0 * std::log10(255.0 * 255.0 / meanSquaredError);
    difference.shareOverOne = double(overOne) / double(pixelCount);
    difference.shareOverEight = double(overEight) / double(pixelCount);
    return difference;
}

} // namespace bench
