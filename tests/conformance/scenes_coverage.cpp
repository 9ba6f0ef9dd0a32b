// Coverage: huge, tiny and sliver triangles, sub-pixel positions and shared-edge meshes, where the fill
// rule decides every pixel exactly once.
#include "scene_helpers.h"

#include <cmath>

namespace conformance {

namespace {

// Window coordinates far outside the canvas: setup must not overflow its fixed-point range.
void hugeTriangle(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-30000, -20000);
    glColor3f(0, 1, 0);
    glVertex2f(40000, 100);
    glColor3f(0, 0, 1);
    glVertex2f(70, 35000);
    glEnd();
    glBegin(GL_TRIANGLES); // an edge of a huge triangle passing through the canvas
    glColor3f(1, 1, 1);
    glVertex2f(-50000, -49930);
    glVertex2f(50000, 50050);
    glVertex2f(-50000, 50000);
    glEnd();
}

// Triangles smaller than a pixel: each either covers a pixel centre or draws nothing.
void tinyTriangles(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 400; ++i) {
        const float x = 4 + (i % 25) * 6.1f + (i % 7) * 0.13f, y = 4 + (i / 25) * 7.0f + (i % 5) * 0.17f;
        const float size = 0.3f + (i % 9) * 0.15f;
        setPaletteColour(i);
        glVertex2f(x, y);
        glVertex2f(x + size, y + size * 0.3f);
        glVertex2f(x + size * 0.2f, y + size);
    }
    glEnd();
}

// Long thin triangles in many directions: spans of zero or one pixel, gaps along their length.
void slivers(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 18; ++i) {
        const float angle = 0.05f + i * 3.14159265f / 18;
        const float dx = std::cos(angle), dy = std::sin(angle);
        const float width = 0.2f + (i % 4) * 0.35f;
        setPaletteColour(i);
        glVertex2f(80 - dx * 58, 60 - dy * 56);
        glVertex2f(80 + dx * 58, 60 + dy * 56);
        glVertex2f(80 + dx * 58 - dy * width, 60 + dy * 56 + dx * width);
    }
    glEnd();
}

// The same triangle moved by 1/16 pixel steps: sub-pixel snapping shows in which pixels it covers.
void subpixelPositions(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 64; ++i) {
        const float x = 4 + (i % 8) * 19.0f + (i % 8) / 16.0f, y = 4 + (i / 8) * 14.5f + (i / 8) / 16.0f;
        setPaletteColour(i);
        glVertex2f(x, y);
        glVertex2f(x + 12.5f, y + 3.25f);
        glVertex2f(x + 3.75f, y + 11.0f);
    }
    glEnd();
}

// A fine, irregular grid of triangles, each added once with additive blending: a pixel drawn twice
// shows brighter, a crack shows black.
void sharedEdgeGrid(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor3f(0.25f, 0.25f, 0.25f);
    constexpr int columns = 23, rows = 17;
    const auto corner = [&](int column, int row) {
        const float wobble = std::sin(column * 1.7f + row * 2.3f) * 1.9f;
        const float x = 2 + column * (156.0f / columns) + (column % columns ? wobble : 0);
        const float y = 2 + row * (116.0f / rows) + (row % rows ? wobble * 0.7f : 0);
        glVertex2f(x, y);
    };
    glBegin(GL_TRIANGLES);
    for (int row = 0; row < rows; ++row) {
        for (int column = 0; column < columns; ++column) {
            corner(column, row);
            corner(column + 1, row);
            corner(column + 1, row + 1);
            corner(column, row);
            corner(column + 1, row + 1);
            corner(column, row + 1);
        }
    }
    glEnd();
}

// A fan of many narrow triangles around a centre off the pixel grid, distinct colours per triangle:
// its shared edges meet at one vertex, where double hits and gaps are most likely.
void sharedEdgeFan(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(80.3f, 60.7f);
    for (int i = 0; i <= 48; ++i) {
        const float angle = 6.2831853f * i / 48;
        setPaletteColour(i);
        glVertex2f(80.3f + std::cos(angle) * 75, 60.7f + std::sin(angle) * 57);
    }
    glEnd();
    glEnable(GL_BLEND); // a second fan blended additively over the black right half
    glBlendFunc(GL_ONE, GL_ONE);
    glColor3f(0.3f, 0.3f, 0.3f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(140.5f, 20.5f);
    for (int i = 0; i <= 24; ++i) {
        const float angle = 6.2831853f * i / 24;
        glVertex2f(140.5f + std::cos(angle) * 15, 20.5f + std::sin(angle) * 15);
    }
    glEnd();
}

constexpr Scene kScenes[] = {
    {"huge_triangle", hugeTriangle},
    {"tiny_triangles", tinyTriangles},
    {"slivers", slivers},
    {"subpixel_positions", subpixelPositions},
    {"shared_edge_grid", sharedEdgeGrid},
    {"shared_edge_fan", sharedEdgeFan},
};

} // namespace

std::span<const Scene> coverageScenes() {
    return kScenes;
}

} // namespace conformance
