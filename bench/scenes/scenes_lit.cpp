// Lit-geometry scenes: a 16x16 grid of tessellated spheres drawn with glDrawElements (plain, fogged,
// per-pixel lit, textured, outlined, with a feature off), and 20 layers of lit full-screen quads (fill
// rate).
#include "lights.h"
#include "mesh.h"
#include "scene.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <vector>

namespace bench {

namespace {

constexpr int kGridSide = 16;

enum class Lights { three, coloured };

// What the feature_off scene switches off, one at a time (its parameter), to show what each costs.
enum class Feature {
    none,
    specular,    // every light's specular colour black
    spot,        // the spot light's cutoff 180
    attenuation, // the point light's attenuation (1, 0, 0)
    extraLights, // only the directional light
    lighting,    // unlit, the current colour
    depthTest,   // depth test off
    smooth,      // flat shading
    backFaces,   // back faces culled
    count
};

struct GridOptions {
    long triangles = 200'000;
    Lights lights = Lights::three;
    int lightCount = 3;
    bool fog = false;
    bool textured = false;
    bool phong = false;
    bool outlined = false; // each sphere's triangle edges drawn again as black lines (GL_LINE mode)
    Feature off = Feature::none;
};

void switchOff(Feature feature) {
    switch (feature) {
    case Feature::specular:
        for (GLenum light : {GL_LIGHT0, GL_LIGHT1, GL_LIGHT2})
            setLight(light, GL_SPECULAR, 0, 0, 0, 1);
        break;
    case Feature::spot:
        glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 180.0f);
        break;
    case Feature::attenuation:
        glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.0f);
        glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.0f);
        break;
    case Feature::extraLights:
        glDisable(GL_LIGHT1);
        glDisable(GL_LIGHT2);
        break;
    case Feature::lighting:
        glDisable(GL_LIGHTING);
        glColor3f(0.6f, 0.5f, 0.4f);
        break;
    case Feature::depthTest:
        glDisable(GL_DEPTH_TEST);
        break;
    case Feature::smooth:
        glShadeModel(GL_FLAT);
        break;
    case Feature::backFaces:
        glEnable(GL_CULL_FACE);
        break;
    case Feature::none:
    case Feature::count:
        break;
    }
}

class SphereGrid : public Scene {
  public:
    explicit SphereGrid(GridOptions options) : options_(options) {}

    SceneFacts setUp(FrameSize) override {
        SceneFacts facts;
        sphere_ = makeSphere(0.45f, stacksForTriangles(options_.triangles / (kGridSide * kGridSide)));
        facts.triangles = sphere_.triangles() * kGridSide * kGridSide;
        facts.lights = options_.lightCount;
        usePerspective();
        if (options_.lights == Lights::three)
            useThreeLights();
        else
            useColouredLights(options_.lightCount);
        glShadeModel(GL_SMOOTH);
        if (options_.phong) facts.note = usePhong();
        if (options_.fog) useFog();
        if (options_.textured) useTexture();
        switchOff(options_.off);
        if (options_.outlined) {
            // The filled faces pushed back a little, so the outlines on them pass the depth test.
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1.0f, 1.0f);
            facts.note = "outlined: fill + GL_LINE per sphere";
        }
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, sphere_.positions.data());
        glNormalPointer(GL_FLOAT, 0, sphere_.normals.data());
        glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
        return facts;
    }

    void draw() override {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        for (int row = 0; row < kGridSide; ++row)
            for (int column = 0; column < kGridSide; ++column)
                drawSphere(row, column);
    }

  private:
    void drawSphere(int row, int column) {
        // A tilted grid, so depth (and fog) varies across the frame.
        const float x = float(column) - 7.5f, y = float(row) - 7.5f;
        glPushMatrix();
        glTranslatef(x, y * 0.87f, -17.0f - 0.5f * y);
        useShinyMaterial(0.35f + 0.04f * float(column), 0.3f + 0.04f * float(row), 0.6f);
        glDrawElements(GL_TRIANGLES, GLsizei(sphere_.indices.size()), GL_UNSIGNED_INT,
                       sphere_.indices.data());
        if (options_.outlined) drawOutline();
        glPopMatrix();
    }

    void drawOutline() {
        glDisable(GL_LIGHTING);
        glColor3f(0.0f, 0.0f, 0.0f);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glDrawElements(GL_TRIANGLES, GLsizei(sphere_.indices.size()), GL_UNSIGNED_INT,
                       sphere_.indices.data());
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glEnable(GL_LIGHTING);
    }

    // Mesa has no GL_WIN_phong_shading: there the call fails and the frame is drawn smooth, as reported.
    static std::string usePhong() {
        while (glGetError() != GL_NO_ERROR) {
        }
        glShadeModel(GL_PHONG_WIN);
        if (glGetError() == GL_NO_ERROR) return "GL_PHONG_WIN";
        glShadeModel(GL_SMOOTH);
        return "GL_PHONG_WIN unsupported: drew GL_SMOOTH";
    }

    // A 64x64 checkerboard of 8-texel squares (white and a bluish grey), filtered linearly and
    // modulating the lit colour; s and t from the object's x and y (two repeats across a sphere).
    static void useTexture() {
        constexpr int kSide = 64, kSquare = 8;
        const unsigned char grey[4] = {60, 100, 140, 255};
        std::vector<unsigned char> texels(kSide * kSide * 4);
        for (int y = 0; y < kSide; ++y)
            for (int x = 0; x < kSide; ++x)
                for (int c = 0; c < 4; ++c)
                    texels[(y * kSide + x) * 4 + c] = ((x / kSquare + y / kSquare) & 1) ? 255 : grey[c];
        GLuint texture = 0;
        glGenTextures(1, &texture);
        glBindTexture(GL_TEXTURE_2D, texture);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, kSide, kSide, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        const GLfloat planeS[4] = {2, 0, 0, 0}, planeT[4] = {0, 2, 0, 0};
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        glTexGenfv(GL_S, GL_OBJECT_PLANE, planeS);
        glTexGenfv(GL_T, GL_OBJECT_PLANE, planeT);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
        glEnable(GL_TEXTURE_2D);
    }

    static void useFog() {
        const GLfloat colour[4] = {0.5f, 0.55f, 0.6f, 1.0f};
        glEnable(GL_FOG);
        glFogi(GL_FOG_MODE, GL_EXP2);
        glFogf(GL_FOG_DENSITY, 0.06f);
        glFogfv(GL_FOG_COLOR, colour);
        glHint(GL_FOG_HINT, GL_NICEST);
    }

    GridOptions options_;
    IndexedMesh sphere_;
};

