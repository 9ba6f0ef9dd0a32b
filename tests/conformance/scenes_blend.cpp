// GL 1.4 blending (section 4.1.7): the equations SUBTRACT, REVERSE_SUBTRACT, MIN and MAX, the
// constant-colour factors, separate RGB and alpha functions and equations, over destinations whose
// colour and alpha both vary, so every factor meets every value.
#include "scene_helpers.h"

#include <GL/glext.h>

#include <cstdint>
#include <vector>

namespace conformance {

namespace {

struct Rgba {
    float r, g, b, a;
};

// A rectangle whose colour is affine in position (the same whichever diagonal splits the quad):
// `base` at the bottom left, plus `across` at the right edge and `up` at the top edge.
void drawAffineRect(float left, float bottom, float right, float top, Rgba base, Rgba across, Rgba up) {
    const float u[4] = {0, 1, 1, 0}, v[4] = {0, 0, 1, 1};
    glBegin(GL_QUADS);
    for (int corner = 0; corner < 4; ++corner) {
        const float s = u[corner], t = v[corner];
        glColor4f(base.r + s * across.r + t * up.r, base.g + s * across.g + t * up.g,
                  base.b + s * across.b + t * up.b, base.a + s * across.a + t * up.a);
        glVertex2f(left + s * (right - left), bottom + t * (top - bottom));
    }
    glEnd();
}

// The destination, written by glDrawPixels so that its bytes are exact in both drivers (interpolated
// colours may round a value near k + 0.5 either way, which blending would carry): colour and alpha
// ramps in both directions, alpha from 25 to 228.
void drawDestination(const Canvas& canvas) {
    std::vector<uint8_t> pixels(size_t(canvas.width) * canvas.height * 4);
    for (int y = 0; y < canvas.height; ++y) {
        for (int x = 0; x < canvas.width; ++x) {
            uint8_t* pixel = &pixels[(size_t(y) * canvas.width + x) * 4];
            pixel[0] = uint8_t(230 - x * 200 / canvas.width);
            pixel[1] = uint8_t(25 + x * 180 / canvas.width + y * 40 / canvas.height);
            pixel[2] = uint8_t(76 + x * 50 / canvas.width + y * 115 / canvas.height);
            pixel[3] = uint8_t(25 + x * 203 / canvas.width);
        }
    }
    glDisable(GL_BLEND);
    glRasterPos2i(0, 0);
    glDrawPixels(canvas.width, canvas.height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
}

struct BlendCell {
    GLenum equationRGB, equationAlpha;
    GLenum srcRGB, dstRGB, srcAlpha, dstAlpha;
};

// Four columns by three rows of 40x40 cells; the source ramps run against the destination's.
void drawCells(const BlendCell* cells, int count) {
    glEnable(GL_BLEND);
    for (int i = 0; i < count; ++i) {
        const BlendCell& cell = cells[i];
        glBlendEquationSeparate(cell.equationRGB, cell.equationAlpha);
        glBlendFuncSeparate(cell.srcRGB, cell.dstRGB, cell.srcAlpha, cell.dstAlpha);
        const float x = float(i % 4) * 40.0f, y = float(i / 4) * 40.0f;
        drawAffineRect(x + 2, y + 2, x + 38, y + 38, {0.1f, 0.8f, 0.4f, 0.95f}, {0.8f, -0.6f, 0.3f, -0.9f},
                       {0.0f, 0.1f, -0.4f, 0.0f});
    }
}

// The five equations, with factors where they count (MIN and MAX ignore them).
void blendEquations(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    drawDestination(canvas);
    constexpr BlendCell kCells[] = {
        {GL_FUNC_SUBTRACT, GL_FUNC_SUBTRACT, GL_ONE, GL_ONE, GL_ONE, GL_ONE},
        {GL_FUNC_SUBTRACT, GL_FUNC_SUBTRACT, GL_SRC_ALPHA, GL_DST_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA},
        {GL_FUNC_REVERSE_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_ONE, GL_ONE, GL_ONE, GL_ONE},
        {GL_FUNC_REVERSE_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_SRC_COLOR, GL_ONE_MINUS_DST_COLOR,
         GL_SRC_ALPHA, GL_ONE},
        {GL_MIN, GL_MIN, GL_ONE, GL_ONE, GL_ONE, GL_ONE},
        {GL_MAX, GL_MAX, GL_ZERO, GL_ZERO, GL_ZERO, GL_ZERO},
        {GL_MIN, GL_MAX, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE},
        {GL_MAX, GL_FUNC_ADD, GL_ONE, GL_ONE, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
        {GL_FUNC_ADD, GL_MIN, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE},
        {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA, GL_DST_ALPHA},
        {GL_FUNC_SUBTRACT, GL_FUNC_ADD, GL_SRC_ALPHA_SATURATE, GL_ONE, GL_SRC_ALPHA_SATURATE, GL_ZERO},
        {GL_FUNC_REVERSE_SUBTRACT, GL_MAX, GL_DST_COLOR, GL_SRC_COLOR, GL_ONE_MINUS_DST_ALPHA, GL_ONE},
    };
    drawCells(kCells, 12);
}

// The constant colour in every factor that reads it, alone and beside the other factors; the colour
// is given out of [0, 1] in some channels, which GL 1.4 clamps when it is specified.
void blendConstantColour(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    drawDestination(canvas);
    glBlendColor(0.3f, 0.65f, 0.9f, 0.45f);
    constexpr BlendCell kFirstRows[] = {
        {GL_FUNC_ADD, GL_FUNC_ADD, GL_CONSTANT_COLOR, GL_ZERO, GL_CONSTANT_COLOR, GL_ZERO},
        {GL_FUNC_ADD, GL_FUNC_ADD, GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_COLOR, GL_ONE, GL_ZERO},
        {GL_FUNC_ADD, GL_FUNC_ADD, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_CONSTANT_ALPHA,
         GL_ONE_MINUS_CONSTANT_ALPHA},
        {GL_FUNC_SUBTRACT, GL_FUNC_ADD, GL_ONE, GL_ONE_MINUS_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA,
         GL_CONSTANT_ALPHA},
        {GL_FUNC_REVERSE_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_CONSTANT_ALPHA, GL_ONE, GL_ONE,
         GL_CONSTANT_COLOR},
        {GL_FUNC_ADD, GL_FUNC_ADD, GL_SRC_ALPHA, GL_CONSTANT_COLOR, GL_DST_ALPHA,
         GL_ONE_MINUS_CONSTANT_COLOR},
        {GL_FUNC_ADD, GL_FUNC_ADD, GL_ONE_MINUS_CONSTANT_ALPHA, GL_DST_COLOR, GL_ZERO, GL_ONE},
        {GL_MAX, GL_FUNC_ADD, GL_CONSTANT_COLOR, GL_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ZERO},
    };
    drawCells(kFirstRows, 8);
    glBlendColor(1.5f, -0.5f, 0.5f, 2.0f); // clamped to (1, 0, 0.5, 1)
    constexpr BlendCell kClamped[] = {
        {GL_FUNC_ADD, GL_FUNC_ADD, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA,
         GL_ZERO},
        {GL_FUNC_ADD, GL_FUNC_ADD, GL_ONE_MINUS_CONSTANT_ALPHA, GL_CONSTANT_ALPHA, GL_ONE, GL_ZERO},
        {GL_FUNC_SUBTRACT, GL_FUNC_SUBTRACT, GL_CONSTANT_COLOR, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE},
        {GL_FUNC_ADD, GL_FUNC_ADD, GL_ZERO, GL_CONSTANT_COLOR, GL_ZERO, GL_ONE_MINUS_CONSTANT_ALPHA},
    };
    glPushMatrix();
    glTranslatef(0, 80, 0);
    drawCells(kClamped, 4);
    glPopMatrix();
}

constexpr Scene kScenes[] = {
    {"blend_equations", blendEquations},
    {"blend_constant_colour", blendConstantColour},
};

} // namespace

std::span<const Scene> blendScenes() {
    return kScenes;
}

} // namespace conformance
