// Facing: culling, glFrontFace, polygon modes, edge flags; flat versus smooth shading with the
// provoking vertex of each primitive type; polygon stipple.
#include "lit_geometry.h"
#include "scene_helpers.h"

namespace conformance {

namespace {

// A grid of triangles that alternate between counter-clockwise and clockwise winding, plus a point,
// which culling never removes.
void drawMixedWindings() {
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 12; ++i) {
        const float x = 6 + (i % 4) * 38.0f, y = 6 + (i / 4) * 38.0f;
        const bool counterClockwise = (i + i / 4) % 2 == 0;
        setPaletteColour(i);
        glVertex2f(x, y);
        setPaletteColour(i + 4);
        glVertex2f(counterClockwise ? x + 34 : x + 6, counterClockwise ? y + 4 : y + 33);
        setPaletteColour(i + 8);
        glVertex2f(counterClockwise ? x + 6 : x + 34, counterClockwise ? y + 33 : y + 4);
    }
    glEnd();
    glColor3f(1, 1, 1);
    glPointSize(2);
    glBegin(GL_POINTS);
    glVertex2f(150.5f, 20.5f);
    glEnd();
}

template <GLenum CullFace, GLenum FrontFace> void culling(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_CULL_FACE);
    glCullFace(CullFace);
    glFrontFace(FrontFace);
    drawMixedWindings();
}

template <GLenum Mode> void polygonMode(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glPolygonMode(GL_FRONT_AND_BACK, Mode);
    glPointSize(3);
    drawMixedWindings();
    glBegin(GL_QUADS); // one quad and one polygon: outlines must not show internal diagonals
    glColor3f(1, 1, 1);
    glVertex2f(120, 80);
    glVertex2f(150, 82);
    glVertex2f(148, 110);
    glVertex2f(122, 104);
    glEnd();
}

void polygonModeFrontBack(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_FILL);
    drawMixedWindings();
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_POINT);
    glPointSize(2);
    glPushMatrix();
    glTranslatef(0, 4, 0);
    glScalef(1, 0.5f, 1);
    glTranslatef(0, 190, 0);
    drawMixedWindings();
    glPopMatrix();
}

// Edge flags hide the inner edges of a polygon split into triangles, as in a tessellated outline.
void edgeFlags(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    const float x = 20, y = 15;
    glColor3f(1, 0.3f, 0.3f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(x, y);
    glVertex2f(x + 100, y);
    glEdgeFlag(GL_FALSE); // the edge from this vertex to the next is interior
    glVertex2f(x + 100, y + 80);
    glColor3f(0.3f, 1, 0.3f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(x + 100, y + 80);
    glVertex2f(x, y + 80);
    glEdgeFlag(GL_FALSE);
    glVertex2f(x, y);
    glEnd();
    glEdgeFlag(GL_TRUE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(4);
    glBegin(GL_TRIANGLES); // edge flags hide vertices in point mode too
    glColor3f(0.4f, 0.6f, 1);
    glVertex2f(130, 20);
    glEdgeFlag(GL_FALSE);
    glVertex2f(150, 30);
    glEdgeFlag(GL_TRUE);
    glVertex2f(140, 60);
    glEnd();
}

void emitStripVertices(float x0, float y0, float y1, int count) {
    for (int i = 0; i < count; ++i) {
        setPaletteColour(i);
        glVertex2f(x0 + (i / 2) * 17.0f + (i % 2) * 3, i % 2 ? y1 : y0);
    }
}

// Flat shading takes the colour of the last vertex of each triangle, strip triangle and fan triangle.
void flatTriangles(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 6; ++i) {
        setPaletteColour(i * 3);
        glVertex2f(5 + i * 25.0f, 5);
        setPaletteColour(i * 3 + 1);
        glVertex2f(27 + i * 25.0f, 8);
        setPaletteColour(i * 3 + 2);
        glVertex2f(12 + i * 25.0f, 36);
    }
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    emitStripVertices(5, 42, 75, 16);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex2f(80, 81);
    for (int i = 0; i < 8; ++i) {
        setPaletteColour(i);
        glVertex2f(80 + (i - 4) * 19.0f, 118 - (i % 2) * 6.0f);
    }
    glEnd();
}

// Quads and quad strips take the last vertex of each quad; a polygon takes its first vertex.
void flatQuadsPolygon(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glShadeModel(GL_FLAT);
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; ++i) {
        for (int corner = 0; corner < 4; ++corner) {
            setPaletteColour(i * 4 + corner);
            const float cx[] = {0, 30, 28, 3}, cy[] = {0, 2, 32, 30};
            glVertex2f(6 + i * 38.0f + cx[corner], 4 + cy[corner]);
        }
    }
    glEnd();
    glBegin(GL_QUAD_STRIP);
    emitStripVertices(5, 42, 75, 16);
    glEnd();
    glBegin(GL_POLYGON);
    for (int i = 0; i < 6; ++i) {
        setPaletteColour(i + 3);
        const float px[] = {40, 120, 135, 110, 60, 30}, py[] = {82, 80, 100, 117, 116, 100};
        glVertex2f(px[i], py[i]);
    }
    glEnd();
}

// Lines take the colour of their second vertex, strip and loop segments likewise.
void flatLines(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glShadeModel(GL_FLAT);
    glLineWidth(2);
    glBegin(GL_LINES);
    for (int i = 0; i < 8; ++i) {
        setPaletteColour(i * 2);
        glVertex2f(5 + i * 19.0f, 5);
        setPaletteColour(i * 2 + 1);
        glVertex2f(15 + i * 19.0f, 38);
    }
    glEnd();
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 10; ++i) {
        setPaletteColour(i);
        glVertex2f(5 + i * 16.5f, i % 2 ? 75.0f : 45.0f);
    }
    glEnd();
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 5; ++i) {
        setPaletteColour(i + 5);
        const float px[] = {20, 140, 150, 80, 10}, py[] = {85, 82, 110, 117, 105};
        glVertex2f(px[i], py[i]);
    }
    glEnd();
}