// Layers back to front, each passing the depth test: every layer writes every pixel.
class FillLayers : public Scene {
  public:
    SceneFacts setUp(FrameSize) override {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glShadeModel(GL_SMOOTH);
        useThreeLights();
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        return {2 * kLayers, 3, ""};
    }

    void draw() override {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        for (int layer = 0; layer < kLayers; ++layer) {
            const float z = 0.95f - 0.09f * float(layer); // eye z: -0.95 (far) first
            useShinyMaterial(0.3f + 0.03f * float(layer), 0.8f - 0.03f * float(layer), 0.5f);
            // Two explicit triangles: which diagonal splits a GL_QUAD is left open by the spec.
            glBegin(GL_TRIANGLES);
            corner(-1.0f, -1.0f, -z, 0.3f);
            corner(1.0f, -1.0f, -z, -0.3f);
            corner(1.0f, 1.0f, -z, 0.3f);
            corner(-1.0f, -1.0f, -z, 0.3f);
            corner(1.0f, 1.0f, -z, 0.3f);
            corner(-1.0f, 1.0f, -z, -0.3f);
            glEnd();
        }
    }

  private:
    static constexpr int kLayers = 20;
    static void corner(float x, float y, float z, float tilt) {
        const float length = std::sqrt(1.0f + 2.0f * tilt * tilt); // unit: GL_NORMALIZE stays off
        glNormal3f(tilt / length, -tilt / length, 1.0f / length);
        glVertex3f(x, y, z);
    }
};

} // namespace

Scene* makeLitSpheres(long triangles) {
    return new SphereGrid({.triangles = triangles});
}
Scene* makeColouredLights(long lights) {
    return new SphereGrid({.lights = Lights::coloured, .lightCount = int(lights)});
}
Scene* makeFog(long triangles) {
    return new SphereGrid({.triangles = triangles, .fog = true});
}
Scene* makeTextured(long triangles) {
    return new SphereGrid({.triangles = triangles, .textured = true});
}
Scene* makePhong(long triangles) {
    return new SphereGrid({.triangles = triangles, .phong = true});
}
Scene* makeOutlined(long triangles) {
    return new SphereGrid({.triangles = triangles, .outlined = true});
}
Scene* makeFeatureOff(long feature) {
    const long index = feature >= 0 && feature < long(Feature::count) ? feature : 0;
    return new SphereGrid({.off = Feature(index)});
}
Scene* makeFill(long) {
    return new FillLayers();
}

} // namespace bench
