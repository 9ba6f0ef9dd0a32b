// Fixed-function lighting: each light alone, lights summing, directional and positional lights,
// attenuation, viewer and light-model settings, two-sided lighting, the colour control, lights placed by
// the modelview, blending with lit alpha, shading, display lists and rejected values.
#include "lit_geometry.h"
#include "scene_helpers.h"

#include <array>

namespace conformance {

namespace {

// Every scene starts here: a dark clear, the perspective camera and lighting on with no lights yet.
void beginLit(const Canvas& canvas) {
    clearAll(0.05f, 0.05f, 0.1f);
    useLitPerspective(canvas);
    glEnable(GL_LIGHTING);
}

// A shiny grey material so that ambient, diffuse and specular terms all show.
void shinyGreyMaterial() {
    setMaterial(GL_FRONT_AND_BACK, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1);
    setMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1);
    setMaterial(GL_FRONT_AND_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24);
}

// A sphere in front of a wall: the wall shows how a light falls off over a flat surface.
void sphereAndWall() {
    glPushMatrix();
    glTranslatef(0, 0, -12);
    drawPlane(5.2f, 3.9f, 26);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.2f, -0.1f, -7);
    drawSphere(1.6f, 32, 24);
    glPopMatrix();
}

// Light `index` alone, in a colour and from a position of its own; the others stay off.
template <int index> void lightAlone(const Canvas& canvas) {
    beginLit(canvas);
    shinyGreyMaterial();
    const GLenum light = GL_LIGHT0 + index;
    const float* colour = paletteColour(index);
    setLight(light, GL_AMBIENT, 0.1f * colour[0], 0.1f * colour[1], 0.1f * colour[2], 1);
    setLight(light, GL_DIFFUSE, colour[0], colour[1], colour[2], 1);
    setLight(light, GL_SPECULAR, 1, 1, 1, 1);
    // Eight positions around the sphere, some at infinity (w = 0) and some local.
    constexpr float kPositions[8][4] = {{-3, 2, -2, 1}, {3, 2.5f, -3, 1},   {0, -3, -3, 1},
                                        {-1, 1, 1, 0},  {2, -1, 1, 0},      {-2, -2, -4, 1},
                                        {1, 3, -1, 0},  {3.5f, 0.3f, -5, 1}};
    glLightfv(light, GL_POSITION, kPositions[index]);
    glEnable(light);
    sphereAndWall();
}

// Red, green and blue lights from three sides: where their spots overlap the channels add up.
void lightsSumChannels(const Canvas& canvas) {
    beginLit(canvas);
    shinyGreyMaterial();
    const float positions[3][4] = {{-3, 1.5f, -3, 1}, {3, 1.5f, -3, 1}, {0, -3, -2.5f, 1}};
    for (int i = 0; i < 3; ++i) {
        const GLenum light = GL_LIGHT0 + 2 * i + 1; // odd lights, so light 0's defaults play no part
        blackLight(light);
        setLight(light, GL_DIFFUSE, i == 0 ? 0.9f : 0, i == 1 ? 0.9f : 0, i == 2 ? 0.9f : 0, 1);
        setLight(light, GL_SPECULAR, i == 0 ? 0.7f : 0, i == 1 ? 0.7f : 0, i == 2 ? 0.7f : 0, 1);
        glLightfv(light, GL_POSITION, positions[i]);
        glEnable(light);
    }
    sphereAndWall();
}

// Light 0 with its defaults (white, directional along -z) and the default material.
void lightDefaults(const Canvas& canvas) {
    beginLit(canvas);
    glEnable(GL_LIGHT0);
    sphereAndWall();
}

// The same light from the same direction: at infinity (every point sees one direction) ...
void lightDirectional(const Canvas& canvas) {
    beginLit(canvas);
    shinyGreyMaterial();
    setLight(GL_LIGHT0, GL_POSITION, -1, 1, 0.6f, 0);
    glEnable(GL_LIGHT0);
    sphereAndWall();
}

