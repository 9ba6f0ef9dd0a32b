// Spot lights: each cutoff and exponent alone on a receding floor, a spot on a light at infinity
// (Mesa applies the cone to it too), a spot with attenuation, and several spots at once.
#include "lit_geometry.h"
#include "scene_helpers.h"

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
};

} // namespace

std::span<const Scene> lightingSpotScenes() {
    return kScenes;
}

} // namespace conformance
