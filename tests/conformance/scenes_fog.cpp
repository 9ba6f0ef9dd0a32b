// Fog: GL_LINEAR with several start/end pairs, GL_EXP and GL_EXP2 at several densities, the fog colour,
// fog on lit objects and the GL_FOG_HINT. Every scene shows a floor receding from the camera, so the
// fog factor sweeps through its whole range.
#include "lit_geometry.h"
#include "scene_helpers.h"

namespace conformance {

namespace {

// Odd sizes everywhere below keep edges off pixel centres, where the two Mesa drivers break ties
// differently.
constexpr float kFloorY = -1.41f;

// A checkered floor from near the camera to far away (eye z from about -2.5 to -38), in vertex
// colours: each cell is one flat colour, drawn as two triangles.
void drawRecedingFloor() {
    constexpr int kColumns = 8, kRows = 24;
    glBegin(GL_TRIANGLES);
    for (int row = 0; row < kRows; ++row) {
        for (int column = 0; column < kColumns; ++column) {
            const float x0 = -6.1f + 1.53f * float(column), x1 = x0 + 1.53f;
            const float z0 = -2.37f - 1.53f * float(row), z1 = z0 - 1.53f;
            setPaletteColour((row + column) % 2 == 0 ? 8 : 2 + column % 3);
            const float corners[6][2] = {{x0, z0}, {x1, z0}, {x1, z1}, {x0, z0}, {x1, z1}, {x0, z1}};
            for (const auto& corner : corners)
                glVertex3f(corner[0], kFloorY, corner[1]);
        }
    }
    glEnd();
}

// Three unlit towers at growing distance, so fog on vertical surfaces is seen too.
void drawTowers() {
    for (int i = 0; i < 3; ++i) {
        const float x = -1.3f + 2.1f * float(i), z = -5.1f - 7.9f * float(i);
        setPaletteColour(4 + i);
        glBegin(GL_TRIANGLE_STRIP);
        glVertex3f(x - 0.61f, kFloorY, z);
        glVertex3f(x + 0.61f, kFloorY, z);
        glVertex3f(x - 0.61f, 1.53f, z);
        glVertex3f(x + 0.61f, 1.53f, z);
        glEnd();
    }
}

void beginFog(const Canvas& canvas, GLenum mode, const GLfloat colour[4]) {
    clearAll(colour[0], colour[1], colour[2]);
    useLitPerspective(canvas);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, mode);
    glFogfv(GL_FOG_COLOR, colour);
}

constexpr GLfloat kGreyFog[4] = {0.55f, 0.6f, 0.65f, 1};

void linearFog(const Canvas& canvas, float start, float end, const GLfloat colour[4]) {
    beginFog(canvas, GL_LINEAR, colour);
    glFogf(GL_FOG_START, start);
    glFogf(GL_FOG_END, end);
    drawRecedingFloor();
    drawTowers();
}

void fogLinear(const Canvas& canvas) {
    linearFog(canvas, 3, 30, kGreyFog);
}
void fogLinearNearRange(const Canvas& canvas) {
    linearFog(canvas, 6, 14, kGreyFog);
}
// End before start: the factor grows with distance, and is clamped to [0, 1].
void fogLinearReversed(const Canvas& canvas) {
    linearFog(canvas, 25, 5, kGreyFog);
}
void fogLinearColoured(const Canvas& canvas) {
    const GLfloat orange[4] = {0.9f, 0.45f, 0.1f, 1};
    linearFog(canvas, 2, 22, orange);
}

void exponentialFog(const Canvas& canvas, GLenum mode, float density) {
    beginFog(canvas, mode, kGreyFog);
    glFogf(GL_FOG_DENSITY, density);
    drawRecedingFloor();
    drawTowers();
}

void fogExpThin(const Canvas& canvas) {
    exponentialFog(canvas, GL_EXP, 0.05f);
}
void fogExpDense(const Canvas& canvas) {
    exponentialFog(canvas, GL_EXP, 0.22f);
}
void fogExp2Thin(const Canvas& canvas) {
    exponentialFog(canvas, GL_EXP2, 0.04f);
}
void fogExp2Dense(const Canvas& canvas) {
    exponentialFog(canvas, GL_EXP2, 0.12f);
}

// GL_FOG_HINT GL_NICEST: allowed to change how the factor is computed (per pixel), not what it is.
void fogHintNicest(const Canvas& canvas) {
    glHint(GL_FOG_HINT, GL_NICEST);
    exponentialFog(canvas, GL_EXP2, 0.08f);
}

// Fog on lit spheres at growing distances: fog is applied to the lit (and specular) colour.
void fogOnLighting(const Canvas& canvas) {
    const GLfloat blueFog[4] = {0.25f, 0.3f, 0.5f, 1};
    beginFog(canvas, GL_EXP, blueFog);
    glFogf(GL_FOG_DENSITY, 0.09f);
    glEnable(GL_LIGHTING);
    setLight(GL_LIGHT0, GL_POSITION, -0.4f, 0.7f, 1, 0);
    glEnable(GL_LIGHT0);
    setMaterial(GL_FRONT, GL_DIFFUSE, 0.9f, 0.5f, 0.3f, 1);
    setMaterial(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
    for (int i = 0; i < 4; ++i) {
        glPushMatrix();
        glTranslatef(-2.4f + 1.9f * float(i), 0.3f - 0.1f * float(i), -5.0f - 5.5f * float(i));
        drawSphere(1.0f, 24, 16);
        glPopMatrix();
    }
    glPushMatrix();
    glTranslatef(0, -1.4f, -18);
    glRotatef(-90, 1, 0, 0);
    drawPlane(8, 16, 32);
    glPopMatrix();
}

// Fog with the separate specular colour: the highlight is fogged as well.
void fogOnSeparateSpecular(const Canvas& canvas) {
    beginFog(canvas, GL_LINEAR, kGreyFog);
    glFogf(GL_FOG_START, 4);
    glFogf(GL_FOG_END, 20);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    setLight(GL_LIGHT0, GL_POSITION, 0.5f, 0.6f, 1, 0);
    glEnable(GL_LIGHT0);
    setMaterial(GL_FRONT, GL_DIFFUSE, 0.2f, 0.3f, 0.8f, 1);
    setMaterial(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 12);
    for (int i = 0; i < 3; ++i) {
        glPushMatrix();
        glTranslatef(-2 + 2.2f * float(i), 0, -6.0f - 5.0f * float(i));
        glRotatef(50, 1, 0, 0);
        drawTorus(1.0f, 0.4f, 28, 14);
        glPopMatrix();
    }
}

// Fog takes the alpha of the fragment as it is: a half-transparent, fogged wall over bars.
void fogWithBlending(const Canvas& canvas) {
    beginFog(canvas, GL_LINEAR, kGreyFog);
    glFogf(GL_FOG_START, 2);
    glFogf(GL_FOG_END, 30);
    drawRecedingFloor();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.9f, 0.1f, 0.2f, 0.5f);
    glBegin(GL_TRIANGLE_STRIP);
    glVertex3f(-3.07f, -1.03f, -4.1f);
    glVertex3f(3.04f, -0.97f, -15.8f);
    glVertex3f(-3.02f, 2.06f, -4.1f);
    glVertex3f(3.09f, 2.01f, -15.8f);
    glEnd();
}

constexpr Scene kScenes[] = {
    {"fog_linear", fogLinear},
    {"fog_linear_near_range", fogLinearNearRange},
    {"fog_linear_reversed", fogLinearReversed},
    {"fog_linear_coloured", fogLinearColoured},
    {"fog_exp_thin", fogExpThin},
    {"fog_exp_dense", fogExpDense},
    {"fog_exp2_thin", fogExp2Thin},
    {"fog_exp2_dense", fogExp2Dense},
    {"fog_hint_nicest", fogHintNicest},
    {"fog_on_lighting", fogOnLighting},
    {"fog_on_separate_specular", fogOnSeparateSpecular},
    {"fog_with_blending", fogWithBlending},
};

} // namespace

std::span<const Scene> fogScenes() {
    return kScenes;
}

} // namespace conformance
