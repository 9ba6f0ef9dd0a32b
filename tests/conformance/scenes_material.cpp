// Materials: shininess, every glColorMaterial mode and face, colour material fed from a colour array,
// glMaterial between glBegin and glEnd, normal scaling (GL_NORMALIZE, GL_RESCALE_NORMAL, neither) and
// rejected material values.
#include "lit_geometry.h"
#include "scene_helpers.h"

#include <cmath>

namespace conformance {

namespace {

void beginMaterialScene(const Canvas& canvas) {
    clearAll(0.06f, 0.06f, 0.06f);
    useLitPerspective(canvas);
    glEnable(GL_LIGHTING);
    setLight(GL_LIGHT0, GL_POSITION, -0.5f, 0.6f, 1, 0);
    setLight(GL_LIGHT0, GL_AMBIENT, 0.15f, 0.15f, 0.15f, 1);
    glEnable(GL_LIGHT0);
}

// A large sphere with a strong white specular and the given exponent, plus a slanted wall behind it.
void shininessScene(const Canvas& canvas, float shininess) {
    beginMaterialScene(canvas);
    setMaterial(GL_FRONT, GL_DIFFUSE, 0.5f, 0.2f, 0.2f, 1);
    setMaterial(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
    glPushMatrix();
    glTranslatef(0, 0, -12);
    glRotatef(-30, 0, 1, 0);
    drawPlane(6, 4, 30);
    glPopMatrix();
    glTranslatef(0, 0, -7);
    drawSphere(1.9f, 40, 30);
}

void shininess0(const Canvas& canvas) {
    shininessScene(canvas, 0);
}
void shininess1(const Canvas& canvas) {
    shininessScene(canvas, 1);
}
void shininess10(const Canvas& canvas) {
    shininessScene(canvas, 10);
}
void shininess128(const Canvas& canvas) {
    shininessScene(canvas, 128);
}

// Three spheres, each in its own current colour, and an open tube (its inside shows the back faces),
// with colour material tracking the current colour for `face` and `mode`.
void colourMaterialScene(const Canvas& canvas, GLenum face, GLenum mode, bool twoSided) {
    beginMaterialScene(canvas);
    setLight(GL_LIGHT0, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1);
    setLight(GL_LIGHT0, GL_SPECULAR, 1, 1, 1, 1);
    setMaterial(GL_FRONT_AND_BACK, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, twoSided ? GL_TRUE : GL_FALSE);
    glColorMaterial(face, mode);
    glEnable(GL_COLOR_MATERIAL);
    const float* colours[3] = {paletteColour(0), paletteColour(1), paletteColour(2)};
    for (int i = 0; i < 3; ++i) {
        glColor4f(colours[i][0], colours[i][1], colours[i][2], 1);
        glPushMatrix();
        glTranslatef(-2.1f + 2.1f * float(i), 0.75f, -7);
        drawSphere(0.9f, 24, 16);
        glPopMatrix();
    }
    glColor3f(0.9f, 0.8f, 0.2f);
    glTranslatef(0.3f, -1.3f, -6.5f);
    glRotatef(55, 1, 0, 0);
    glRotatef(-15, 0, 0, 1);
    drawOpenCylinder(0.8f, 0.6f, 24, 3);
}

void colourMaterialAmbient(const Canvas& canvas) {
    colourMaterialScene(canvas, GL_FRONT_AND_BACK, GL_AMBIENT, false);
}
void colourMaterialDiffuse(const Canvas& canvas) {
    colourMaterialScene(canvas, GL_FRONT_AND_BACK, GL_DIFFUSE, false);
}
void colourMaterialSpecular(const Canvas& canvas) {
    colourMaterialScene(canvas, GL_FRONT_AND_BACK, GL_SPECULAR, false);
}
void colourMaterialEmission(const Canvas& canvas) {
    colourMaterialScene(canvas, GL_FRONT_AND_BACK, GL_EMISSION, false);
}
void colourMaterialAmbientAndDiffuse(const Canvas& canvas) {
    colourMaterialScene(canvas, GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, false);
}
void colourMaterialFrontOnly(const Canvas& canvas) {
    colourMaterialScene(canvas, GL_FRONT, GL_AMBIENT_AND_DIFFUSE, true);
}
void colourMaterialBackOnly(const Canvas& canvas) {
    colourMaterialScene(canvas, GL_BACK, GL_AMBIENT_AND_DIFFUSE, true);
}
void colourMaterialBothFacesTwoSided(const Canvas& canvas) {
    colourMaterialScene(canvas, GL_FRONT_AND_BACK, GL_DIFFUSE, true);
}

// Colour material with colours from a glColorPointer array (one per vertex) on an indexed sphere.
void colourMaterialArray(const Canvas& canvas) {
    beginMaterialScene(canvas);
    setMaterial(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 25);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    const ArraySphere sphere = makeArraySphere(2.0f, 32, 24);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, sphere.positions.data());
    glNormalPointer(GL_FLOAT, 0, sphere.normals.data());
    glColorPointer(4, GL_FLOAT, 0, sphere.colours.data());
    glTranslatef(0, 0, -7);
    glRotatef(-35, 1, 1, 0);
    glDrawElements(GL_TRIANGLES, GLsizei(sphere.indices.size()), GL_UNSIGNED_SHORT, sphere.indices.data());
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

// glMaterial inside glBegin/glEnd: every vertex of a floor strip gets its own diffuse colour.
void materialInsideBeginEnd(const Canvas& canvas) {
    beginMaterialScene(canvas);
    setLight(GL_LIGHT0, GL_POSITION, 0.2f, 1, 0.6f, 0);
    glTranslatef(0, 0, -8);
    glRotatef(-40, 1, 0, 0);
    glNormal3f(0, 0, 1);
    constexpr int kCells = 12;
    for (int row = 0; row < kCells; ++row) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int column = 0; column <= kCells; ++column) {
            for (int step = 1; step >= 0; --step) {
                const float u = float(column) / kCells, v = float(row + step) / kCells;
                const GLfloat diffuse[4] = {u, v, 1 - 0.5f * (u + v), 1};
                glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
                glMaterialf(GL_FRONT, GL_SHININESS, 4 + 60 * u); // changes per vertex, too
                glVertex3f(-4.5f + 9 * u, -3.5f + 7 * v, 0);
            }
        }
        glEnd();
    }
    setMaterial(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
    glTranslatef(0, 0, 1.3f);
    drawSphere(1.2f, 24, 16); // takes the last material set inside the strips
}

// Spheres of radius 2 drawn as unit spheres under a scale: the normals shrink with it unless fixed.
void scaledSpheres(const Canvas& canvas, GLenum normalFix, bool uniform) {
    beginMaterialScene(canvas);
    setMaterial(GL_FRONT, GL_DIFFUSE, 0.7f, 0.6f, 0.3f, 1);
    setMaterial(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 16);
    if (normalFix != GL_NONE) glEnable(normalFix);
    glPushMatrix();
    glTranslatef(-1.9f, 0, -7);
    if (uniform)
        glScalef(1.4f, 1.4f, 1.4f);
    else
        glScalef(0.8f, 1.7f, 1.2f);
    drawSphere(1, 28, 20);
    glPopMatrix();
    glTranslatef(1.9f, 0, -7);
    if (uniform)
        glScalef(0.6f, 0.6f, 0.6f);
    else
        glScalef(1.6f, 0.7f, 0.5f);
    drawSphere(2, 28, 20);
}

void normalsUniformScaleNoFix(const Canvas& canvas) {
    scaledSpheres(canvas, GL_NONE, true);
}
void normalsUniformScaleNormalize(const Canvas& canvas) {
    scaledSpheres(canvas, GL_NORMALIZE, true);
}
void normalsUniformScaleRescale(const Canvas& canvas) {
    scaledSpheres(canvas, GL_RESCALE_NORMAL, true);
}
void normalsNonUniformScaleNoFix(const Canvas& canvas) {
    scaledSpheres(canvas, GL_NONE, false);
}
void normalsNonUniformScaleNormalize(const Canvas& canvas) {
    scaledSpheres(canvas, GL_NORMALIZE, false);
}
void normalsNonUniformScaleRescale(const Canvas& canvas) {
    scaledSpheres(canvas, GL_RESCALE_NORMAL, false);
}

// Normals given at the wrong length (not scaled geometry): only GL_NORMALIZE brings them back.
void unnormalizedNormals(const Canvas& canvas, bool normalize) {
    beginMaterialScene(canvas);
    if (normalize) glEnable(GL_NORMALIZE);
    glTranslatef(0, 0, -7);
    const float lengths[3] = {0.5f, 1.0f, 1.8f};
    for (int i = 0; i < 3; ++i) {
        glPushMatrix();
        glTranslatef(-2.4f + 2.4f * float(i), 0, 0);
        glBegin(GL_TRIANGLE_FAN);
        glNormal3f(0, 0, lengths[i]);
        glVertex3f(0, 0, 0.6f);
        for (int step = 0; step <= 16; ++step) {
            const float angle = 6.2831853f * float(step) / 16;
            glNormal3f(lengths[i] * 0.8f * std::cos(angle), lengths[i] * 0.8f * std::sin(angle),
                       lengths[i] * 0.6f);
            glVertex3f(std::cos(angle), std::sin(angle), 0);
        }
        glEnd();
        glPopMatrix();
    }
}

void normalsUnnormalizedNoFix(const Canvas& canvas) {
    unnormalizedNormals(canvas, false);
}
void normalsUnnormalizedNormalize(const Canvas& canvas) {
    unnormalizedNormals(canvas, true);
}

// Out-of-range material values are rejected (GL_INVALID_VALUE / GL_INVALID_ENUM) and change nothing.
void invalidMaterialValues(const Canvas& canvas) {
    beginMaterialScene(canvas);
    setMaterial(GL_FRONT, GL_DIFFUSE, 0.3f, 0.7f, 0.9f, 1);
    setMaterial(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
    glMaterialf(GL_FRONT, GL_SHININESS, 129); // [0, 128] only
    glMaterialf(GL_FRONT, GL_SHININESS, -1);
    glMaterialf(GL_FRONT, GL_DIFFUSE, 0.1f);        // glMaterialf takes only GL_SHININESS
    setMaterial(GL_LEFT, GL_DIFFUSE, 1, 0, 0, 1);   // not a face
    setMaterial(GL_FRONT, GL_POSITION, 1, 0, 0, 1); // not a material parameter
    glColorMaterial(GL_FRONT, GL_SHININESS);        // not a colour material mode
    glEnable(GL_COLOR_MATERIAL);                    // the mode stays AMBIENT_AND_DIFFUSE
    glColor3f(0.9f, 0.4f, 0.2f);
    while (glGetError() != GL_NO_ERROR) {
    }
    glTranslatef(-1.2f, 0.2f, -7);
    drawSphere(1.5f, 28, 20);
    glDisable(GL_COLOR_MATERIAL);
    glTranslatef(2.6f, -0.4f, 0);
    drawSphere(1.2f, 28, 20);
}

constexpr Scene kScenes[] = {
    {"shininess_0", shininess0},
    {"shininess_1", shininess1},
    {"shininess_10", shininess10},
    {"shininess_128", shininess128},
    {"colour_material_ambient", colourMaterialAmbient},
    {"colour_material_diffuse", colourMaterialDiffuse},
    {"colour_material_specular", colourMaterialSpecular},
    {"colour_material_emission", colourMaterialEmission},
    {"colour_material_ambient_and_diffuse", colourMaterialAmbientAndDiffuse},
    {"colour_material_front_face", colourMaterialFrontOnly},
    {"colour_material_back_face", colourMaterialBackOnly},
    {"colour_material_both_faces_two_sided", colourMaterialBothFacesTwoSided},
    {"colour_material_array", colourMaterialArray},
    {"material_inside_begin_end", materialInsideBeginEnd},
    {"normals_uniform_scale_no_fix", normalsUniformScaleNoFix},
    {"normals_uniform_scale_normalize", normalsUniformScaleNormalize},
    {"normals_uniform_scale_rescale", normalsUniformScaleRescale},
    {"normals_nonuniform_scale_no_fix", normalsNonUniformScaleNoFix},
    {"normals_nonuniform_scale_normalize", normalsNonUniformScaleNormalize},
    {"normals_nonuniform_scale_rescale", normalsNonUniformScaleRescale},
    {"normals_unnormalized_no_fix", normalsUnnormalizedNoFix},
    {"normals_unnormalized_normalize", normalsUnnormalizedNormalize},
    {"material_invalid_values", invalidMaterialValues},
};

} // namespace

std::span<const Scene> materialScenes() {
    return kScenes;
}

} // namespace conformance