// ... and close by (the direction changes across the wall and the sphere).
void lightPositional(const Canvas& canvas) {
    beginLit(canvas);
    shinyGreyMaterial();
    setLight(GL_LIGHT0, GL_POSITION, -2.3f, 1.9f, -4.6f, 1);
    glEnable(GL_LIGHT0);
    sphereAndWall();
}

// A positional light just in front of the wall with the given attenuation terms.
void attenuatedWall(const Canvas& canvas, float constant, float linear, float quadratic) {
    beginLit(canvas);
    shinyGreyMaterial();
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, std::array<GLfloat, 4>{0, 0, 0, 1}.data());
    setLight(GL_LIGHT0, GL_DIFFUSE, 1, 0.9f, 0.7f, 1);
    setLight(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1);
    setLight(GL_LIGHT0, GL_POSITION, 0.7f, 0.4f, -9.5f, 1);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, constant);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, linear);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, quadratic);
    glEnable(GL_LIGHT0);
    glPushMatrix();
    glTranslatef(0, 0, -12);
    drawPlane(5.2f, 3.9f, 40);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-1.3f, -0.8f, -8);
    drawSphere(0.8f, 24, 16);
    glPopMatrix();
}

void attenuationConstant(const Canvas& canvas) {
    attenuatedWall(canvas, 2.5f, 0, 0);
}
void attenuationLinear(const Canvas& canvas) {
    attenuatedWall(canvas, 0, 0.45f, 0);
}
void attenuationQuadratic(const Canvas& canvas) {
    attenuatedWall(canvas, 0, 0, 0.22f);
}
void attenuationCombined(const Canvas& canvas) {
    attenuatedWall(canvas, 0.4f, 0.2f, 0.08f);
}

// Attenuation applies only to local lights: at w = 0 the same terms change nothing.
void attenuationDirectionalIgnored(const Canvas& canvas) {
    beginLit(canvas);
    shinyGreyMaterial();
    setLight(GL_LIGHT0, GL_POSITION, 0.5f, 0.8f, 1, 0);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 3);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 2);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1);
    glEnable(GL_LIGHT0);
    sphereAndWall();
}

// Three highly specular spheres across the view: highlights sit where the half vector points.
void viewerRow(const Canvas& canvas, bool localViewer) {
    beginLit(canvas);
    shinyGreyMaterial();
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, localViewer ? GL_TRUE : GL_FALSE);
    setLight(GL_LIGHT0, GL_POSITION, 0.3f, 0.5f, 1, 0);
    glEnable(GL_LIGHT0);
    for (int i = 0; i < 3; ++i) {
        glPushMatrix();
        glTranslatef(-2.6f + 2.6f * float(i), 0.1f * float(i), -6);
        drawSphere(1.0f, 28, 20);
        glPopMatrix();
    }
    glPushMatrix();
    glTranslatef(0, -1.7f, -7);
    glRotatef(-70, 1, 0, 0);
    drawPlane(4.5f, 3, 30);
    glPopMatrix();
}

void viewerInfinite(const Canvas& canvas) {
    viewerRow(canvas, false);
}
void viewerLocal(const Canvas& canvas) {
    viewerRow(canvas, true);
}

// Only the global ambient term lights the scene (a coloured one); light 0 stays off. The sphere and the
// torus have ambient materials of their own, so each shows the product of the two.
void globalAmbient(const Canvas& canvas) {
    beginLit(canvas);
    shinyGreyMaterial();
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, std::array<GLfloat, 4>{0.6f, 0.3f, 0.8f, 1}.data());
    setMaterial(GL_FRONT, GL_AMBIENT, 0.9f, 0.7f, 0.5f, 1);
    glPushMatrix();
    glTranslatef(-1.2f, 0.2f, -7);
    drawSphere(1.4f, 28, 20);
    glPopMatrix();
    setMaterial(GL_FRONT, GL_AMBIENT, 0.4f, 1, 0.6f, 1);
    glTranslatef(1.4f, -0.3f, -6);
    glRotatef(50, 1, 0, 0);
    drawTorus(0.9f, 0.35f, 28, 14);
}

