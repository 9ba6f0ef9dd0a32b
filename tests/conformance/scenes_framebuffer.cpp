// Per-fragment writes that are not tests: scissor, colour mask, depth-only and masked clears.
#include "scene_helpers.h"

namespace conformance {

namespace {

void gradientQuad(const Canvas& canvas) {
    drawGradientRect(0, 0, float(canvas.width), float(canvas.height));
}

// The scissor box limits drawing and clearing alike; a box partly outside the window is clamped.
void scissor(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 15, 70, 50);
    gradientQuad(canvas);
    glScissor(120, 80, 100, 100);
    glClearColor(0.2f, 0.4f, 0.9f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(90, 20, 1, 90); // one column wide
    gradientQuad(canvas);
    glScissor(-20, 100, 60, 10);
    glClearColor(1, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
}

// Four quarters, each drawn with a different channel mask over a grey background; the mask applies to
// clears as well.
void colourMask(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.5f, 0.5f, 0.5f);
    const GLboolean masks[4][4] = {
        {GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE},
        {GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE},
        {GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE},
        {GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE},
    };
    for (int quarter = 0; quarter < 4; ++quarter) {
        const float x = (quarter % 2) * 80.0f, y = (quarter / 2) * 60.0f;
        glColorMask(masks[quarter][0], masks[quarter][1], masks[quarter][2], masks[quarter][3]);
        glColor4f(1, 0.9f, 0.1f, 0.25f);
        drawRect(x + 5, y + 5, x + 75, y + 40);
    }
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    glClearColor(1, 0, 1, 0);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 45, 160, 10);
    glClear(GL_COLOR_BUFFER_BIT);
}

// Clearing depth alone leaves colour; clearing colour alone leaves depth, which then still tests.
void clearVariants(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.1f, 0.1f, 0.3f);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.9f, 0.5f, 0.1f);
    drawRect(10, 10, 150, 110, -0.5f);
    glClearColor(0.0f, 0.3f, 0.0f, 1);
    glClear(GL_COLOR_BUFFER_BIT); // depth still holds the rectangle
    glColor3f(1, 1, 1);
    drawRect(0, 50, 160, 70, 0.0f); // fails the depth test inside the old rectangle
    glClear(GL_DEPTH_BUFFER_BIT);
    glColor3f(0.3f, 0.6f, 1);
    drawRect(60, 0, 100, 120, 0.5f); // passes everywhere now
    glClearColor(1, 0, 0, 1);
    glClear(GL_STENCIL_BUFFER_BIT); // touches no colour
}

constexpr Scene kScenes[] = {
    {"scissor", scissor},
    {"colour_mask", colourMask},
    {"clear_variants", clearVariants},
};

} // namespace

std::span<const Scene> framebufferScenes() {
    return kScenes;
}

} // namespace conformance
