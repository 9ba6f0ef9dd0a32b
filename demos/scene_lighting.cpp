#include "scene_lighting.h"

#include "materials.h"
#include "scene_common.h"

#include <GL/glext.h>

#include <cmath>
#include <numbers>

namespace demos {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kBackground[4] = {0.05f, 0.06f, 0.09f, 1.0f};

// ------------------------------------------------------------------ shapes (unit sizes; lists)

// A floor of many small quads: Gouraud shading only samples the spotlight at vertices, so a fine grid
// shows its circle, and a coarser look next to Phong shows what per-pixel lighting adds.
void emitFloor(float halfWidth, float nearZ, float farZ, int cells) {
    glNormal3f(0, 1, 0);
    for (int row = 0; row < cells; ++row) {
        const float z0 = nearZ + (farZ - nearZ) * row / cells,
                    z1 = nearZ + (farZ - nearZ) * (row + 1) / cells;
        glBegin(GL_QUAD_STRIP);
        for (int column = 0; column <= cells; ++column) {
            const float x = -halfWidth + 2 * halfWidth * column / cells;
            glVertex3f(x, 0, z1); // far edge first: counter-clockwise seen from above
            glVertex3f(x, 0, z0);
        }
        glEnd();
    }
}

// A unit sphere as quad strips from pole to pole; the normal is the position.
void emitSphere(int stacks, int slices) {
    for (int stack = 0; stack < stacks; ++stack) {
        glBegin(GL_QUAD_STRIP);
        for (int slice = 0; slice <= slices; ++slice) {
            const float theta = 2 * kPi * slice / slices;
            for (int edge : {stack, stack + 1}) {
                const float phi = kPi * edge / stacks;
                const float x = std::sin(phi) * std::cos(theta), y = std::cos(phi),
                            z = -std::sin(phi) * std::sin(theta);
                glNormal3f(x, y, z);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

// A torus around the z axis: ring radius majorRadius, tube radius minorRadius.
void emitTorus(float majorRadius, float minorRadius, int rings, int sides) {
    for (int ring = 0; ring < rings; ++ring) {
        glBegin(GL_QUAD_STRIP);
        for (int side = 0; side <= sides; ++side) {
            const float phi = 2 * kPi * side / sides;
            for (int edge : {ring, ring + 1}) {
                const float theta = 2 * kPi * edge / rings;
                const float nx = std::cos(phi) * std::cos(theta), ny = std::cos(phi) * std::sin(theta);
                const float nz = std::sin(phi);
                glNormal3f(nx, ny, nz);
                glVertex3f(majorRadius * std::cos(theta) + minorRadius * nx,
                           majorRadius * std::sin(theta) + minorRadius * ny, minorRadius * nz);
            }
        }
        glEnd();
    }
}

// An open unit tube along y (no caps): its inside is back-facing, which is what two-sided lighting is for.
void emitTube(int slices) {
    glBegin(GL_QUAD_STRIP);
    for (int slice = 0; slice <= slices; ++slice) {
        const float theta = 2 * kPi * slice / slices;
        const float x = std::cos(theta), z = -std::sin(theta);
        glNormal3f(x, 0, z);
        glVertex3f(x, 1, z);
        glVertex3f(x, -1, z);
    }
    glEnd();
}

template <typename Emit> GLuint compileList(Emit emit) {
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    emit();
    glEndList();
    return list;
}

// ------------------------------------------------------------------ lights (set in world space)

struct LightSetup {
    float position[4];
    float diffuse[4];
    float spotDirection[3] = {0, 0, -1};
    float spotCutoff = 180; // 180: not a spotlight
    float spotExponent = 0;
    float linearAttenuation = 0;
};

// Lights 1-7 (light 0 is the movable spotlight): a key and a fill, coloured point lights, a light from
// below and a narrow spot from the viewer's side, so that each key shows something different.
LightSetup fixedLight(int index) {
    switch (index) {
    case 1:
        return {{-1.0f, 1.5f, 1.0f, 0}, {0.65f, 0.65f, 0.6f, 1}};
    case 2:
        return {{1.0f, 0.3f, 0.5f, 0}, {0.15f, 0.2f, 0.35f, 1}};
    case 3:
        return {{-3.0f, 1.2f, 2.0f, 1}, {0.9f, 0.15f, 0.1f, 1}, {0, 0, -1}, 180, 0, 0.2f};
    case 4:
        return {{3.0f, 1.2f, 2.0f, 1}, {0.1f, 0.85f, 0.2f, 1}, {0, 0, -1}, 180, 0, 0.2f};
    case 5:
        return {{0.0f, 1.5f, -3.0f, 1}, {0.2f, 0.3f, 1.0f, 1}, {0, 0, -1}, 180, 0, 0.2f};
    case 6:
        return {{0.2f, -1.0f, 0.3f, 0}, {0.5f, 0.2f, 0.6f, 1}};
    default:
        return {{0.0f, 2.5f, 6.0f, 1}, {0.2f, 0.9f, 0.9f, 1}, {0, -0.3f, -1}, 8, 20, 0};
    }
}

LightSetup spotlight(const LightingOptions& options) {
    return {{options.spotX, 4.0f, options.spotZ, 1}, {1.0f, 0.95f, 0.85f, 1}, {0, -1, 0}, 28, 12, 0};
}

void applyLight(GLenum light, const LightSetup& setup) {
    const float black[4] = {0, 0, 0, 1};
    glLightfv(light, GL_AMBIENT, black);
    glLightfv(light, GL_DIFFUSE, setup.diffuse);
    glLightfv(light, GL_SPECULAR, setup.diffuse);
    glLightfv(light, GL_POSITION, setup.position);
    glLightfv(light, GL_SPOT_DIRECTION, setup.spotDirection);
    glLightf(light, GL_SPOT_CUTOFF, setup.spotCutoff);
    glLightf(light, GL_SPOT_EXPONENT, setup.spotExponent);
    glLightf(light, GL_CONSTANT_ATTENUATION, 1);
    glLightf(light, GL_LINEAR_ATTENUATION, setup.linearAttenuation);
}

void setUpLights(const LightingOptions& options) {
    for (int index = 0; index < kLightCount; ++index) {
        const GLenum light = GL_LIGHT0 + index;
        applyLight(light, index == 0 ? spotlight(options) : fixedLight(index));
        if (options.lightOn[index])
            glEnable(light);
        else
            glDisable(light);
    }
    const float globalAmbient[4] = {0.12f, 0.12f, 0.14f, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, globalAmbient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, options.localViewer);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, options.twoSided);
    glLightModeli(GL_LIGHT_MODEL_SPECULAR_MODEL_SWGL,
                  options.halfVectorSpecular ? GL_HALF_VECTOR_SWGL : GL_REFLECTION_VECTOR_SWGL);
}

void setUpFog(bool enabled) {
    if (!enabled) {
        glDisable(GL_FOG);
        return;
    }
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 7.0f);
    glFogf(GL_FOG_END, 19.0f);
    glFogfv(GL_FOG_COLOR, kBackground);
}

GLenum shadeModelOf(Shading shading) {
    switch (shading) {
    case Shading::Flat:
        return GL_FLAT;
    case Shading::Gouraud:
        return GL_SMOOTH;
    default:
        return GL_PHONG_WIN;
    }
}

// The floor is a fixed matte grey so the preset objects stand out against it.
void applyFloorMaterial() {
    const float ambient[4] = {0.25f, 0.25f, 0.25f, 1}, diffuse[4] = {0.55f, 0.55f, 0.52f, 1};
    const float specular[4] = {0.3f, 0.3f, 0.3f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24);
}

// The inside of the tube gets its own colour so that two-sided lighting is plain to see.
void applyTubeInsideMaterial() {
    const float ambient[4] = {0.05f, 0.15f, 0.15f, 1}, diffuse[4] = {0.2f, 0.7f, 0.65f, 1};
    const float specular[4] = {0.5f, 0.5f, 0.5f, 1};
    glMaterialfv(GL_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_BACK, GL_SHININESS, 32);
}

void placeAndCall(GLuint list, float x, float y, float z, float scale) {
    glPushMatrix();
    glTranslatef(x, y, z);
    glScalef(scale, scale, scale);
    glCallList(list);
    glPopMatrix();
}

} // namespace

const char* shadingName(Shading shading) {
    switch (shading) {
    case Shading::Flat:
        return "flat";
    case Shading::Gouraud:
        return "gouraud";
    default:
        return "phong";
    }
}

std::string describe(const LightingOptions& options) {
    std::string lights;
    for (int index = 0; index < kLightCount; ++index)
        lights += options.lightOn[index] ? char('1' + index) : '-';
    std::string text = std::string(shadingName(options.shading)) + ", " +
                       materialPresets()[options.materialIndex].name + ", lights " + lights;
    if (options.localViewer) text += ", local viewer";
    if (options.twoSided) text += ", two-sided";
    if (options.fog) text += ", fog";
    text += options.halfVectorSpecular ? ", half-vector" : ", reflection-vector";
    return text;
}

LightingScene::LightingScene() {
    floorList_ = compileList([] { emitFloor(7.0f, 4.0f, -10.0f, 28); });
    sphereList_ = compileList([] { emitSphere(20, 32); });
    torusList_ = compileList([] { emitTorus(1.0f, 0.4f, 36, 18); });
    tubeList_ = compileList([] { emitTube(32); });
}

LightingScene::~LightingScene() {
    for (GLuint list : {floorList_, sphereList_, torusList_, tubeList_})
        glDeleteLists(list, 1);
}

void LightingScene::draw(const LightingOptions& options, int width, int height) const {
    glViewport(0, 0, width, height);
    glClearColor(kBackground[0], kBackground[1], kBackground[2], kBackground[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE); // the shapes are unit-sized and scaled into place
    glShadeModel(shadeModelOf(options.shading));

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    setPerspective(40, double(width) / height, 1, 40);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, -1.2f, -9.5f);
    glRotatef(22, 1, 0, 0);

    setUpLights(options);
    setUpFog(options.fog);

    applyFloorMaterial();
    glCallList(floorList_);

    const MaterialPreset& preset = materialPresets()[options.materialIndex];
    applyMaterial(preset, GL_FRONT_AND_BACK);
    placeAndCall(sphereList_, 0.0f, 1.1f, 0.0f, 1.1f);
    placeAndCall(sphereList_, -1.7f, 0.55f, 1.9f, 0.55f);

    glPushMatrix();
    glTranslatef(2.5f, 1.0f, 0.4f);
    glRotatef(options.spinDegrees, 0, 1, 0);
    glRotatef(-25, 1, 0, 0); // tipped back a little so the hole shows
    placeAndCall(torusList_, 0, 0, 0, 0.75f);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-2.6f, 0.9f, -1.2f);
    glRotatef(options.spinDegrees * 0.5f, 0, 1, 0);
    glRotatef(40, 1, 0, 0.3f);
    glScalef(0.7f, 0.8f, 0.7f);
    applyTubeInsideMaterial();
    glCallList(tubeList_);
    glPopMatrix();
}

} // namespace demos