// Global ambient next to a dim light: the ambient term is added to the light's.
void globalAmbientWithLight(const Canvas& canvas) {
    beginLit(canvas);
    shinyGreyMaterial();
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, std::array<GLfloat, 4>{0.1f, 0.35f, 0.2f, 1}.data());
    setLight(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.4f, 0.8f, 1);
    setLight(GL_LIGHT0, GL_POSITION, 1, 1, 1, 0);
    glEnable(GL_LIGHT0);
    sphereAndWall();
}

// Emission adds a constant; on the torus it brightens even the unlit side.
void emission(const Canvas& canvas) {
    beginLit(canvas);
    shinyGreyMaterial();
    setMaterial(GL_FRONT, GL_EMISSION, 0.35f, 0.1f, 0.0f, 1);
    setLight(GL_LIGHT0, GL_POSITION, -1, 0.5f, 0.5f, 0);
    glEnable(GL_LIGHT0);
    glTranslatef(0, 0, -7);
    glRotatef(55, 1, 0.3f, 0);
    drawTorus(1.7f, 0.6f, 36, 18);
}

// An open cylinder tilted towards the camera: the back faces inside it show their own material.
void openCylinder(float tilt) {
    glPushMatrix();
    glTranslatef(0, 0, -7);
    glRotatef(tilt, 1, 0, 0);
    glRotatef(20, 0, 0, 1);
    drawOpenCylinder(1.4f, 1.6f, 32, 6);
    glPopMatrix();
}

void frontBackMaterials() {
    setMaterial(GL_FRONT, GL_DIFFUSE, 0.9f, 0.5f, 0.2f, 1);
    setMaterial(GL_BACK, GL_DIFFUSE, 0.2f, 0.5f, 0.9f, 1);
    setMaterial(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    setMaterial(GL_BACK, GL_SPECULAR, 0.9f, 0.9f, 0.3f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 12);
    glMaterialf(GL_BACK, GL_SHININESS, 50);
}

// Two-sided lighting: inside faces use the back material and a flipped normal.
void twoSidedCylinder(const Canvas& canvas) {
    beginLit(canvas);
    frontBackMaterials();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    setLight(GL_LIGHT0, GL_POSITION, 0.2f, 0.9f, 1, 0);
    glEnable(GL_LIGHT0);
    openCylinder(50);
}

// The same cylinder lit one-sided: the inside takes the front material with the outward normal.
void oneSidedCylinder(const Canvas& canvas) {
    beginLit(canvas);
    frontBackMaterials();
    setLight(GL_LIGHT0, GL_POSITION, 0.2f, 0.9f, 1, 0);
    setLight(GL_LIGHT1, GL_POSITION, -0.3f, -0.2f, 1, 0);
    setLight(GL_LIGHT1, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    openCylinder(50);
}

// A sphere cut open by a clip plane: the inner (back) faces show the back material.
void twoSidedClippedSphere(const Canvas& canvas) {
    beginLit(canvas);
    frontBackMaterials();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    setLight(GL_LIGHT0, GL_POSITION, -0.4f, 0.6f, 1, 0);
    glEnable(GL_LIGHT0);
    glTranslatef(0, 0, -7);
    glRotatef(-30, 0, 1, 0);
    const GLdouble cut[4] = {0.3, 0.2, -1, 0.35};
    glClipPlane(GL_CLIP_PLANE0, cut);
    glEnable(GL_CLIP_PLANE0);
    glRotatef(10, 1, 0, 0);
    drawSphere(1.8f, 32, 24);
}

// A shiny torus with a coloured diffuse; the specular part either goes in the primary colour or
// is added after texturing (untextured the two should look alike).
void specularTorus(const Canvas& canvas, GLenum colourControl) {
    beginLit(canvas);
    setMaterial(GL_FRONT, GL_DIFFUSE, 0.2f, 0.6f, 0.3f, 1);
    setMaterial(GL_FRONT, GL_SPECULAR, 0.9f, 0.8f, 0.8f, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 16);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, colourControl);
    setLight(GL_LIGHT0, GL_POSITION, 0.6f, 0.7f, 1, 0);
    glEnable(GL_LIGHT0);
    glTranslatef(0, 0, -7);
    glRotatef(60, 1, -0.3f, 0);
    drawTorus(1.7f, 0.65f, 40, 20);
}

void separateSpecularUntextured(const Canvas& canvas) {
    specularTorus(canvas, GL_SEPARATE_SPECULAR_COLOR);
}
void singleColourUntextured(const Canvas& canvas) {
    specularTorus(canvas, GL_SINGLE_COLOR);
}

// A dark checker texture, modulated: a separate specular survives it, a single colour is darkened.
void checkerTexture() {
    constexpr int kSize = 8;
    GLubyte texels[kSize][kSize][3];
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            for (int c = 0; c < 3; ++c)
                texels[y][x][c] = ((x + y) & 1) ? GLubyte(230) : GLubyte(60 + 40 * c);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, kSize, kSize, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
}

// A lit, textured wall facing the light: texture coordinates in whole texel steps per vertex.
void texturedSpecularWall(const Canvas& canvas, GLenum colourControl) {
    beginLit(canvas);
    checkerTexture();
    setMaterial(GL_FRONT, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1);
    setMaterial(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 6);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, colourControl);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    setLight(GL_LIGHT0, GL_POSITION, 0.5f, 0.3f, -5, 1);
    glEnable(GL_LIGHT0);
    glTranslatef(0, 0, -8);
    glRotatef(-25, 0, 1, 0);
    constexpr int kCells = 16;
    glNormal3f(0, 0, 1);
    for (int row = 0; row < kCells; ++row) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int column = 0; column <= kCells; ++column) {
            const float s = float(column) / kCells, x = -4 + 8 * s;
            for (int step = 1; step >= 0; --step) {
                const float t = float(row + step) / kCells;
                glTexCoord2f(s, t);
                glVertex3f(x, -3 + 6 * t, 0);
            }
        }
        glEnd();
    }
}

