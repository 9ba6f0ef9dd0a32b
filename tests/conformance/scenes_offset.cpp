// Polygon offset (GL 1.5 section 3.5.5), line stipple (3.4.2) and glPushAttrib / glPopAttrib
// (6.1.14) in the middle of a scene. Fill scenes and line scenes are kept apart (README: softpipe's
// line differences would loosen a fill check).
#include "scene_helpers.h"

namespace conformance {

namespace {

// A quad tilted about the x axis, so its depth varies down the canvas and offset's slope term counts.
void drawTiltedQuad(float left, float bottom, float right, float top) {
    glBegin(GL_QUADS);
    glVertex3f(left, bottom, -0.6f);
    glVertex3f(right, bottom, -0.6f);
    glVertex3f(right, top, 0.7f);
    glVertex3f(left, top, 0.7f);
    glEnd();
}

// The base in red, then a coplanar decal in its middle: without offset the decal z-fights.
template <GLenum DepthFunc, int Factor, int Units> void coplanarDecal(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(DepthFunc);
    glColor3f(0.9f, 0.2f, 0.2f);
    drawTiltedQuad(10, 10, 150, 110);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(float(Factor), float(Units));
    glColor3f(0.2f, 0.4f, 0.9f);
    glBegin(GL_TRIANGLES); // the decal lies in the base's plane: z = -0.6 + 1.3 (y - 10) / 100
    const float ys[3] = {30, 30, 95};
    const float xs[3] = {30, 130, 80};
    for (int i = 0; i < 3; ++i)
        glVertex3f(xs[i], ys[i], -0.6f + 1.3f * (ys[i] - 10) / 100);
    glEnd();
}

// The base pushed back instead (positive offset), the decal drawn plain with GL_LESS.
void offsetBasePushedBack(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1, 1);
    glColor3f(0.3f, 0.8f, 0.3f);
    drawTiltedQuad(10, 10, 150, 110);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColor3f(0.9f, 0.9f, 0.2f);
    drawTiltedQuad(40, 10, 120, 110);
}

// A large offset pushes part of a surface past the far plane: depth saturates, nothing wraps.
void offsetSaturates(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glColor3f(0.8f, 0.5f, 0.2f);
    drawRect(80, 10, 150, 110, -0.99f); // near the far plane (z_window = 0.995)
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0, 100000); // + 0.0119
    glColor3f(0.2f, 0.8f, 0.8f);
    drawTiltedQuad(10, 10, 150, 110);
}

// A mesh filled with offset pushed back, then its wireframe drawn on top with GL_LEQUAL.
void wireframeOverFill(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    const auto mesh = [] {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= 6; ++i) {
            const float x = 12 + i * 22.0f;
            glVertex3f(x, 15, -0.5f + 0.1f * i);
            glVertex3f(x + 8, 105, 0.4f - 0.05f * i);
        }
        glEnd();
    };
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1, 1);
    glColor3f(0.25f, 0.25f, 0.6f);
    mesh();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 1);
    mesh();
}

// Polygon-mode lines and points pulled forward by GL_POLYGON_OFFSET_LINE / _POINT over a coplanar fill.
void offsetLineAndPointModes(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3f(0.5f, 0.2f, 0.2f);
    drawTiltedQuad(10, 10, 150, 110);
    glPolygonOffset(-1, -2);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 0.3f);
    drawTiltedQuad(10, 10, 80, 110);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3);
    glColor3f(0.3f, 1, 1);
    drawTiltedQuad(90, 20, 140, 100);
}

void stippledLines(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_LINE_STIPPLE);
    const unsigned short patterns[] = {0x0F0F, 0xAAAA, 0x00FF, 0x1C47, 0x8001};
    for (int factor = 1; factor <= 3; ++factor) {
        for (int p = 0; p < 5; ++p) {
            glLineStipple(factor, patterns[p]);
            setPaletteColour(p + factor);
            const float y = 6.5f + ((factor - 1) * 5 + p) * 7.0f;
            glBegin(GL_LINES); // the pattern restarts at every line of GL_LINES
            glVertex2f(4.5f, y);
            glVertex2f(100.5f, y + 2.3f);
            glVertex2f(155.3f, y + 1); // drawn right to left
            glVertex2f(108.2f, y + 5.7f);
            glEnd();
        }
    }
}

