// Texturing (GL 1.5 section 3.8): filters and wrap modes on magnified quads, every texture function on
// every base format, the texture matrix, unpack modes with glTexSubImage2D, a perspective plane, and
// texture coordinate generation (section 2.11.4: sphere map, object- and eye-linear planes).
// Vertex colours and texture coordinates are affine in position on quads (see README.md).
#include "lit_geometry.h"
#include "scene_helpers.h"

#include <cstdint>
#include <vector>

namespace conformance {

namespace {

// Deterministic texel bytes (a small linear congruential generator), so both libraries get one image.
std::vector<uint8_t> patternBytes(int count, uint32_t seed) {
    std::vector<uint8_t> bytes(count);
    for (uint8_t& byte : bytes) {
        seed = seed * 1664525u + 1013904223u;
        byte = static_cast<uint8_t>(seed >> 24);
    }
    return bytes;
}

void uploadTexture(GLenum internalFormat, GLenum format, int components, int size, uint32_t seed) {
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const std::vector<uint8_t> texels = patternBytes(size * size * components, seed);
    glTexImage2D(GL_TEXTURE_2D, 0, internalFormat, size, size, 0, format, GL_UNSIGNED_BYTE, texels.data());
}

void setSampler(GLenum filter, GLenum wrap) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    const float border[4] = {0.9f, 0.2f, 0.6f, 0.8f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
}

// A quad with texture coordinates (s0, t0) .. (s1, t1) across it and an affine colour gradient.
void texturedRect(float left, float bottom, float right, float top, float s0, float t0, float s1, float t1) {
    glBegin(GL_QUADS);
    glColor4f(0.9f, 0.3f, 0.6f, 0.9f);
    glTexCoord2f(s0, t0);
    glVertex2f(left, bottom);
    glColor4f(0.2f, 0.8f, 0.5f, 0.5f);
    glTexCoord2f(s1, t0);
    glVertex2f(right, bottom);
    glColor4f(0.0f, 1.0f, 0.7f, 0.3f); // bottom-right + top-left - bottom-left: affine
    glTexCoord2f(s1, t1);
    glVertex2f(right, top);
    glColor4f(0.7f, 0.5f, 0.8f, 0.7f);
    glTexCoord2f(s0, t1);
    glVertex2f(left, top);
    glEnd();
}

// One stretched 8x8 RGBA texture over most of the canvas, coordinates past [0, 1] on both sides.
template <GLenum Filter, GLenum Wrap> void filterAndWrap(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    uploadTexture(GL_RGBA, GL_RGBA, 4, 8, 7);
    setSampler(Filter, Wrap);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    // No pixel centre maps exactly onto a texel edge: there NEAREST would follow interpolation rounding.
    texturedRect(6, 5, 154, 115, -0.6f, -0.4417f, 1.7f, 1.5523f);
}

struct BaseFormat {
    GLenum internalFormat, format;
    int components;
};

// Every base format of table 3.15, including a sized and a legacy-count internal format.
constexpr BaseFormat kBaseFormats[] = {
    {GL_ALPHA, GL_ALPHA, 1},
    {GL_LUMINANCE8, GL_LUMINANCE, 1},
    {GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, 2},
    {GL_INTENSITY, GL_LUMINANCE, 1},
    {3, GL_RGB, 3},
    {GL_RGBA8, GL_BGRA, 4},
};

// One texture function on each base format, six quads, blending on so alpha shows too.
template <GLenum EnvMode> void environment(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.1f, 0.1f, 0.3f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    const float envColor[4] = {0.3f, 0.8f, 0.1f, 0.6f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColor);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, EnvMode);
    glEnable(GL_TEXTURE_2D);
    for (int i = 0; i < 6; ++i) {
        const BaseFormat& format = kBaseFormats[i];
        uploadTexture(format.internalFormat, format.format, format.components, 4, 11 + i);
        setSampler(GL_LINEAR, GL_REPEAT);
        const float left = 4 + (i % 3) * 52.0f, bottom = 4 + (i / 3) * 58.0f;
        texturedRect(left, bottom, left + 48, bottom + 54, 0.0f, 0.0f, 1.0f, 1.0f);
    }
}

void textureMatrix(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    uploadTexture(GL_RGB, GL_RGB, 3, 4, 21);
    setSampler(GL_LINEAR, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(0.25f, 0.1f, 0);
    glRotatef(30, 0, 0, 1);
    glScalef(1.5f, 0.75f, 1);
    glMatrixMode(GL_MODELVIEW);
    texturedRect(10, 10, 150, 110, 0, 0, 1, 1);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

// The camera of the ground-plane scenes: a perspective frustum reaching 40 units, identity modelview.
void useGroundPerspective(const Canvas& canvas) {
    glViewport(0, 0, canvas.width, canvas.height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 1, 40);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

// A ground plane in perspective, drawn as triangles: perspective-correct coordinates and minification
// toward the horizon (both filters LINEAR, so the min/mag choice does not matter).
void perspectivePlane(const Canvas& canvas) {
    useGroundPerspective(canvas);
    clearAll(0, 0, 0);
    uploadTexture(GL_RGBA, GL_RGBA, 4, 8, 33);
    setSampler(GL_LINEAR, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_TRIANGLES);
    const float corners[4][4] = {{-3, -1, -1.5f, 0}, {3, -1, -1.5f, 0}, {3, -1, -12, 0}, {-3, -1, -12, 0}};
    const float texCoords[4][2] = {{0, 0}, {3, 0}, {3, 6}, {0, 6}};
    for (int index : {0, 1, 2, 0, 2, 3}) {
        glTexCoord2fv(texCoords[index]);
        glVertex3fv(corners[index]);
    }
    glEnd();
}

// Unpack modes (alignment, row length, skips, BGR) and a glTexSubImage2D patch, nearest-filtered.
void unpackAndSubImage(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    const std::vector<uint8_t> source = patternBytes(12 * 10 * 3 + 64, 41);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 11);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 8, 8, 0, GL_BGR, GL_UNSIGNED_BYTE, source.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    const std::vector<uint8_t> patch = patternBytes(3 * 2 * 4, 43);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 5, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, patch.data());
    setSampler(GL_NEAREST, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    texturedRect(16, 12, 144, 108, 0, 0, 1, 1);
}

// A lit, rotated sphere with a sphere-mapped texture modulating its colour: the reflection vector
// comes from the eye-space normal (the rotation must reach it) and the eye position.
void texGenSphereMap(const Canvas& canvas) {
    useLitPerspective(canvas);
    clearAll(0.05f, 0.05f, 0.1f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    setLight(GL_LIGHT0, GL_POSITION, -2, 3, 4, 0);
    setMaterial(GL_FRONT, GL_DIFFUSE, 0.8f, 0.8f, 0.7f, 1);
    setMaterial(GL_FRONT, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1);
    uploadTexture(GL_RGB, GL_RGB, 3, 8, 51);
    setSampler(GL_LINEAR, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glTranslatef(0.2f, -0.1f, -6);
    glRotatef(35, 1, 0.4f, 0);
    drawSphere(1.8f, 24, 16);
}

// Diagonal stripes from object-linear S and T on a rotated quad in pixel coordinates: the planes act
// on object coordinates, so the stripes turn with the quad. Texture coordinates are affine in object
// position, as GL_QUADS needs.
void texGenObjectLinear(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    uploadTexture(GL_RGBA, GL_RGBA, 4, 4, 61);
    setSampler(GL_NEAREST, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    const float sPlane[4] = {0.0213f, 0.0071f, 0, 0.0137f};
    const float tPlane[4] = {-0.0049f, 0.0187f, 0, 0.0311f};
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, sPlane);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, tPlane);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glTranslatef(80, 60, 0);
    glRotatef(20, 0, 0, 1);
    texturedRect(-55, -42, 55, 42, 0, 0, 0, 0); // the given coordinates are replaced
}

// Eye-linear S and T, planes given under one modelview and a perspective ground plane drawn under
// another: the stripes stay fixed in eye space. Q is eye-linear too, so the division by q shows.
void texGenEyeLinear(const Canvas& canvas) {
    useGroundPerspective(canvas);
    clearAll(0, 0, 0);
    uploadTexture(GL_RGB, GL_RGB, 3, 4, 71);
    setSampler(GL_LINEAR, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glRotatef(15, 0, 0, 1);
    const float sPlane[4] = {0.9f, 0.2f, 0.05f, 0.3f};
    const float tPlane[4] = {-0.1f, 0.7f, 0.3f, 0.1f};
    const float qPlane[4] = {0.02f, 0.01f, -0.05f, 0.9f};
    for (GLenum coord : {GL_S, GL_T, GL_Q})
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, sPlane);
    glTexGenfv(GL_T, GL_EYE_PLANE, tPlane);
    glTexGenfv(GL_Q, GL_EYE_PLANE, qPlane);
    for (GLenum cap : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_Q})
        glEnable(cap);
    glLoadIdentity();
    glTranslatef(0.3f, 0, 0);
    glRotatef(-10, 0, 1, 0);
    glBegin(GL_TRIANGLES);
    const float corners[4][3] = {{-3, -1, -1.5f}, {3, -1, -1.5f}, {3, -1, -12}, {-3, -1, -12}};
    for (int index : {0, 1, 2, 0, 2, 3})
        glVertex3fv(corners[index]);
    glEnd();
}

// The ground plane of perspectivePlane with a GL_FLAT shade model and fog: flat shading takes the
// colour from the provoking vertex only, texture coordinates and the fog distance are still
// interpolated (GL 1.5 section 2.14.7).
void flatShadedTexturedFog(const Canvas& canvas) {
    useGroundPerspective(canvas);
    clearAll(0, 0, 0);
    uploadTexture(GL_RGBA, GL_RGBA, 4, 8, 35);
    setSampler(GL_LINEAR, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glShadeModel(GL_FLAT);
    const float fogColor[4] = {0.4f, 0.5f, 0.6f, 1};
    glFogfv(GL_FOG_COLOR, fogColor);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2);
    glFogf(GL_FOG_END, 14);
    glEnable(GL_FOG);
    glBegin(GL_TRIANGLES);
    const float corners[4][3] = {{-3, -1, -1.5f}, {3, -1, -1.5f}, {3, -1, -12}, {-3, -1, -12}};
    const float texCoords[4][2] = {{0, 0}, {3, 0}, {3, 6}, {0, 6}};
    const float colors[2][3] = {{1.0f, 0.8f, 0.6f}, {0.6f, 0.9f, 1.0f}};
    int vertex = 0;
    for (int index : {0, 1, 2, 0, 2, 3}) {
        glColor3fv(colors[vertex++ / 3]);
        glTexCoord2fv(texCoords[index]);
        glVertex3fv(corners[index]);
    }
    glEnd();
    glShadeModel(GL_SMOOTH);
}

// A 32x32 texture whose mipmap levels differ in colour (each level its own pattern and tint), so the
// level chosen at each pixel shows.
void uploadMipmaps(uint32_t seed) {
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const uint8_t tints[6][3] = {{255, 64, 64},  {64, 255, 64},  {64, 64, 255},
                                 {255, 255, 64}, {255, 64, 255}, {64, 255, 255}};
    for (int level = 0, size = 32; size >= 1; ++level, size /= 2) {
        std::vector<uint8_t> texels = patternBytes(size * size * 3, seed + uint32_t(level));
        for (size_t i = 0; i < texels.size(); ++i)
            texels[i] = uint8_t((texels[i] / 2 + 64) * tints[level][i % 3] / 255);
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, texels.data());
    }
}

// The ground plane under a min filter: from magnified near the camera to many texels a pixel toward
// the horizon, so every level is read (and the min/mag switch). MAG is LINEAR.
template <GLenum MinFilter> void setUpMinifiedGround(const Canvas& canvas) {
    useGroundPerspective(canvas);
    clearAll(0, 0, 0);
    if (MinFilter == GL_NEAREST || MinFilter == GL_LINEAR)
        uploadTexture(GL_RGB, GL_RGB, 3, 32, 81);
    else
        uploadMipmaps(83);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, MinFilter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glRotatef(20, 0, 1, 0);
}

void drawMinifiedGround() {
    glBegin(GL_TRIANGLES);
    const float corners[4][3] = {{-4, -1, -1.2f}, {4, -1, -1.2f}, {4, -1, -39}, {-4, -1, -39}};
    const float texCoords[4][2] = {{0, 0}, {1.3f, 0}, {1.3f, 12.7f}, {0, 12.7f}};
    for (int index : {0, 1, 2, 0, 2, 3}) {
        glTexCoord2fv(texCoords[index]);
        glVertex3fv(corners[index]);
    }
    glEnd();
}

template <GLenum MinFilter> void minifiedGround(const Canvas& canvas) {
    setUpMinifiedGround<MinFilter>(canvas);
    drawMinifiedGround();
}

// minifiedGround's mipmaps with GL 1.2's level range and lambda clamps and GL 1.4's biases: levels 1
// to 3 only, lambda biased by the texture's and the unit's bias, then clamped to [0.4, 1.7].
template <GLenum MinFilter> void clampedMipmapGround(const Canvas& canvas) {
    setUpMinifiedGround<MinFilter>(canvas);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 0.4f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1.7f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, -0.6f);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.35f);
    drawMinifiedGround();
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.0f);
}

