// Every primitive type of glBegin, drawn in window coordinates with a colour per vertex.
#include "scene_helpers.h"

#include <cmath>

namespace conformance {

namespace {

constexpr float kPi = 3.14159265f;

// Vertices around an ellipse centred in the canvas, a palette colour each.
void emitRing(const Canvas& canvas, int count, float radiusShare, float phase) {
    const float cx = canvas.width * 0.5f, cy = canvas.height * 0.5f;
    for (int i = 0; i < count; ++i) {
        const float angle = phase + 2 * kPi * i / count;
        setPaletteColour(i);
        glVertex2f(cx + std::cos(angle) * cx * radiusShare, cy + std::sin(angle) * cy * radiusShare);
    }
}

void points(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    const float sizes[] = {1, 2, 3, 4, 5, 8};
    for (int row = 0; row < 6; ++row) {
        glPointSize(sizes[row]);
        glBegin(GL_POINTS);
        for (int column = 0; column < 12; ++column) {
            setPaletteColour(row + column);
            // Positions step by 1/8 pixel so that centres land on and off pixel centres.
            glVertex2f(8 + column * 12.4f + column * 0.125f, 10 + row * 19.3f);
        }
        glEnd();
    }
}

void lines(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_LINES);
    const float cx = 80.3f, cy = 60.2f;
    for (int i = 0; i < 24; ++i) {
        const float angle = 2 * kPi * i / 24 + 0.05f;
        setPaletteColour(i);
        glVertex2f(cx + std::cos(angle) * 8, cy + std::sin(angle) * 8);
        setPaletteColour(i + 3);
        glVertex2f(cx + std::cos(angle) * 58, cy + std::sin(angle) * 55);
    }
    glEnd();
}

void linesWide(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    const float widths[] = {1, 2, 3, 5};
    for (int i = 0; i < 4; ++i) {
        glLineWidth(widths[i]);
        glBegin(GL_LINES);
        setPaletteColour(i);
        glVertex2f(10, 10 + i * 28.0f);
        setPaletteColour(i + 4);
        glVertex2f(150, 30 + i * 25.0f);
        glVertex2f(20 + i * 35.0f, 110); // steep lines too: the width is applied along x for them
        glVertex2f(30 + i * 33.0f, 5);
        glEnd();
    }
}

void lineStrip(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 30; ++i) {
        setPaletteColour(i);
        glVertex2f(5 + i * 5.1f, 60 + std::sin(i * 0.7f) * 50);
    }
    glEnd();
}

void lineLoop(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_LINE_LOOP);
    emitRing(canvas, 7, 0.9f, 0.1f);
    glEnd();
    glBegin(GL_LINE_LOOP); // a loop of two vertices is one line drawn twice
    setPaletteColour(3);
    glVertex2f(70, 60);
    glVertex2f(90, 64);
    glEnd();
}

void triangles(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 6; ++i) {
        const float x = 10 + (i % 3) * 50.0f, y = 10 + (i / 3) * 55.0f;
        setPaletteColour(i);
        glVertex2f(x, y);
        setPaletteColour(i + 1);
        glVertex2f(x + 45, y + 5);
        setPaletteColour(i + 2);
        glVertex2f(x + 15, y + 48);
    }
    glEnd();
}

void triangleStrip(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 16; ++i) {
        setPaletteColour(i);
        glVertex2f(6 + i * 9.7f, (i % 2 ? 95.0f : 25.0f) + i);
    }
    glEnd();
}

void triangleFan(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex2f(80, 60);
    emitRing(canvas, 9, 0.85f, 0.3f);
    glVertex2f(80 + 68, 60 + std::sin(0.3f) * 51); // close most of the way round
    glEnd();
}

// GL leaves open which diagonal splits a quad (llvmpipe and softpipe differ), so colours here are an
// affine function of position: every split then interpolates the same colour.
void quadVertex(const Canvas& canvas, float x, float y) {
    const float u = x / canvas.width, v = y / canvas.height;
    glColor3f(u, v, 1.0f - 0.5f * (u + v));
    glVertex2f(x, y);
}

void quads(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; ++i) {
        const float x = 8 + (i % 2) * 76.0f, y = 6 + (i / 2) * 58.0f;
        quadVertex(canvas, x, y);
        quadVertex(canvas, x + 66 - i * 4, y + 3);
        quadVertex(canvas, x + 60, y + 50);
        quadVertex(canvas, x + 6 + i * 3, y + 45);
    }
    glEnd();
}

void quadStrip(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 8; ++i) {
        setPaletteColour(2 * i);
        glVertex2f(8 + i * 20.5f, 15 + std::sin(i * 0.9f) * 8);
        setPaletteColour(2 * i + 1);
        glVertex2f(10 + i * 20.0f, 100 + std::cos(i * 0.8f) * 10);
    }
    glEnd();
}

void polygon(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_POLYGON);
    emitRing(canvas, 11, 0.8f, 0.2f);
    glEnd();
}

// With back faces culled, a strip or fan whose winding alternates wrongly loses every other triangle.
void stripFanWindingCulled(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 12; ++i) {
        setPaletteColour(i);
        glVertex2f(5 + i * 6.5f, i % 2 ? 110.0f : 64.0f);
    }
    glEnd();
    glBegin(GL_TRIANGLE_FAN); // counter-clockwise: front facing
    glColor3f(1, 1, 1);
    glVertex2f(120, 30);
    for (int i = 0; i < 7; ++i) {
        const float angle = -0.3f + i * 0.5f;
        setPaletteColour(i);
        glVertex2f(120 + std::cos(angle) * 36, 30 + std::sin(angle) * 26);
    }
    glEnd();
    glBegin(GL_TRIANGLE_FAN); // clockwise: culled entirely
    glColor3f(1, 0, 0);
    glVertex2f(40, 30);
    for (int i = 0; i < 7; ++i) {
        const float angle = 0.3f - i * 0.5f;
        glVertex2f(40 + std::cos(angle) * 30, 30 + std::sin(angle) * 26);
    }
    glEnd();
}

constexpr Scene kScenes[] = {
    {"points_sizes", points},
    {"lines", lines},
    {"lines_wide", linesWide},
    {"line_strip", lineStrip},
    {"line_loop", lineLoop},
    {"triangles", triangles},
    {"triangle_strip", triangleStrip},
    {"triangle_fan", triangleFan},
    {"quads", quads},
    {"quad_strip", quadStrip},
    {"polygon", polygon},
    {"strip_fan_winding_culled", stripFanWindingCulled},
};

} // namespace

std::span<const Scene> primitiveScenes() {
    return kScenes;
}

} // namespace conformance
