#include "scene_helpers.h"

namespace conformance {

void usePixelCoordinates(const Canvas& canvas) {
    glViewport(0, 0, canvas.width, canvas.height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, canvas.width, 0, canvas.height, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void clearAll(float red, float green, float blue) {
    glClearColor(red, green, blue, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

namespace {

constexpr float kPalette[][3] = {
    {1.0f, 0.2f, 0.2f}, {0.2f, 1.0f, 0.2f}, {0.3f, 0.4f, 1.0f}, {1.0f, 1.0f, 0.2f},
    {1.0f, 0.3f, 1.0f}, {0.2f, 1.0f, 1.0f}, {1.0f, 0.6f, 0.1f}, {0.6f, 0.3f, 1.0f},
    {0.9f, 0.9f, 0.9f}, {0.5f, 0.8f, 0.3f}, {0.8f, 0.4f, 0.5f}, {0.3f, 0.6f, 0.7f},
};
constexpr int kPaletteSize = sizeof kPalette / sizeof kPalette[0];

} // namespace

const float* paletteColour(int index) {
    return kPalette[((index % kPaletteSize) + kPaletteSize) % kPaletteSize];
}

void setPaletteColour(int index) {
    glColor3fv(paletteColour(index));
}

void drawPixelBlock(int left, int bottom, int width, int height, const std::uint8_t* rgba) {
    glPointSize(1.0f);
    glBegin(GL_POINTS);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            glColor4ubv(rgba + (std::size_t(y) * width + x) * 4);
            glVertex2f(left + x + 0.5f, bottom + y + 0.5f);
        }
    }
    glEnd();
}

void drawGradientRect(float left, float bottom, float right, float top) {
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex2f(left, bottom);
    glColor3f(0, 1, 0);
    glVertex2f(right, bottom);
    glColor3f(0, 1, 1);
    glVertex2f(right, top);
    glColor3f(1, 0, 1);
    glVertex2f(left, top);
    glEnd();
}

void drawRect(float left, float bottom, float right, float top, float z) {
    glBegin(GL_QUADS);
    glVertex3f(left, bottom, z);
    glVertex3f(right, bottom, z);
    glVertex3f(right, top, z);
    glVertex3f(left, top, z);
    glEnd();
}

} // namespace conformance
