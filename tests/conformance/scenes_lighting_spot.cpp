// Spot lights: each cutoff and exponent alone on a receding floor, a spot on a light at infinity
// (Mesa applies the cone to it too), a spot with attenuation, and several spots at once.
#include "lit_geometry.h"
#include "scene_helpers.h"

#include <cmath>

namespace conformance {

namespace {

void beginSpotScene(const Canvas& canvas) {
    clearAll(0.04f, 0.04f, 0.08f);
    useLitPerspective(canvas);
    glEnable(GL_LIGHTING);
    // No global ambient: outside the cone the floor stays dark, so the cone's edge is plain to see.
    const GLfloat noAmbient[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, noAmbient);
    setMaterial(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.8f, 1);
    setMaterial(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 8);
}

// A finely divided floor tilted away from the camera, so the cone's footprint is an ellipse.
void drawFloor() {
    glPushMatrix();
    glTranslatef(0, -1.5f, -9);
    glRotatef(-62, 1, 0, 0);
    drawPlane(6, 6, 64);
    glPopMatrix();
}

// A spot hanging above the far part of the floor, aimed down and back towards the camera: the
// half-space of a 90 degree cutoff then crosses the floor, so 90 and 180 differ. No axis-aligned
// direction, which would make ties.
void spotOnFloor(const Canvas& canvas, float cutoff, float exponent) {
    beginSpotScene(canvas);
    setLight(GL_LIGHT0, GL_POSITION, 0.3f, 1.6f, -11.5f, 1);
    setLight(GL_LIGHT0, GL_SPOT_DIRECTION, 0.1f, -0.6f, 0.5f, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
    glEnable(GL_LIGHT0);
    drawFloor();
    glPushMatrix();
    glTranslatef(-1.0f, 0.9f, -12.3f); // behind the light's 90 degree half-space
    drawSphere(0.5f, 24, 16);
    glPopMatrix();
}

void spotCutoff15(const Canvas& canvas) {
    spotOnFloor(canvas, 15, 0);
}
void spotCutoff45(const Canvas& canvas) {
    spotOnFloor(canvas, 45, 0);
}
void spotCutoff90(const Canvas& canvas) {
    spotOnFloor(canvas, 90, 0);
}
void spotCutoff180(const Canvas& canvas) {
    spotOnFloor(canvas, 180, 0);
}
void spotExponent8(const Canvas& canvas) {
    spotOnFloor(canvas, 45, 8);
}
void spotExponent64(const Canvas& canvas) {
    spotOnFloor(canvas, 45, 64);
}
void spotCutoff15Exponent64(const Canvas& canvas) {
    spotOnFloor(canvas, 15, 64);
}
void spotCutoff90Exponent8(const Canvas& canvas) {
    spotOnFloor(canvas, 90, 8);
}

// Lights at infinity (w = 0) with a cutoff below 180: Mesa still applies the cone. Light 0's direction
// lies inside its cone (dimmed by the exponent), light 1's outside it (so it must add nothing).
void spotOnDirectionalLight(const Canvas& canvas) {
    beginSpotScene(canvas);
    setLight(GL_LIGHT0, GL_POSITION, 0.2f, 1, 0.4f, 0);
    setLight(GL_LIGHT0, GL_SPOT_DIRECTION, -0.1f, -1, -0.75f, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 28);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8);
    glEnable(GL_LIGHT0);
    blackLight(GL_LIGHT1);
    setLight(GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.4f, 1, 1);
    setLight(GL_LIGHT1, GL_POSITION, -1, 0.5f, 0.5f, 0);
    setLight(GL_LIGHT1, GL_SPOT_DIRECTION, 0, -1, 0, 0);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30);
    glEnable(GL_LIGHT1);
    drawFloor();
    glTranslatef(0.4f, -0.3f, -8);
    drawSphere(0.9f, 24, 16);
}

// Attenuation on top of the cone.
void spotAttenuated(const Canvas& canvas) {
    beginSpotScene(canvas);
    setLight(GL_LIGHT0, GL_POSITION, -0.8f, 1.2f, -6.5f, 1);
    setLight(GL_LIGHT0, GL_SPOT_DIRECTION, 0.3f, -0.8f, -0.7f, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 50);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.2f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.1f);
    glEnable(GL_LIGHT0);
    drawFloor();
}

