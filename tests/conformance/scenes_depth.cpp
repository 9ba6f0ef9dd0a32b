// Depth test functions, depth mask, clear depth and glDepthRange.
#include "scene_helpers.h"

namespace conformance {

namespace {

// A quad whose depth ramps from zLeft to zRight across the canvas, between two heights.
void depthRamp(const Canvas& canvas, float bottom, float top, float zLeft, float zRight) {
    glBegin(GL_QUADS);
    glVertex3f(4, bottom, zLeft);
    glVertex3f(canvas.width - 4.0f, bottom, zRight);
    glVertex3f(canvas.width - 4.0f, top, zRight);
    glVertex3f(4, top, zLeft);
    glEnd();
}

// Surface A is drawn with LESS; then, under the function tested, surface B (crossing A) over the whole
// height and an exact copy of A over the bottom half, which checks that equal depths compare equal.
template <GLenum Func> void depthFunc(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3f(0.2f, 0.4f, 1.0f);
    depthRamp(canvas, 10, 110, -0.8f, 0.8f);
    glDepthFunc(Func);
    glColor3f(1.0f, 0.3f, 0.2f);
    depthRamp(canvas, 40, 115, 0.7f, -0.7f);
    glColor3f(0.9f, 0.9f, 0.1f);
    depthRamp(canvas, 10, 60, -0.8f, 0.8f);
    // Where nothing was drawn yet the buffer still holds the clear depth of 1.
    glColor3f(0.2f, 1.0f, 0.3f);
    depthRamp(canvas, 112, 119, 1.0f, 0.2f);
}

// Nothing written to depth while the mask is off: the far surface drawn next still shows through.
void depthMask(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glColor3f(1, 0.2f, 0.2f);
    depthRamp(canvas, 10, 110, -0.5f, -0.5f);
    glDepthMask(GL_TRUE);
    glColor3f(0.2f, 0.4f, 1);
    depthRamp(canvas, 30, 90, 0.5f, 0.5f);
    glColor3f(0.2f, 1, 0.2f); // behind the blue surface, in front of the unwritten red one
    depthRamp(canvas, 50, 70, 0.6f, 0.0f);
}

// Clearing depth to 0.5 lets only geometry nearer than the middle of the range through.
void depthClearValue(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    glClearColor(0, 0, 0, 1);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(1, 0.6f, 0.1f);
    depthRamp(canvas, 20, 100, -0.9f, 0.9f);
}

// A reversed depth range turns the depth test around; a narrow range squeezes two surfaces together.
void depthRange(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthRange(1.0, 0.0);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_GREATER);
    glColor3f(0.2f, 0.4f, 1);
    depthRamp(canvas, 10, 60, -0.8f, 0.8f);
    glColor3f(1, 0.3f, 0.2f);
    depthRamp(canvas, 10, 60, 0.6f, -0.6f);

    glClearDepth(1.0);
    glDepthFunc(GL_LESS);
    glDepthRange(0.4, 0.6);
    glColor3f(0.2f, 1, 0.3f);
    depthRamp(canvas, 65, 115, -0.8f, 0.8f);
    glDepthRange(0.45, 0.5); // a flat surface at window depth 0.475 cuts the ramp at a third of the width
    glColor3f(1, 1, 0.2f);
    depthRamp(canvas, 70, 110, 0.0f, 0.0f);
}

constexpr Scene kScenes[] = {
    {"depth_func_never", depthFunc<GL_NEVER>},
    {"depth_func_less", depthFunc<GL_LESS>},
    {"depth_func_equal", depthFunc<GL_EQUAL>},
    {"depth_func_lequal", depthFunc<GL_LEQUAL>},
    {"depth_func_greater", depthFunc<GL_GREATER>},
    {"depth_func_notequal", depthFunc<GL_NOTEQUAL>},
    {"depth_func_gequal", depthFunc<GL_GEQUAL>},
    {"depth_func_always", depthFunc<GL_ALWAYS>},
    {"depth_mask", depthMask},
    {"depth_clear_value", depthClearValue},
    {"depth_range", depthRange},
};

} // namespace

std::span<const Scene> depthScenes() {
    return kScenes;
}

} // namespace conformance