// A 1D texture (GL 1.5 section 3.8): 16 texels across a quad, t varying too (and ignored); a quad with
// GL_TEXTURE_2D enabled as well, whose texture is incomplete (its default min filter wants mipmaps), so
// the 1D texture stays in use (Mesa's rule: the first enabled target with a complete texture); then a
// mipmapped 1D texture on a ground plane.
void oneDimensional(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0, 0, 0);
    GLuint names[2] = {0, 0};
    glGenTextures(2, names);
    glBindTexture(GL_TEXTURE_1D, names[0]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const std::vector<uint8_t> texels = patternBytes(16 * 4, 91);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    uploadTexture(GL_RGB, GL_RGB, 3, 4, 93);
    glEnable(GL_TEXTURE_1D);
    texturedRect(8, 64, 152, 112, -0.1f, 0.3f, 1.1f, 2.7f);
    glEnable(GL_TEXTURE_2D);
    texturedRect(8, 36, 152, 60, 0, 0, 1, 1);
    glDisable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_1D, names[1]);
    for (int level = 0, size = 16; size >= 1; ++level, size /= 2) {
        std::vector<uint8_t> levelTexels = patternBytes(size * 3, 95 + uint32_t(level));
        glTexImage1D(GL_TEXTURE_1D, level, GL_RGB, size, 0, GL_RGB, GL_UNSIGNED_BYTE, levelTexels.data());
    }
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    useGroundPerspective(canvas);
    glViewport(0, 0, canvas.width, canvas.height / 4);
    glBegin(GL_TRIANGLES);
    const float corners[4][3] = {{-4, -1, -1.2f}, {4, -1, -1.2f}, {4, -1, -39}, {-4, -1, -39}};
    const float sCoords[4] = {0, 0, 9.0f, 9.0f};
    for (int index : {0, 1, 2, 0, 2, 3}) {
        glTexCoord1f(sCoords[index]);
        glVertex3fv(corners[index]);
    }
    glEnd();
    glDisable(GL_TEXTURE_1D);
}