void separateSpecularTextured(const Canvas& canvas) {
    texturedSpecularWall(canvas, GL_SEPARATE_SPECULAR_COLOR);
}
void singleColourTextured(const Canvas& canvas) {
    texturedSpecularWall(canvas, GL_SINGLE_COLOR);
}

// Two-sided lighting with a separate specular colour on both faces.
void twoSidedSeparateSpecular(const Canvas& canvas) {
    beginLit(canvas);
    frontBackMaterials();
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    setLight(GL_LIGHT0, GL_POSITION, 0.2f, 0.9f, 1, 0);
    setLight(GL_LIGHT1, GL_POSITION, -0.5f, -0.3f, 1, 0);
    setLight(GL_LIGHT1, GL_DIFFUSE, 0.4f, 0.4f, 0.4f, 1);
    setLight(GL_LIGHT1, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    openCylinder(40);
}

// A light position is transformed by the modelview in force when it is set, not when drawing.
void lightPositionedUnderRotation(const Canvas& canvas) {
    beginLit(canvas);
    shinyGreyMaterial();
    glPushMatrix();
    glRotatef(70, 0, 1, 0); // turns the light from +z to the right
    setLight(GL_LIGHT0, GL_POSITION, 0, 0.6f, 1, 0);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0, 0, -7);
    glRotatef(120, 0, 0, 1);
    glTranslatef(1, 1, -3); // this matrix is set after the light: it must not move it
    setLight(GL_LIGHT1, GL_POSITION, 0.5f, 0.5f, 0.5f, 1);
    glPopMatrix();
    setLight(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.3f, 0.9f, 1);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    sphereAndWall();
}

