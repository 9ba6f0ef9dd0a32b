// An 8-bit RGBA image, top row first (PNG order), and its PNG file I/O through OpenImageIO.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace conformance {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba; // width * height * 4 bytes, row 0 at the top

    const std::uint8_t* pixel(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
    std::uint8_t* pixel(int x, int y) { return &rgba[(std::size_t(y) * width + x) * 4]; }
};

// Builds an image from a buffer whose row 0 is the bottom (OSMesa's default Y_UP layout).
Image imageFromBottomUp(const std::uint8_t* rgba, int width, int height);

// Returns an error message, empty on success.
std::string writePng(const std::string& path, const Image& image);

// Any channel count is converted to RGBA (missing alpha becomes 255). Empty when unreadable.
std::optional<Image> readPng(const std::string& path, std::string* error = nullptr);

} // namespace conformance