void stippledStripsAndLoops(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_LINE_STIPPLE);
    for (int factor = 1; factor <= 3; ++factor) {
        const float x = 8 + (factor - 1) * 52.0f;
        glLineStipple(factor, 0x3F07);
        setPaletteColour(factor);
        glBegin(GL_LINE_STRIP); // the pattern continues from segment to segment
        glVertex2f(x, 8.5f);
        glVertex2f(x + 40.3f, 14.2f);
        glVertex2f(x + 12.6f, 40.7f);
        glVertex2f(x + 44.5f, 55.5f);
        glEnd();
        glLineStipple(factor, 0xF0F3);
        setPaletteColour(factor + 3);
        glBegin(GL_LINE_LOOP); // the closing segment too
        glVertex2f(x + 2.5f, 64.5f);
        glVertex2f(x + 44.5f, 70.25f);
        glVertex2f(x + 38.5f, 112.5f);
        glVertex2f(x + 6.75f, 100.5f);
        glEnd();
    }
}

// Stippled outlines of polygon mode GL_LINE: gallium's edge order and restarts per triangle / quad.
void stippledPolygonOutlines(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0F3F);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 0.8f, 0.4f);
    glBegin(GL_TRIANGLES);
    glVertex2f(10.5f, 10.5f);
    glVertex2f(70.5f, 14.5f);
    glVertex2f(30.5f, 55.5f);
    glVertex2f(90.5f, 10.5f);
    glVertex2f(150.5f, 20.5f);
    glVertex2f(120.5f, 55.5f);
    glEnd();
    glColor3f(0.4f, 0.8f, 1);
    glBegin(GL_QUADS);
    glVertex2f(10.5f, 65.5f);
    glVertex2f(70.5f, 65.5f);
    glVertex2f(70.5f, 110.5f);
    glVertex2f(10.5f, 110.5f);
    glVertex2f(90.5f, 65.5f);
    glVertex2f(150.5f, 70.5f);
    glVertex2f(145.5f, 112.5f);
    glVertex2f(95.5f, 105.5f);
    glEnd();
}

// glPushAttrib in the middle of a scene: state changed inside the push is undone by the pop.
void pushPopAttribMidScene(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.1f, 0.1f, 0.1f);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.8f, 0.3f, 0.3f);
    drawRect(10, 10, 70, 110, 0.2f);
    glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_SCISSOR_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthFunc(GL_ALWAYS);
    glEnable(GL_SCISSOR_TEST);
    glScissor(20, 20, 100, 60);
    glColor4f(0.2f, 0.9f, 0.3f, 0.5f);
    drawRect(40, 30, 140, 100, 0.5f);
    glPopAttrib();
    // Back to red, no blend, GL_LESS, no scissor: behind the first rectangle, in front elsewhere.
    drawRect(50, 5, 150, 50, 0.4f);
    glPushAttrib(GL_VIEWPORT_BIT | GL_TRANSFORM_BIT);
    glViewport(100, 70, 60, 50);
    glMatrixMode(GL_PROJECTION);
    glColor3f(0.3f, 0.3f, 0.9f);
    glPopAttrib();
    glLoadIdentity(); // the modelview matrix again: GL_TRANSFORM_BIT restored the matrix mode
    drawRect(100, 80, 150, 115, -0.5f); // in pixel coordinates: the viewport came back
}

const Scene kScenes[] = {
    {"offset_decal_lequal", coplanarDecal<GL_LEQUAL, -1, -1>},
    {"offset_decal_less", coplanarDecal<GL_LESS, -1, -1>},
    {"offset_decal_less_units_only", coplanarDecal<GL_LESS, 0, -4>},
    {"offset_decal_none", coplanarDecal<GL_LESS, 0, 0>},
    {"offset_base_pushed_back", offsetBasePushedBack},
    {"offset_saturates", offsetSaturates},
    {"offset_wireframe_over_fill", wireframeOverFill},
    {"offset_line_point_modes", offsetLineAndPointModes},
    {"stipple_lines", stippledLines},
    {"stipple_strips_loops", stippledStripsAndLoops},
    {"stipple_polygon_outlines", stippledPolygonOutlines},
    {"attrib_push_pop_mid_scene", pushPopAttribMidScene},
};

} // namespace

std::span<const Scene> offsetScenes() {
    return kScenes;
}

} // namespace conformance
