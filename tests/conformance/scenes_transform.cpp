// Matrix operations (load, multiply, rotate, translate, scale, frustum, ortho, push and pop) and the
// viewport transform.
#include "scene_helpers.h"

namespace conformance {

namespace {

// A unit cube with a palette colour per face, drawn as quads.
void drawCube() {
    constexpr float kCorners[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                      {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    constexpr int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                  {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};
    glBegin(GL_QUADS);
    for (int face = 0; face < 6; ++face) {
        for (int corner = 0; corner < 4; ++corner) {
            // A colour per corner as well, affine in position, so the quad split cannot matter.
            const float* p = kCorners[kFaces[face][corner]];
            const float* base = paletteColour(face);
            glColor3f(base[0] * (0.75f + 0.25f * p[0]), base[1] * (0.75f + 0.25f * p[1]),
                      base[2] * (0.75f + 0.25f * p[2]));
            glVertex3fv(p);
        }
    }
    glEnd();
}

void useFrustum(double near, double far) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.6, 0.6, near, far);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

// A small hierarchy: each push saves the parent's matrix, each pop must restore it exactly.
void matrixHierarchy(const Canvas& canvas) {
    clearAll(0, 0, 0);
    glViewport(0, 0, canvas.width, canvas.height);
    glEnable(GL_DEPTH_TEST);
    useFrustum(1, 30);
    glTranslatef(0, 0, -9);
    glRotatef(25, 1, 0, 0);
    glRotatef(-35, 0, 1, 0);
    drawCube();
    for (int i = 0; i < 4; ++i) {
        glPushMatrix();
        glRotatef(90.0f * i, 0, 1, 0);
        glTranslatef(2.4f, 0.5f * i - 0.7f, 0);
        glScalef(0.5f, 0.35f + 0.1f * i, 0.5f);
        drawCube();
        glPushMatrix();
        glTranslatef(0, 2.2f, 0);
        glScalef(0.5f, 0.5f, 0.5f);
        drawCube();
        glPopMatrix();
        glPopMatrix();
    }
}

// The same transforms through glLoadMatrix, glMultMatrix (double) and the transpose loaders.
void matrixLoadMult(const Canvas& canvas) {
    clearAll(0, 0, 0);
    glViewport(0, 0, canvas.width, canvas.height);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    const GLfloat projection[16] = {1.2f, 0, 0, 0, 0, 1.6f, 0, 0, 0, 0, -1.1f, -1, 0, 0, -2.1f, 0};
    glLoadMatrixf(projection);
    glMatrixMode(GL_MODELVIEW);
    const GLdouble translation[16] = {1, 0, 0, -1.5, 0, 1, 0, 0.2, 0, 0, 1, -6, 0, 0, 0, 1};
    glLoadTransposeMatrixd(translation);
    const GLdouble shear[16] = {1, 0.3, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    glMultMatrixd(shear);
    glRotated(30, 1, 1, 0);
    drawCube();
    glLoadIdentity();
    const GLfloat placeRight[16] = {0.8f, 0, 0, 1.7f, 0, 0.8f, 0, -0.3f, 0, 0, 0.8f, -5, 0, 0, 0, 1};
    glMultTransposeMatrixf(placeRight);
    glRotatef(-50, 0.3f, 1, 0.2f);
    drawCube();
}

// An off-centre orthographic projection with a mirrored x axis.
void matrixOrtho(const Canvas& canvas) {
    clearAll(0, 0, 0);
    glViewport(0, 0, canvas.width, canvas.height);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(3, -2, -1.2, 2.5, -4, 4); // right < left mirrors x
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(20, 1, 1, 0);
    glScalef(0.8f, 0.8f, 0.8f);
    drawCube();
    glTranslatef(2.4f, 1.5f, 0);
    glScalef(0.4f, 0.6f, 0.4f);
    drawCube();
}

// The same scene in four viewports, one partly outside the window and one flipped by its aspect.
void viewports(const Canvas&) {
    clearAll(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    const GLint boxes[4][4] = {{0, 0, 80, 60}, {80, 0, 80, 60}, {10, 62, 40, 56}, {100, 50, 120, 100}};
    useFrustum(1, 20);
    glTranslatef(0, 0, -4);
    glRotatef(30, 1, 1, 0);
    for (int i = 0; i < 4; ++i) {
        glViewport(boxes[i][0], boxes[i][1], boxes[i][2], boxes[i][3]);
        glRotatef(20, 0, 0, 1);
        drawCube();
    }
}

constexpr Scene kScenes[] = {
    {"matrix_hierarchy", matrixHierarchy},
    {"matrix_load_mult", matrixLoadMult},
    {"matrix_ortho", matrixOrtho},
    {"viewports", viewports},
};

} // namespace

std::span<const Scene> transformScenes() {
    return kScenes;
}

} // namespace conformance