// One GL_COMBINE set-up (GL 1.5 section 3.8.13): functions, the three arguments' sources and operands
// for RGB and alpha, and the scales.
struct CombineSetup {
    GLenum rgbFunction, alphaFunction;
    GLenum rgbSource[3], alphaSource[3];
    GLenum rgbOperand[3], alphaOperand[3];
    float rgbScale, alphaScale;
};

void applyCombine(const CombineSetup& setup) {
    constexpr GLenum kRgbSources[] = {GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB};
    constexpr GLenum kAlphaSources[] = {GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA};
    constexpr GLenum kRgbOperands[] = {GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB};
    constexpr GLenum kAlphaOperands[] = {GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA};
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, setup.rgbFunction);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, setup.alphaFunction);
    for (int i = 0; i < 3; ++i) {
        glTexEnvi(GL_TEXTURE_ENV, kRgbSources[i], setup.rgbSource[i]);
        glTexEnvi(GL_TEXTURE_ENV, kAlphaSources[i], setup.alphaSource[i]);
        glTexEnvi(GL_TEXTURE_ENV, kRgbOperands[i], setup.rgbOperand[i]);
        glTexEnvi(GL_TEXTURE_ENV, kAlphaOperands[i], setup.alphaOperand[i]);
    }
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, setup.rgbScale);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, setup.alphaScale);
}

