#pragma once
// A small framebuffer and vertex helpers shared by the raster unit tests.

#include "raster/raster.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace swgl::raster::test {

struct TestFramebuffer {
    int width, height;
    std::vector<uint8_t> color;
    std::vector<uint32_t> depth;
    std::vector<uint8_t> stencil;

    TestFramebuffer(int w, int h)
        : width(w), height(h), color(size_t(w) * h * 4, 0), depth(size_t(w) * h, 0xFFFFFF),
          stencil(size_t(w) * h, 0) {}
    FramebufferView view() { return {width, height, color.data(), depth.data(), stencil.data()}; }
    const uint8_t* pixel(int x, int y) const { return &color[(size_t(y) * width + x) * 4]; }
    bool lit(int x, int y) const { return pixel(x, y)[0] != 0; }
    uint32_t depthAt(int x, int y) const { return depth[size_t(y) * width + x] & 0xFFFFFF; }
    int litCount() const {
        int n = 0;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                n += lit(x, y);
        return n;
    }
    void clearColor() { std::fill(color.begin(), color.end(), uint8_t(0)); }
    // The colour bytes followed by the depth words' bytes: two drawings compare equal only if both match.
    std::vector<uint8_t> colorAndDepthBytes() const {
        std::vector<uint8_t> bytes = color;
        for (uint32_t word : depth)
            for (int shift : {0, 8, 16, 24})
                bytes.push_back(uint8_t(word >> shift));
        return bytes;
    }
};

inline RasterVertex vertex(float x, float y, float z = 0.5f, float r = 1, float g = 1, float b = 1,
                           float a = 1) {
    RasterVertex v{};
    v.x = x;
    v.y = y;
    v.z = z;
    v.invW = 1.0f;
    v.varyings[0] = r;
    v.varyings[1] = g;
    v.varyings[2] = b;
    v.varyings[3] = a;
    return v;
}

inline void fillTriangle(const RasterState& state, TestFramebuffer& fb, const RasterVertex& a,
                         const RasterVertex& b, const RasterVertex& c) {
    drawTriangle(state, fb.view(), a, b, c, c);
}

} // namespace swgl::raster::test
