// Input the pipeline must survive: NaN and infinite coordinates. The image must be produced and the
// valid geometry around the bad vertices must still draw.
#include "scene_helpers.h"

#include <limits>

namespace conformance {

namespace {

constexpr float nan = std::numeric_limits<float>::quiet_NaN();
constexpr float inf = std::numeric_limits<float>::infinity();

void nanInfTriangles(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    const float bad[][4] = {{nan, 50, 0, 1},  {inf, 60, 0, 1},  {-inf, 60, 0, 1}, {40, nan, 0, 1},
                            {40, 60, nan, 1}, {40, 60, inf, 1}, {40, 60, 0, nan}, {40, 60, 0, inf}};
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 8; ++i) {
        const float x = 5 + (i % 4) * 39.0f, y = 5 + (i / 4) * 58.0f;
        setPaletteColour(i); // a valid triangle ...
        glVertex2f(x, y);
        glVertex2f(x + 30, y + 4);
        glVertex2f(x + 10, y + 40);
        setPaletteColour(i + 1); // ... then one with a bad vertex
        glVertex2f(x + 32, y + 8);
        glVertex4fv(bad[i]);
        glVertex2f(x + 14, y + 50);
    }
    glEnd();
}

// Apart from the triangles: line rasterization differs more between implementations.
void nanInfLinesPoints(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_LINES);
    glColor3f(1, 1, 1);
    glVertex2f(nan, 10);
    glVertex2f(150, 110);
    glVertex2f(5, 115);
    glVertex2f(155, 112);
    glVertex2f(10, 30);
    glVertex4f(150, 40, 0, nan);
    glVertex2f(10, 60);
    glVertex2f(150, 62);
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    glVertex2f(inf, 20);
    glVertex2f(150, 60);
    glEnd();
}

constexpr Scene kScenes[] = {
    {"nan_inf_triangles", nanInfTriangles},
    {"nan_inf_lines_points", nanInfLinesPoints},
};

} // namespace

std::span<const Scene> robustnessScenes() {
    return kScenes;
}

} // namespace conformance
