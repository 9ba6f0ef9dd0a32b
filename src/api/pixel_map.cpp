#include "api/pixel_map.h"

#include <algorithm>
#include <cmath>

namespace swgl::api {

namespace {

constexpr GLenum kColorMaps[4] = {GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G, GL_PIXEL_MAP_B_TO_B,
                                  GL_PIXEL_MAP_A_TO_A};
constexpr GLenum kIndexMaps[4] = {GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G, GL_PIXEL_MAP_I_TO_B,
                                  GL_PIXEL_MAP_I_TO_A};

float clamp01(float value) {
    return value > 0.0f ? std::min(value, 1.0f) : 0.0f; // NaN -> 0
}

// The entry an index picks: index mod size, sizes of index maps being powers of two.
float indexedEntry(const std::vector<float>& table, int64_t index) {
    return table[size_t(index & int64_t(table.size() - 1))];
}

// Mesa's draw path reads a 256-texel table built as entry[i] = map[i * size / 256], with the colour
// as a nearest-filtered texture coordinate: texel floor(c * 256), clamped to the last.
float drawTableEntry(const std::vector<float>& table, float component) {
    const int texel = std::min(int(clamp01(component) * 256.0f), 255);
    return table[size_t(texel) * table.size() / 256];
}

} // namespace

// Measured: with a 4-entry map, 1/6 (x3 = 0.5) takes entry 0 and 5/6 (x3 = 2.5) entry 2, 0.5 (1.5)
// entry 2: ties go to the even entry.
void mapColorForReadOrTexture(const context::PixelMaps& maps, float* rgba) {
    for (int c = 0; c < 4; ++c) {
        const std::vector<float>& table = maps.of(kColorMaps[c]);
        const float position = clamp01(rgba[c]) * float(table.size() - 1);
        rgba[c] = table[size_t(std::nearbyint(position))];
    }
}

void mapIndexToColor(const context::PixelMaps& maps, int64_t index, float* rgba) {
    for (int c = 0; c < 4; ++c)
        rgba[c] = indexedEntry(maps.of(kIndexMaps[c]), index);
}

int64_t mapStencilIndex(const context::PixelMaps& maps, int64_t index) {
    return int64_t(indexedEntry(maps.of(GL_PIXEL_MAP_S_TO_S), index));
}

std::vector<float> mapDrawnColors(const context::PixelMaps& maps, const std::vector<float>& texels, int width,
                                  int height) {
    const std::vector<float>& red = maps.of(GL_PIXEL_MAP_R_TO_R);
    const std::vector<float>& green = maps.of(GL_PIXEL_MAP_G_TO_G);
    std::vector<float> colors(texels.size());
    for (size_t pixel = 0; pixel * 4 < texels.size(); ++pixel) {
        const float* rgba = &texels[pixel * 4];
        const int column = std::min(int(clamp01(rgba[2]) * float(width)), width - 1);
        const int row = std::min(int(clamp01(rgba[3]) * float(height)), height - 1);
        const float* lookedUp = &texels[(size_t(row) * size_t(width) + size_t(column)) * 4];
        colors[pixel * 4 + 0] = drawTableEntry(red, rgba[0]);
        colors[pixel * 4 + 1] = drawTableEntry(green, rgba[1]);
        colors[pixel * 4 + 2] = lookedUp[0];
        colors[pixel * 4 + 3] = lookedUp[1];
    }
    return colors;
}

} // namespace swgl::api
