// Evaluators (GL 1.5 section 5.1): curves drawn with glEvalMesh1, Bezier patches with glEvalMesh2 in
// every mode, evaluated colours, normals (GL_AUTO_NORMAL and GL_MAP2_NORMAL), texture coordinates, a
// rational (GL_MAP2_VERTEX_4) patch, glEvalCoord inside glBegin/glEnd and maps compiled into a list.
// Off-centre odd coordinates keep edges away from pixel centres, where the two Mesa drivers differ.
#include "lit_geometry.h"
#include "scene_helpers.h"

#include <cstdint>
#include <vector>

namespace conformance {

namespace {

// A bicubic patch over [-1.3, 1.3]^2 in x and y whose height z bulges towards the viewer in the middle
// and dips at two corners: 4 x 4 control points, u along x, v along y.
std::vector<GLfloat> bulgingPatch() {
    const float heights[4][4] = {{-0.6f, 0.1f, 0.2f, 0.3f},
                                 {0.0f, 1.1f, 0.9f, 0.1f},
                                 {0.1f, 1.0f, 1.3f, 0.0f},
                                 {0.3f, 0.2f, -0.1f, -0.7f}};
    std::vector<GLfloat> points;
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
            points.push_back(-1.3f + 0.8667f * float(i));
            points.push_back(-1.3f + 0.8667f * float(j));
            points.push_back(heights[i][j]);
        }
    }
    return points;
}

// The patch seen from in front, tilted a little, 3.7 units away.
void viewPatch(const Canvas& canvas) {
    useLitPerspective(canvas);
    glTranslatef(0.03f, -0.02f, -3.7f);
    glRotatef(-28.0f, 1, 0, 0);
    glRotatef(17.0f, 0, 0, 1);
}

void lightForPatch() {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    setLight(GL_LIGHT0, GL_POSITION, 0.4f, 0.7f, 1.0f, 0.0f);
    setLight(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.85f, 0.8f, 1.0f);
    setLight(GL_LIGHT0, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    setMaterial(GL_FRONT_AND_BACK, GL_AMBIENT, 0.15f, 0.1f, 0.2f, 1.0f);
    setMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.3f, 0.6f, 0.9f, 1.0f);
    setMaterial(GL_FRONT_AND_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    setMaterial(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f, 0, 0, 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
}

// A cubic curve with a colour ramp, drawn as a line strip of 23 segments, then as its 24 points.
void evalCurveLines(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    const GLfloat positions[] = {10.3f, 12.7f, 0, 40.6f, 118.2f, 0, 112.4f, -20.1f, 0, 151.3f, 101.7f, 0};
    const GLfloat colours[] = {1, 0.2f, 0.1f, 1, 0.1f, 0.9f, 0.3f, 1, 0.2f, 0.3f, 1, 1};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, positions);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 3, colours);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(23, 0, 1);
    glEvalMesh1(GL_LINE, 0, 23);
    glTranslatef(0.0f, -6.0f, 0.0f);
    glPointSize(3.0f);
    glEvalMesh1(GL_POINT, 2, 21);
}

// The bicubic patch lit with GL_AUTO_NORMAL: normals from the cross product of the derivatives.
void evalPatchLitAutoNormal(const Canvas& canvas) {
    clearAll(0.05f, 0.05f, 0.1f);
    viewPatch(canvas);
    lightForPatch();
    const std::vector<GLfloat> points = bulgingPatch();
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, points.data());
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(17, 0, 1, 13, 0, 1);
    glEvalMesh2(GL_FILL, 0, 17, 0, 13);
}

// The same patch, flat-looking normals from a GL_MAP2_NORMAL map instead, over part of a reversed grid.
void evalPatchNormalMap(const Canvas& canvas) {
    clearAll(0.05f, 0.05f, 0.1f);
    viewPatch(canvas);
    lightForPatch();
    const std::vector<GLfloat> points = bulgingPatch();
    const GLfloat normals[] = {-0.5f, -0.3f, 0.8f, 0.4f, -0.4f, 0.8f, -0.3f, 0.5f, 0.8f, 0.6f, 0.3f, 0.7f};
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, points.data());
    glMap2f(GL_MAP2_NORMAL, 0, 1, 6, 2, 0, 1, 3, 2, normals);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_NORMAL);
    glEnable(GL_NORMALIZE);
    glMapGrid2f(20, 1, 0, 20, 0, 1);
    glEvalMesh2(GL_FILL, 2, 18, 0, 20);
}

// A curved patch coloured by a bilinear GL_MAP2_COLOR_4 map, in window coordinates.
void evalPatchColour(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    const GLfloat positions[] = {12.3f,  10.6f, 0, 20.2f,  60.1f, 0, 9.7f,   108.4f, 0, //
                                 80.4f,  20.3f, 0, 70.1f,  64.2f, 0, 84.6f,  99.3f,  0, //
                                 147.2f, 7.9f,  0, 140.6f, 58.8f, 0, 151.1f, 111.3f, 0};
    const GLfloat colours[] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 0.2f, 1};
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 9, 3, 0, 1, 3, 3, positions);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, colours);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2f(11, 0, 1, 9, 0, 1);
    glEvalMesh2(GL_FILL, 0, 11, 0, 9);
}