// Torus orbiting positions under a camera rotation: the light set with an identity modelview moves
// with the camera (a head light) ...
void lightAttachedToCamera(const Canvas& canvas) {
    beginLit(canvas);
    shinyGreyMaterial();
    setLight(GL_LIGHT0, GL_POSITION, 0.4f, 0.6f, 0, 1);
    glEnable(GL_LIGHT0);
    glRotatef(35, 0, 1, 0); // the camera turns; the light stays put in eye space
    glTranslatef(2.5f, 0, -6);
    glRotatef(30, 1, 0, 0);
    drawTorus(1.4f, 0.5f, 32, 16);
}

// ... while the light set after the camera transform stays fixed in the world.
void lightAttachedToWorld(const Canvas& canvas) {
    beginLit(canvas);
    shinyGreyMaterial();
    glRotatef(35, 0, 1, 0);
    glTranslatef(2.5f, 0, -6);
    setLight(GL_LIGHT0, GL_POSITION, 0.4f, 0.6f, 0, 1);
    glEnable(GL_LIGHT0);
    glRotatef(30, 1, 0, 0);
    drawTorus(1.4f, 0.5f, 32, 16);
}

// Lit alpha is the material's diffuse alpha: a half-transparent sphere over coloured bars.
void litAlphaBlend(const Canvas& canvas) {
    clearAll(0.05f, 0.05f, 0.1f);
    usePixelCoordinates(canvas);
    for (int bar = 0; bar < 4; ++bar) {
        setPaletteColour(bar);
        drawRect(float(bar) * 40, 0, float(bar) * 40 + 30, 120);
    }
    useLitPerspective(canvas);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE); // only front faces, so each pixel blends once
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_LIGHTING);
    shinyGreyMaterial();
    setMaterial(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 0.45f);
    setLight(GL_LIGHT0, GL_POSITION, -0.5f, 0.5f, 1, 0);
    glEnable(GL_LIGHT0);
    glTranslatef(0, 0, -7);
    drawSphere(2.0f, 32, 24);
}

// A coarse sphere, flat shaded: one colour per quad (its provoking vertex's).
void coarseSphere(const Canvas& canvas, GLenum shadeModel) {
    beginLit(canvas);
    shinyGreyMaterial();
    glShadeModel(shadeModel);
    setLight(GL_LIGHT0, GL_POSITION, -0.6f, 0.7f, 1, 0);
    glEnable(GL_LIGHT0);
    glTranslatef(0, 0, -7);
    glRotatef(20, 1, 0, 0);
    drawSphere(2.0f, 10, 7);
}

void flatCoarseSphere(const Canvas& canvas) {
    coarseSphere(canvas, GL_FLAT);
}
void smoothCoarseSphere(const Canvas& canvas) {
    coarseSphere(canvas, GL_SMOOTH);
}

