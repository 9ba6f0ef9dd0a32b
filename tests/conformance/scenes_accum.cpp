// The accumulation buffer (GL 1.5 section 4.2.4): glAccum's five operations, glClearAccum and the
// scissored glClear of the accumulation buffer. Each scene asks for accumBits 16 (Mesa 22 keeps
// 16-bit signed normalized channels). Colours come from triangles whose colours, alpha included,
// are affine in position, so every 8-bit value turns up and the truncations of each operation show.
#include "scene_helpers.h"

namespace conformance {

namespace {

constexpr int kAccumBits = 16;

// Two triangles over [left, right] x [bottom, top], each channel affine in x and y (alpha too).
void drawAffineRect(float left, float bottom, float right, float top) {
    const float corners[4][2] = {{left, bottom}, {right, bottom}, {right, top}, {left, top}};
    glBegin(GL_TRIANGLE_FAN);
    for (const auto& corner : corners) {
        const float u = (corner[0] - left) / (right - left), v = (corner[1] - bottom) / (top - bottom);
        // Affine: the fourth corner is the sum of two minus the first.
        glColor4f(0.05f + 0.9f * u, 0.93f - 0.77f * v, 0.2f + 0.5f * u + 0.3f * v, 1.0f - 0.9f * u);
        glVertex2f(corner[0], corner[1]);
    }
    glEnd();
}

// Motion blur: four frames of a moving rectangle over a fixed one, each added with GL_ACCUM 0.25,
// then GL_RETURN 1.0 (the classic use; every value passes through four truncations).
void accumMotionBlur(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    glClearAccum(0, 0, 0, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (int frame = 0; frame < 4; ++frame) {
        clearAll(0.1f, 0.15f, 0.3f);
        drawAffineRect(0, 0, float(canvas.width), 40);
        const float shift = 11.3f * float(frame);
        drawAffineRect(10 + shift, 30, 80 + shift, 110);
        glAccum(GL_ACCUM, 0.25f);
    }
    glAccum(GL_RETURN, 1.0f);
}

// GL_LOAD, then GL_MULT and GL_ADD with negative values and values past 1, in four scissored
// columns; each column returned at a different scale, so negative sums and sums beyond 1.0 (where
// Mesa's 16 bits wrap) show up in the colour buffer.
void accumLoadMultAdd(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    drawAffineRect(0, 0, float(canvas.width), float(canvas.height));
    glAccum(GL_LOAD, 0.8f);
    glEnable(GL_SCISSOR_TEST);
    struct Column {
        float mult, add, returnScale;
    };
    const Column columns[4] = {
        {-0.6f, 0.7f, 1.0f}, {1.7f, -0.3f, 1.0f}, {0.45f, -0.9f, -1.0f}, {1.3f, 0.2f, 0.7f}};
    for (int k = 0; k < 4; ++k) {
        glScissor(k * 40, 0, 40, canvas.height);
        glAccum(GL_MULT, columns[k].mult);
        glAccum(GL_ADD, columns[k].add);
        glAccum(GL_RETURN, columns[k].returnScale);
    }
    // GL_LOAD past 1.0 wraps in Mesa's 16 bits; a band across the top shows it.
    glScissor(0, 100, canvas.width, 20);
    glAccum(GL_LOAD, 1.6f);
    glAccum(GL_RETURN, 0.5f);
}

// GL_RETURN clamps to [0, 1] and writes only the channels glColorMask lets through.
void accumReturnClamp(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.3f, 0.3f, 0.3f);
    drawAffineRect(0, 0, float(canvas.width), float(canvas.height));
    glAccum(GL_LOAD, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    const float scales[4] = {2.5f, -1.0f, 0.6f, 1.33f};
    for (int k = 0; k < 4; ++k) {
        glScissor(0, k * 30, canvas.width, 30);
        if (k == 3) glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
        glAccum(GL_RETURN, scales[k]);
    }
}

// glClear(GL_ACCUM_BUFFER_BIT) honours the scissor box; clear values are clamped to [-1, 1] (1.5
// and -2 below); GL_ACCUM then adds the colour on top, and two scales return it.
void accumClearScissored(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glClearAccum(0.2f, 0.5f, -0.4f, 0.9f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(20, 15, 70, 50);
    glClearAccum(1.5f, -2.0f, 0.33f, 0.05f);
    glClear(GL_ACCUM_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glScissor(100, 40, 200, 200); // partly outside the window
    glClearAccum(-0.25f, 0.75f, 0.6f, -1.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    drawAffineRect(0, 0, float(canvas.width), float(canvas.height));
    glAccum(GL_ACCUM, 0.5f);
    glAccum(GL_RETURN, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 60, 30);
    glAccum(GL_RETURN, -1.5f);
}

// A display list holds glAccum and glClearAccum; glPushAttrib(GL_ACCUM_BUFFER_BIT) restores the clear
// value (the second clear uses the pushed 0.4, not the 0.9 set inside).
void accumListAndAttrib(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    drawAffineRect(0, 0, float(canvas.width), float(canvas.height));
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glAccum(GL_ACCUM, 0.3f);
    glClearAccum(0.4f, 0.1f, 0.2f, 0.3f);
    glEndList();
    glClear(GL_ACCUM_BUFFER_BIT);
    glCallList(list);
    glPushAttrib(GL_ACCUM_BUFFER_BIT);
    glClearAccum(0.9f, 0.9f, 0.9f, 0.9f);
    glPopAttrib();
    glEnable(GL_SCISSOR_TEST);
    glScissor(80, 0, 80, canvas.height);
    glClear(GL_ACCUM_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glAccum(GL_RETURN, 1.2f);
    glDeleteLists(list, 1);
}

constexpr Scene kScenes[] = {
    {"accum_motion_blur", accumMotionBlur, kAccumBits},
    {"accum_load_mult_add", accumLoadMultAdd, kAccumBits},
    {"accum_return_clamp", accumReturnClamp, kAccumBits},
    {"accum_clear_scissored", accumClearScissored, kAccumBits},
    {"accum_list_and_attrib", accumListAndAttrib, kAccumBits},
};

} // namespace

std::span<const Scene> accumScenes() {
    return kScenes;
}

} // namespace conformance