// Three coloured spots whose cones overlap on the floor: the overlaps add per channel.
void threeColouredSpots(const Canvas& canvas) {
    beginSpotScene(canvas);
    const float xs[3] = {-1.6f, 0.1f, 1.7f};
    for (int i = 0; i < 3; ++i) {
        const GLenum light = GL_LIGHT0 + 5 + i;
        blackLight(light);
        setLight(light, GL_DIFFUSE, i == 0 ? 1.0f : 0.1f, i == 1 ? 1.0f : 0.1f, i == 2 ? 1.0f : 0.1f, 1);
        setLight(light, GL_POSITION, xs[i], 1.6f, -8.4f, 1);
        setLight(light, GL_SPOT_DIRECTION, -0.3f * xs[i], -1, -0.2f, 0);
        glLightf(light, GL_SPOT_CUTOFF, 32 + 4 * float(i));
        glLightf(light, GL_SPOT_EXPONENT, 2 + 6 * float(i));
        glEnable(light);
    }
    drawFloor();
}

// A spot aimed by the modelview: the direction is transformed (without translation) when it is set.
void spotDirectionUnderModelview(const Canvas& canvas) {
    beginSpotScene(canvas);
    glPushMatrix();
    glTranslatef(0.5f, 1.6f, -8); // moves the position, not the direction
    glRotatef(-25, 0, 0, 1);      // turns the direction towards +x
    setLight(GL_LIGHT0, GL_POSITION, 0, 0, 0, 1);
    setLight(GL_LIGHT0, GL_SPOT_DIRECTION, 0, -1, -0.25f, 0);
    glPopMatrix();
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4);
    glEnable(GL_LIGHT0);
    drawFloor();
}

// A spot lighting a sphere from the side: only part of the sphere is inside the cone.
void spotOnSphere(const Canvas& canvas) {
    beginSpotScene(canvas);
    setMaterial(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    setLight(GL_LIGHT0, GL_POSITION, -3, 1, -3, 1);
    setLight(GL_LIGHT0, GL_SPOT_DIRECTION, 0.75f, -0.18f, -0.62f, 0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 12);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 10);
    glEnable(GL_LIGHT0);
    glTranslatef(0, 0, -7);
    drawSphere(1.8f, 40, 30);
}

// The cone's edge to the last bits. Cells of 10 x 10 pixels, each lit by light 0 alone with exponent 0
// (inside the cone ambient + diffuse, outside black), whose corners lie on the cone's edge in exact
// arithmetic and k = -8 .. 7 float steps (ulps) from it across a row. Rows 0-5: a positional light on
// the cell's axis aimed straight down, its height stepped (the vertex program's normalisation, the
// cutoff's cosine and the comparison decide); rows 6-11: a light at infinity with a tilted spot
// direction, one component stepped (the validate-time normalisation and the dot product decide).
// Cutoffs 5, 15, 30, 45, 60 and 90 degrees; at 90 the positional light sits k millionths above the
// cell's plane.
constexpr float kEdgeCutoffs[6] = {5, 15, 30, 45, 60, 90};
constexpr int kEdgeCellSize = 10, kEdgeColumns = 16;

float floatSteps(float value, int steps) {
    for (; steps > 0; --steps)
        value = std::nextafter(value, HUGE_VALF);
    for (; steps < 0; ++steps)
        value = std::nextafter(value, -HUGE_VALF);
    return value;
}