void smoothShading(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1);
    glVertex2f(3, 3);
    glColor4f(0, 1, 0, 0.5f);
    glVertex2f(157, 20);
    glColor4f(0, 0, 1, 0);
    glVertex2f(60, 117);
    glEnd();
}

// A 32x32 stipple whose rows all differ (GL 1.5 section 3.5.2): diagonal bands of varying width, so
// a pattern anchored at the wrong row or column, or read with the wrong bit order, shows at once.
void setBandedStipple() {
    GLubyte pattern[128];
    for (int row = 0; row < 32; ++row)
        for (int byte = 0; byte < 4; ++byte)
            pattern[row * 4 + byte] = GLubyte(0xF0F0F0F0u >> ((row + byte * 3) % 8)) ^ GLubyte(row * 7);
    glPolygonStipple(pattern);
    glEnable(GL_POLYGON_STIPPLE);
}

// Stippled smooth and lit fills: a lit sphere (per-vertex lighting on triangle strips) over a
// smooth-shaded triangle; the canvas height (120) is not a multiple of 32, so the pattern's rows must
// count from the bottom of the window.
void polygonStippleLitSmooth(const Canvas& canvas) {
    clearAll(0.05f, 0.05f, 0.1f);
    usePixelCoordinates(canvas);
    setBandedStipple();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.2f, 0.1f);
    glVertex2f(3, 3);
    glColor3f(0.1f, 1, 0.3f);
    glVertex2f(157, 14);
    glColor3f(0.2f, 0.3f, 1);
    glVertex2f(40, 117);
    glEnd();
    useLitPerspective(canvas);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat position[4] = {-2, 3, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    setMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.9f, 0.7f, 0.2f, 1);
    setMaterial(GL_FRONT_AND_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
    glTranslatef(0.8f, 0, -6);
    drawSphere(1.7f, 28, 20);
}

// A stippled quad in front of a solid one with the depth test on: the holes of the front quad must
// leave the depth buffer alone, so the quad behind shows through exactly where the bits are 0. The
// second stippled quad takes its pattern from a display list compiled with GL_UNPACK_LSB_FIRST.
void polygonStippleDepth(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    setBandedStipple();
    glColor3f(1, 0.8f, 0.2f);
    drawRect(10, 8, 110, 100, 0.5f);
    const GLuint list = glGenLists(1);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glNewList(list, GL_COMPILE);
    setBandedStipple();
    glEndList();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glCallList(list);
    glColor3f(0.2f, 0.9f, 1);
    drawRect(70, 30, 150, 112, 0.2f);
    glDisable(GL_POLYGON_STIPPLE);
    glColor3f(0.6f, 0.1f, 0.7f);
    drawRect(0, 0, 160, 120, -0.3f); // behind both (larger z is nearer)
    glDeleteLists(list, 1);
}

constexpr Scene kScenes[] = {
    {"cull_back", culling<GL_BACK, GL_CCW>},
    {"cull_front", culling<GL_FRONT, GL_CCW>},
    {"cull_front_and_back", culling<GL_FRONT_AND_BACK, GL_CCW>},
    {"cull_back_front_face_cw", culling<GL_BACK, GL_CW>},
    {"polygon_mode_line", polygonMode<GL_LINE>},
    {"polygon_mode_point", polygonMode<GL_POINT>},
    {"polygon_mode_front_back", polygonModeFrontBack},
    {"edge_flags", edgeFlags},
    {"flat_triangles", flatTriangles},
    {"flat_quads_polygon", flatQuadsPolygon},
    {"flat_lines", flatLines},
    {"smooth_shading", smoothShading},
    {"polygon_stipple_lit_smooth", polygonStippleLitSmooth},
    {"polygon_stipple_depth", polygonStippleDepth},
};

} // namespace

std::span<const Scene> polygonScenes() {
    return kScenes;
}

} // namespace conformance