constexpr GLenum kTex = GL_TEXTURE, kPrimary = GL_PRIMARY_COLOR, kConst = GL_CONSTANT, kPrev = GL_PREVIOUS;
constexpr GLenum kColor = GL_SRC_COLOR, kInvColor = GL_ONE_MINUS_SRC_COLOR, kAlpha = GL_SRC_ALPHA,
                 kInvAlpha = GL_ONE_MINUS_SRC_ALPHA;
// clang-format off
// Every function of GL_COMBINE_RGB (with the alpha functions beside them), the default operands.
constexpr CombineSetup kCombineFunctions[] = {
    {GL_REPLACE, GL_REPLACE, {kTex, kPrimary, kConst}, {kPrimary, kTex, kConst}, {kColor, kColor, kAlpha}, {kAlpha, kAlpha, kAlpha}, 1, 1},
    {GL_MODULATE, GL_MODULATE, {kTex, kPrimary, kConst}, {kTex, kPrimary, kConst}, {kColor, kColor, kAlpha}, {kAlpha, kAlpha, kAlpha}, 1, 1},
    {GL_ADD, GL_ADD, {kTex, kPrimary, kConst}, {kTex, kConst, kConst}, {kColor, kColor, kAlpha}, {kAlpha, kAlpha, kAlpha}, 1, 1},
    {GL_ADD_SIGNED, GL_ADD_SIGNED, {kTex, kPrev, kConst}, {kTex, kPrev, kConst}, {kColor, kColor, kAlpha}, {kAlpha, kAlpha, kAlpha}, 1, 1},
    {GL_INTERPOLATE, GL_INTERPOLATE, {kTex, kConst, kPrimary}, {kTex, kConst, kPrimary}, {kColor, kColor, kAlpha}, {kAlpha, kAlpha, kAlpha}, 1, 1},
    {GL_SUBTRACT, GL_SUBTRACT, {kTex, kPrimary, kConst}, {kPrimary, kTex, kConst}, {kColor, kColor, kAlpha}, {kAlpha, kAlpha, kAlpha}, 1, 1},
    {GL_DOT3_RGB, GL_MODULATE, {kTex, kPrimary, kConst}, {kTex, kPrimary, kConst}, {kColor, kColor, kAlpha}, {kAlpha, kAlpha, kAlpha}, 1, 1},
    {GL_DOT3_RGBA, GL_REPLACE, {kTex, kConst, kConst}, {kPrimary, kTex, kConst}, {kColor, kColor, kAlpha}, {kAlpha, kAlpha, kAlpha}, 1, 1},
};
// The other operands, and the scales 2 and 4 (with the clamp they lead to).
constexpr CombineSetup kCombineOperandsAndScales[] = {
    {GL_MODULATE, GL_MODULATE, {kTex, kPrimary, kConst}, {kTex, kPrimary, kConst}, {kInvColor, kColor, kAlpha}, {kInvAlpha, kAlpha, kAlpha}, 1, 1},
    {GL_MODULATE, GL_ADD, {kTex, kPrimary, kConst}, {kTex, kPrimary, kConst}, {kAlpha, kInvAlpha, kAlpha}, {kAlpha, kInvAlpha, kAlpha}, 1, 1},
    {GL_INTERPOLATE, GL_INTERPOLATE, {kPrimary, kConst, kTex}, {kPrimary, kConst, kTex}, {kColor, kInvColor, kInvColor}, {kAlpha, kInvAlpha, kInvAlpha}, 1, 1},
    {GL_INTERPOLATE, GL_SUBTRACT, {kTex, kPrimary, kTex}, {kConst, kTex, kTex}, {kColor, kColor, kAlpha}, {kInvAlpha, kAlpha, kAlpha}, 2, 1},
    {GL_MODULATE, GL_MODULATE, {kTex, kPrimary, kConst}, {kTex, kPrimary, kConst}, {kColor, kColor, kAlpha}, {kAlpha, kAlpha, kAlpha}, 2, 4},
    {GL_ADD_SIGNED, GL_ADD_SIGNED, {kTex, kConst, kConst}, {kTex, kConst, kConst}, {kColor, kInvColor, kAlpha}, {kAlpha, kAlpha, kAlpha}, 4, 2},
    {GL_DOT3_RGBA, GL_REPLACE, {kTex, kPrimary, kConst}, {kTex, kTex, kConst}, {kColor, kInvColor, kAlpha}, {kAlpha, kAlpha, kAlpha}, 2, 4},
    {GL_SUBTRACT, GL_ADD, {kConst, kTex, kConst}, {kConst, kTex, kConst}, {kColor, kAlpha, kAlpha}, {kInvAlpha, kAlpha, kAlpha}, 4, 4},
};
// clang-format on