// Two triangles with a fixed diagonal, so that the split does not depend on the quad rule.
void drawEdgeCell(int column, int row) {
    const float left = float(column * kEdgeCellSize), bottom = float(row * kEdgeCellSize);
    const float right = left + kEdgeCellSize, top = bottom + kEdgeCellSize;
    glNormal3f(0, 0, 1);
    const float corners[6][2] = {{left, bottom}, {right, bottom}, {right, top},
                                 {left, bottom}, {right, top},    {left, top}};
    glBegin(GL_TRIANGLES);
    for (const auto& corner : corners)
        glVertex3f(corner[0], corner[1], 0);
    glEnd();
}

void positionalEdgeRow(int row, float cutoff) {
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
    setLight(GL_LIGHT0, GL_SPOT_DIRECTION, 0, 0, -1, 0);
    const double cornerDistance = kEdgeCellSize / std::sqrt(2.0);
    const float height = float(cornerDistance / std::tan(double(cutoff) * M_PI / 180.0));
    for (int column = 0; column < kEdgeColumns; ++column) {
        const int steps = column - kEdgeColumns / 2;
        const float z = cutoff == 90 ? float(steps) * 1e-6f : floatSteps(height, steps);
        const float centreX = (column + 0.5f) * kEdgeCellSize, centreY = (row + 0.5f) * kEdgeCellSize;
        setLight(GL_LIGHT0, GL_POSITION, centreX, centreY, z, 1);
        drawEdgeCell(column, row);
    }
}

// The light towards (0.36, 0.48, 0.8); the spot direction at `cutoff` from the direction away from it,
// turned towards (0.8, -0.6, 0), which is perpendicular to both.
void directionalEdgeRow(int row, float cutoff) {
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
    setLight(GL_LIGHT0, GL_POSITION, 0.36f, 0.48f, 0.8f, 0);
    const double angle = double(cutoff) * M_PI / 180.0;
    const double c = std::cos(angle), s = std::sin(angle);
    const float y = float(-0.48 * c - 0.6 * s), z = float(-0.8 * c);
    for (int column = 0; column < kEdgeColumns; ++column) {
        const float x = floatSteps(float(-0.36 * c + 0.8 * s), column - kEdgeColumns / 2);
        setLight(GL_LIGHT0, GL_SPOT_DIRECTION, x, y, z, 0);
        drawEdgeCell(column, row);
    }
}

void spotConeEdgeUlps(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    glEnable(GL_LIGHTING);
    const GLfloat noAmbient[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, noAmbient);
    setMaterial(GL_FRONT, GL_AMBIENT, 1, 1, 1, 1);
    setMaterial(GL_FRONT, GL_DIFFUSE, 1, 1, 1, 1);
    setMaterial(GL_FRONT, GL_SPECULAR, 0, 0, 0, 1);
    blackLight(GL_LIGHT0);
    setLight(GL_LIGHT0, GL_AMBIENT, 0.5f, 0.45f, 0.3f, 1);
    setLight(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.6f, 1);
    glEnable(GL_LIGHT0);
    for (int row = 0; row < 6; ++row) {
        positionalEdgeRow(row, kEdgeCutoffs[row]);
        directionalEdgeRow(row + 6, kEdgeCutoffs[row]);
    }
}

constexpr Scene kScenes[] = {
    {"spot_cutoff_15", spotCutoff15},
    {"spot_cutoff_45", spotCutoff45},
    {"spot_cutoff_90", spotCutoff90},
    {"spot_cutoff_180", spotCutoff180},
    {"spot_exponent_8", spotExponent8},
    {"spot_exponent_64", spotExponent64},
    {"spot_cutoff_15_exponent_64", spotCutoff15Exponent64},
    {"spot_cutoff_90_exponent_8", spotCutoff90Exponent8},
    {"spot_on_directional_light", spotOnDirectionalLight},
    {"spot_attenuated", spotAttenuated},
    {"spot_three_coloured", threeColouredSpots},
    {"spot_direction_under_modelview", spotDirectionUnderModelview},
    {"spot_on_sphere", spotOnSphere},
    {"spot_cone_edge_ulps", spotConeEdgeUlps},
};

} // namespace

std::span<const Scene> lightingSpotScenes() {
    return kScenes;
}

} // namespace conformance