// An 8 x 8 checkerboard of two colours with a third in one corner, sampled GL_NEAREST.
void uploadChecker() {
    std::vector<std::uint8_t> texels;
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            const bool corner = x < 2 && y < 2, dark = (x + y) % 2 == 0;
            const std::uint8_t texel[3] = {std::uint8_t(corner ? 250
                                                        : dark ? 30
                                                               : 220),
                                           std::uint8_t(corner ? 40
                                                        : dark ? 60
                                                               : 200),
                                           std::uint8_t(corner ? 30
                                                        : dark ? 140
                                                               : 90)};
            texels.insert(texels.end(), texel, texel + 3);
        }
    }
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
}

// The bicubic patch in perspective with evaluated texture coordinates, which bend the checkerboard.
void evalPatchTextured(const Canvas& canvas) {
    clearAll(0.1f, 0.1f, 0.1f);
    viewPatch(canvas);
    uploadChecker();
    const std::vector<GLfloat> points = bulgingPatch();
    const GLfloat texCoords[] = {0.02f, 0.03f, 0.1f,  0.9f,   0.35f, 0.2f,
                                 0.7f,  1.1f,  0.95f, -0.05f, 1.03f, 0.96f};
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, points.data());
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 4, 3, 0, 1, 2, 2, texCoords);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glEnable(GL_DEPTH_TEST);
    glMapGrid2f(15, 0, 1, 15, 0, 1);
    glEvalMesh2(GL_FILL, 0, 15, 0, 15);
}

// A rational patch (GL_MAP2_VERTEX_4, weights off 1) lit with GL_AUTO_NORMAL, VERTEX_4 winning over the
// also enabled VERTEX_3, and the map set in a display list compiled before the points changed.
void evalRationalPatchFromList(const Canvas& canvas) {
    clearAll(0.05f, 0.05f, 0.1f);
    viewPatch(canvas);
    lightForPatch();
    std::vector<GLfloat> points;
    const std::vector<GLfloat> cubic = bulgingPatch();
    for (int k = 0; k < 16; ++k) {
        const float weight = (k == 5 || k == 10) ? 2.1f : (k == 0 ? 0.6f : 1.0f);
        for (int c = 0; c < 3; ++c)
            points.push_back(cubic[k * 3 + c] * weight);
        points.push_back(weight);
    }
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 16, 4, 0, 1, 4, 4, points.data());
    glMapGrid2f(14, 0, 1, 14, 0, 1);
    glEndList();
    points.assign(points.size(), 0.0f); // the list holds its own copy
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, cubic.data());
    glCallList(list);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_AUTO_NORMAL);
    glEvalMesh2(GL_FILL, 0, 14, 0, 14);
}

// The patch's wire frame with glEvalMesh2(GL_LINE) and its grid points with GL_POINT, unlit.
void evalPatchLinesAndPoints(const Canvas& canvas) {
    clearAll(0, 0, 0);
    viewPatch(canvas);
    const std::vector<GLfloat> points = bulgingPatch();
    const GLfloat colours[] = {1, 0.3f, 0.2f, 1, 0.2f, 1, 0.4f, 1, 0.3f, 0.4f, 1, 1, 1, 1, 1, 1};
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, points.data());
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, colours);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2f(9, 0, 1, 7, 0, 1);
    glEvalMesh2(GL_LINE, 0, 9, 0, 7);
    glPointSize(4.0f);
    glMapGrid2f(4, 0.1f, 0.9f, 3, 0.1f, 0.9f);
    glEvalMesh2(GL_POINT, 0, 4, 0, 3);
}

// glEvalCoord2 inside glBegin(GL_TRIANGLES), mixed with a plain glVertex that takes the current colour,
// which the evaluated colours leave unchanged. The current colour is set with four components: after a
// three-component glColor, Mesa 22 resizes its colour attribute at the first evaluated colour and the
// next plain vertex gets a colour left over from that (measured), which is no GL rule.
void evalCoordInsideBegin(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    const GLfloat corners[] = {10.3f, 8.6f, 0, 20.7f, 110.2f, 0, 150.4f, 12.1f, 0, 140.2f, 104.8f, 0};
    const GLfloat colours[] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1};
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, corners);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 8, 2, 0, 1, 4, 2, colours);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glColor4f(0.9f, 0.8f, 0.1f, 1.0f);
    glBegin(GL_TRIANGLES);
    glEvalCoord2f(0.1f, 0.1f);
    glEvalCoord2f(0.9f, 0.2f);
    glEvalCoord2f(0.3f, 0.8f);
    glEvalCoord2f(0.95f, 0.35f);
    glEvalCoord2f(0.93f, 0.97f);
    glVertex3f(60.3f, 100.7f, 0.0f);
    glEnd();
}

constexpr Scene kScenes[] = {
    {"eval_curve_lines", evalCurveLines},
    {"eval_patch_lit_auto_normal", evalPatchLitAutoNormal},
    {"eval_patch_normal_map", evalPatchNormalMap},
    {"eval_patch_colour", evalPatchColour},
    {"eval_patch_textured", evalPatchTextured},
    {"eval_rational_patch_from_list", evalRationalPatchFromList},
    {"eval_patch_lines_and_points", evalPatchLinesAndPoints},
    {"eval_coord_inside_begin", evalCoordInsideBegin},
};

} // namespace

std::span<const Scene> evaluatorScenes() {
    return kScenes;
}

} // namespace conformance