// Eight quads in a 4 x 2 grid, each with one set-up, over an 8x8 RGBA texture (texture coordinates
// past its edges, linear filtering) and the colour gradient of texturedRect.
template <const CombineSetup (&Setups)[8]> void combine(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.1f, 0.1f, 0.3f);
    const float envColor[4] = {0.3f, 0.8f, 0.1f, 0.6f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColor);
    uploadTexture(GL_RGBA, GL_RGBA, 4, 8, 23);
    setSampler(GL_LINEAR, GL_REPEAT);
    glEnable(GL_TEXTURE_2D);
    for (int i = 0; i < 8; ++i) {
        applyCombine(Setups[i]);
        const float left = 4 + (i % 4) * 39.0f, bottom = 4 + (i / 4) * 57.0f;
        texturedRect(left, bottom, left + 36, bottom + 54, -0.3f, -0.2f, 1.4f, 1.3f);
    }
}

// INTERPOLATE and DOT3_RGB of the texture with the constant on every base format (table 3.21 says
// which texel components each gives the sources).
void combineFormats(const Canvas& canvas) {
    usePixelCoordinates(canvas);
    clearAll(0.1f, 0.1f, 0.3f);
    const float envColor[4] = {0.7f, 0.2f, 0.9f, 0.4f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColor);
    glEnable(GL_TEXTURE_2D);
    for (int i = 0; i < 12; ++i) {
        const BaseFormat& format = kBaseFormats[i % 6];
        uploadTexture(format.internalFormat, format.format, format.components, 4, 31 + i);
        setSampler(GL_NEAREST, GL_REPEAT);
        const CombineSetup setup = {i < 6 ? GLenum(GL_INTERPOLATE) : GLenum(GL_DOT3_RGB),
                                    GL_INTERPOLATE,
                                    {kTex, kPrimary, kConst},
                                    {kTex, kPrimary, kConst},
                                    {kColor, kColor, kAlpha},
                                    {kAlpha, kAlpha, kAlpha},
                                    1,
                                    1};
        applyCombine(setup);
        const float left = 4 + (i % 6) * 26.0f, bottom = 4 + (i / 6) * 57.0f;
        // 6 x 13 pixels a texel: no pixel centre on a texel edge, where NEAREST would follow rounding.
        texturedRect(left, bottom, left + 24, bottom + 52, 0.0f, 0.0f, 1.0f, 1.0f);
    }
}