// Material, light and light-model calls compiled into a list do nothing until it is called.
void displayListLighting(const Canvas& canvas) {
    beginLit(canvas);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    setMaterial(GL_FRONT, GL_DIFFUSE, 0.3f, 0.8f, 0.9f, 1);
    setMaterial(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    setLight(GL_LIGHT2, GL_DIFFUSE, 1, 0.8f, 0.6f, 1);
    setLight(GL_LIGHT2, GL_SPECULAR, 1, 1, 1, 1);
    setLight(GL_LIGHT2, GL_POSITION, 1, 1, 0.5f, 0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, std::array<GLfloat, 4>{0.3f, 0.1f, 0.1f, 1}.data());
    glEndList();
    glEnable(GL_LIGHT2);
    glPushMatrix();
    glTranslatef(-1.7f, 0, -7);
    drawSphere(1.3f, 28, 20); // before the call: default material, black light 2
    glPopMatrix();
    glCallList(list);
    glTranslatef(1.7f, 0, -7);
    drawSphere(1.3f, 28, 20);
    glDeleteLists(list, 1);
}

// A whole lit object in a list, with glShadeModel and glMaterial calls inside, executed twice.
void displayListShadeModel(const Canvas& canvas) {
    beginLit(canvas);
    setLight(GL_LIGHT0, GL_POSITION, -0.5f, 0.8f, 1, 0);
    glEnable(GL_LIGHT0);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glShadeModel(GL_FLAT);
    setMaterial(GL_FRONT, GL_DIFFUSE, 0.9f, 0.4f, 0.3f, 1);
    drawSphere(1.2f, 12, 8);
    glShadeModel(GL_SMOOTH);
    glTranslatef(0, -1.6f, 0);
    setMaterial(GL_FRONT, GL_DIFFUSE, 0.3f, 0.9f, 0.4f, 1);
    drawTorus(0.8f, 0.3f, 16, 8);
    glEndList();
    glTranslatef(-1.8f, 0.6f, -7);
    glCallList(list);
    glTranslatef(3.6f, 1.6f, 0);
    glRotatef(40, 1, 0, 0);
    glCallList(list);
    glDeleteLists(list, 1);
}

// Out-of-range light values raise GL_INVALID_VALUE and must leave the light as it was.
void invalidLightValues(const Canvas& canvas) {
    beginLit(canvas);
    shinyGreyMaterial();
    setLight(GL_LIGHT0, GL_POSITION, -1, 1, 2, 1);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);
    setLight(GL_LIGHT0, GL_SPOT_DIRECTION, 0.2f, -0.2f, -1, 0);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.8f);
    glEnable(GL_LIGHT0);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95); // only [0, 90] and 180 are allowed
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -1);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129); // [0, 128]
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -2);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -1); // attenuation must not be negative
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -0.5f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, -0.1f);
    glLightf(GL_LIGHT0 + 8, GL_DIFFUSE, 1); // past the last light; and a wrong name for glLightf
    glLightf(GL_LIGHT0, GL_DIFFUSE, 0.5f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FLAT); // not a colour control
    while (glGetError() != GL_NO_ERROR) {
    }
    sphereAndWall();
}

constexpr Scene kScenes[] = {
    {"light0_alone", lightAlone<0>},
    {"light1_alone", lightAlone<1>},
    {"light2_alone", lightAlone<2>},
    {"light3_alone", lightAlone<3>},
    {"light4_alone", lightAlone<4>},
    {"light5_alone", lightAlone<5>},
    {"light6_alone", lightAlone<6>},
    {"light7_alone", lightAlone<7>},
    {"lights_sum_channels", lightsSumChannels},
    {"light_defaults", lightDefaults},
    {"light_directional", lightDirectional},
    {"light_positional", lightPositional},
    {"attenuation_constant", attenuationConstant},
    {"attenuation_linear", attenuationLinear},
    {"attenuation_quadratic", attenuationQuadratic},
    {"attenuation_combined", attenuationCombined},
    {"attenuation_directional_ignored", attenuationDirectionalIgnored},
    {"viewer_infinite", viewerInfinite},
    {"viewer_local", viewerLocal},
    {"light_model_ambient", globalAmbient},
    {"light_model_ambient_with_light", globalAmbientWithLight},
    {"material_emission", emission},
    {"two_sided_cylinder", twoSidedCylinder},
    {"one_sided_cylinder", oneSidedCylinder},
    {"two_sided_clipped_sphere", twoSidedClippedSphere},
    {"two_sided_separate_specular", twoSidedSeparateSpecular},
    {"separate_specular_untextured", separateSpecularUntextured},
    {"single_colour_untextured", singleColourUntextured},
    {"separate_specular_textured", separateSpecularTextured},
    {"single_colour_textured", singleColourTextured},
    {"light_positioned_under_rotation", lightPositionedUnderRotation},
    {"light_attached_to_camera", lightAttachedToCamera},
    {"light_attached_to_world", lightAttachedToWorld},
    {"lit_alpha_blend", litAlphaBlend},
    {"shade_flat_coarse_sphere", flatCoarseSphere},
    {"shade_smooth_coarse_sphere", smoothCoarseSphere},
    {"display_list_lighting", displayListLighting},
    {"display_list_shade_model", displayListShadeModel},
    {"light_invalid_values", invalidLightValues},
};

} // namespace

std::span<const Scene> lightingScenes() {
    return kScenes;
}

} // namespace conformance
