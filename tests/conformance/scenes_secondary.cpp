// GL 1.4's per-vertex secondary colour and fog coordinate: the unlit colour sum (GL_COLOR_SUM on and
// off, saturating sums) and fog computed from glFogCoord values instead of the eye distance, from
// immediate mode and from arrays. Flat triangle fans in pixel coordinates: every colour is smooth and
// affine per triangle, so no diagonal choice matters.
#include "scene_helpers.h"

#include <GL/glext.h>

#include <cmath>
#include <vector>

namespace conformance {

namespace {

constexpr int kColumns = 9, kRows = 7;

struct GridVertex {
    float x, y;
    float primary[3];
    float secondary[3];
    float fogCoord;
};

// A grid over the canvas, its odd spacing keeping edges off pixel centres; colours and fog coordinates
// vary smoothly and reach past 1 (saturated sums) and below 0 (negative fog coordinates).
std::vector<GridVertex> buildGrid(const Canvas& canvas) {
    std::vector<GridVertex> grid;
    for (int row = 0; row < kRows; ++row) {
        for (int column = 0; column < kColumns; ++column) {
            const float u = float(column) / (kColumns - 1), v = float(row) / (kRows - 1);
            GridVertex vertex{};
            vertex.x = 3.3f + u * (float(canvas.width) - 6.9f);
            vertex.y = 2.7f + v * (float(canvas.height) - 5.8f);
            const float primary[3] = {0.1f + 0.5f * u, 0.6f * v,
                                      0.45f + 0.3f * std::sin(5.0f * u + 2.0f * v)};
            const float secondary[3] = {0.7f * v, 0.3f + 0.4f * std::cos(4.0f * u), 0.8f * u * v};
            for (int c = 0; c < 3; ++c) {
                vertex.primary[c] = primary[c];
                vertex.secondary[c] = secondary[c];
            }
            vertex.fogCoord = -12.0f + 26.0f * u + 3.0f * std::sin(3.0f * v);
            grid.push_back(vertex);
        }
    }
    return grid;
}

// Two triangles per cell, as indices into the grid.
std::vector<unsigned> gridTriangles() {
    std::vector<unsigned> indices;
    for (int row = 0; row + 1 < kRows; ++row) {
        for (int column = 0; column + 1 < kColumns; ++column) {
            const unsigned a = row * kColumns + column, b = a + 1, c = a + kColumns, d = c + 1;
            indices.insert(indices.end(), {a, b, d, a, d, c});
        }
    }
    return indices;
}

void drawGridImmediate(const std::vector<GridVertex>& grid) {
    glBegin(GL_TRIANGLES);
    for (unsigned index : gridTriangles()) {
        const GridVertex& vertex = grid[index];
        glColor3fv(vertex.primary);
        glSecondaryColor3fv(vertex.secondary);
        glFogCoordf(vertex.fogCoord);
        glVertex2f(vertex.x, vertex.y);
    }
    glEnd();
}

// The same grid through glDrawElements, secondary colours as unsigned bytes and fog coordinates as
// doubles, interleaved in one client buffer.
void drawGridFromArrays(const std::vector<GridVertex>& grid) {
    struct Packed {
        float position[2];
        float primary[3];
        unsigned char secondary[4];
        double fogCoord;
    };
    std::vector<Packed> packed;
    for (const GridVertex& vertex : grid) {
        Packed p{};
        p.position[0] = vertex.x, p.position[1] = vertex.y;
        for (int c = 0; c < 3; ++c) {
            p.primary[c] = vertex.primary[c];
            p.secondary[c] = static_cast<unsigned char>(std::lround(vertex.secondary[c] * 255.0f));
        }
        p.fogCoord = vertex.fogCoord;
        packed.push_back(p);
    }
    const std::vector<unsigned> indices = gridTriangles();
    glVertexPointer(2, GL_FLOAT, sizeof(Packed), packed[0].position);
    glColorPointer(3, GL_FLOAT, sizeof(Packed), packed[0].primary);
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, sizeof(Packed), packed[0].secondary);
    glFogCoordPointer(GL_DOUBLE, sizeof(Packed), &packed[0].fogCoord);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, indices.data());
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);
}

void beginGrid(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.05f, 0.05f, 0.1f);
}

// Unlit colour sum: primary + secondary RGB, saturating where the two add past 1.
void colorSumUnlit(const Canvas& canvas) {
    beginGrid(canvas);
    glEnable(GL_COLOR_SUM);
    drawGridImmediate(buildGrid(canvas));
}

// GL_COLOR_SUM off: the secondary colours are given but not added.
void colorSumOff(const Canvas& canvas) {
    beginGrid(canvas);
    drawGridImmediate(buildGrid(canvas));
}

void beginCoordinateFog(const Canvas& canvas, GLenum mode) {
    beginGrid(canvas);
    const GLfloat fogColour[4] = {0.8f, 0.55f, 0.3f, 1};
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, mode);
    glFogfv(GL_FOG_COLOR, fogColour);
    glFogf(GL_FOG_START, 1.5f);
    glFogf(GL_FOG_END, 13.0f);
    glFogf(GL_FOG_DENSITY, 0.17f);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
}

// Linear fog from per-vertex glFogCoord values, negative ones included (their absolute value counts).
void fogCoordinateImmediate(const Canvas& canvas) {
    beginCoordinateFog(canvas, GL_LINEAR);
    drawGridImmediate(buildGrid(canvas));
}

// Exponential fog from a fog coordinate array, over the colour sum from a secondary colour array.
void fogCoordinateArray(const Canvas& canvas) {
    beginCoordinateFog(canvas, GL_EXP);
    glEnable(GL_COLOR_SUM);
    drawGridFromArrays(buildGrid(canvas));
}

constexpr Scene kScenes[] = {
    {"color_sum_unlit", colorSumUnlit},
    {"color_sum_off", colorSumOff},
    {"fog_coordinate_immediate", fogCoordinateImmediate},
    {"fog_coordinate_array", fogCoordinateArray},
};

} // namespace

std::span<const Scene> secondaryScenes() {
    return kScenes;
}

} // namespace conformance