constexpr Scene kScenes[] = {
    {"texture_nearest_repeat", filterAndWrap<GL_NEAREST, GL_REPEAT>},
    {"texture_nearest_clamp", filterAndWrap<GL_NEAREST, GL_CLAMP>},
    {"texture_nearest_clamp_to_border", filterAndWrap<GL_NEAREST, GL_CLAMP_TO_BORDER>},
    {"texture_nearest_mirrored_repeat", filterAndWrap<GL_NEAREST, GL_MIRRORED_REPEAT>},
    {"texture_linear_repeat", filterAndWrap<GL_LINEAR, GL_REPEAT>},
    {"texture_linear_clamp_to_edge", filterAndWrap<GL_LINEAR, GL_CLAMP_TO_EDGE>},
    {"texture_linear_clamp", filterAndWrap<GL_LINEAR, GL_CLAMP>},
    {"texture_linear_clamp_to_border", filterAndWrap<GL_LINEAR, GL_CLAMP_TO_BORDER>},
    {"texture_linear_mirrored_repeat", filterAndWrap<GL_LINEAR, GL_MIRRORED_REPEAT>},
    {"texture_env_modulate", environment<GL_MODULATE>},
    {"texture_env_replace", environment<GL_REPLACE>},
    {"texture_env_decal", environment<GL_DECAL>},
    {"texture_env_blend", environment<GL_BLEND>},
    {"texture_env_add", environment<GL_ADD>},
    {"texture_matrix", textureMatrix},
    {"texture_perspective_plane", perspectivePlane},
    {"texture_unpack_subimage", unpackAndSubImage},
    {"texgen_sphere_map_lit", texGenSphereMap},
    {"texgen_object_linear_stripes", texGenObjectLinear},
    {"texgen_eye_linear_stripes", texGenEyeLinear},
    {"texture_flat_shaded_fog", flatShadedTexturedFog},
    {"texture_minified_nearest", minifiedGround<GL_NEAREST>},
    {"texture_minified_linear", minifiedGround<GL_LINEAR>},
    {"texture_mipmap_nearest_nearest", minifiedGround<GL_NEAREST_MIPMAP_NEAREST>},
    {"texture_mipmap_linear_nearest", minifiedGround<GL_LINEAR_MIPMAP_NEAREST>},
    {"texture_mipmap_nearest_linear", minifiedGround<GL_NEAREST_MIPMAP_LINEAR>},
    {"texture_mipmap_linear_linear", minifiedGround<GL_LINEAR_MIPMAP_LINEAR>},
    {"texture_mipmap_clamped_nearest", clampedMipmapGround<GL_NEAREST_MIPMAP_NEAREST>},
    {"texture_mipmap_clamped_linear", clampedMipmapGround<GL_LINEAR_MIPMAP_LINEAR>},
    {"texture_1d", oneDimensional},
    {"texture_combine_functions", combine<kCombineFunctions>},
    {"texture_combine_operands_scales", combine<kCombineOperandsAndScales>},
    {"texture_combine_formats", combineFormats},
};

} // namespace

std::span<const Scene> textureScenes() {
    return kScenes;
}

} // namespace conformance
