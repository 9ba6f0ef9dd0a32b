// Renders the demo scenes headless through swgl's OSMesa API and writes them as PNG files: a few small
// scenes, the lighting explorer's scene in each shading model, with each light-model switch and with each
// material preset, and the gears.
// Usage: render_demos --out DIR

#include "materials.h"
#include "png_image.h"
#include "scene_common.h"
#include "scene_gears.h"
#include "scene_lighting.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace {

constexpr int kWidth = 512, kHeight = 384;

struct Demo {
    std::string name;
    std::function<void()> draw; // runs with a fresh context current; then the buffer is written
};

void beginScene(float r, float g, float b) {
    glClearColor(r, g, b, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    demos::setPerspective(45, double(kWidth) / kHeight, 1, 50);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
}

// A cube with a colour per corner, smooth shaded, seen in perspective.
void colourCube() {
    beginScene(0.08f, 0.08f, 0.12f);
    glTranslatef(0, 0, -6);
    glRotatef(30, 1, 0, 0);
    glRotatef(40, 0, 1, 0);
    static const float corners[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                        {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                    {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};
    glBegin(GL_QUADS);
    for (const auto& face : faces) {
        for (int corner : face) {
            const float* p = corners[corner];
            glColor3f((p[0] + 1) / 2, (p[1] + 1) / 2, (p[2] + 1) / 2);
            glVertex3fv(p);
        }
    }
    glEnd();
}

// A rippling height field as one triangle strip per row, coloured by height.
void wave() {
    beginScene(0.02f, 0.02f, 0.05f);
    glTranslatef(0, -0.6f, -7);
    glRotatef(35, 1, 0, 0);
    constexpr int kCells = 60;
    auto height = [](float x, float z) { return 0.35f * std::sin(2.2f * std::sqrt(x * x + z * z)); };
    for (int row = 0; row < kCells; ++row) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int column = 0; column <= kCells; ++column) {
            for (int k = 0; k < 2; ++k) {
                const float x = -4 + 8.0f * column / kCells, z = -4 + 8.0f * (row + k) / kCells;
                const float y = height(x, z);
                glColor3f(0.3f + y, 0.4f + 0.8f * y, 0.9f - y);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

// A UV sphere in wireframe over a flat-shaded one: polygon modes, culling, flat shading, display lists.
void sphereModes() {
    beginScene(0.1f, 0.1f, 0.1f);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    constexpr int kStacks = 16, kSlices = 24;
    for (int stack = 0; stack < kStacks; ++stack) {
        glBegin(GL_QUAD_STRIP);
        for (int slice = 0; slice <= kSlices; ++slice) {
            for (int k = 1; k >= 0; --k) {
                const float phi = float(M_PI) * (stack + k) / kStacks,
                            theta = 2 * float(M_PI) * slice / kSlices;
                const float x = std::sin(phi) * std::cos(theta), y = std::cos(phi),
                            z = std::sin(phi) * std::sin(theta);
                glColor3f(0.5f + 0.5f * x, 0.5f + 0.5f * y, 0.5f + 0.5f * z);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
    glEndList();
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_FLAT);
    glTranslatef(-1.3f, 0, -5);
    glCallList(list);
    glShadeModel(GL_SMOOTH);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glTranslatef(2.6f, 0, 0);
    glRotatef(20, 1, 0, 0);
    glCallList(list);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDeleteLists(list, 1);
}

void lightingScene(const demos::LightingOptions& options) {
    const demos::LightingScene scene;
    scene.draw(options, kWidth, kHeight);
}

// The explorer's scene in each shading model, then one variation per switch, then each preset.
void addLightingDemos(std::vector<Demo>& list) {
    using demos::LightingOptions, demos::Shading;
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        LightingOptions options;
        options.shading = shading;
        list.push_back(
            {std::string("lighting_") + demos::shadingName(shading), [=] { lightingScene(options); }});
    }
    struct Variation {
        const char* name;
        void (*change)(LightingOptions&);
    };
    const Variation variations[] = {
        {"all_lights", [](LightingOptions& o) { o.lightOn.fill(true); }},
        {"spotlight_only", [](LightingOptions& o) { o.lightOn = {true}; }},
        {"gouraud_spotlight_only",
         [](LightingOptions& o) {
             o.lightOn = {true};
             o.shading = Shading::Gouraud;
         }},
        {"local_viewer", [](LightingOptions& o) { o.localViewer = true; }},
        {"one_sided", [](LightingOptions& o) { o.twoSided = false; }},
        {"fog", [](LightingOptions& o) { o.fog = true; }},
        {"reflection_vector", [](LightingOptions& o) { o.halfVectorSpecular = false; }},
    };
    for (const Variation& variation : variations) {
        LightingOptions options;
        variation.change(options);
        list.push_back({std::string("lighting_") + variation.name, [=] { lightingScene(options); }});
    }
    const auto presets = demos::materialPresets();
    for (size_t index = 0; index < presets.size(); ++index) {
        LightingOptions options;
        options.materialIndex = int(index);
        list.push_back({std::string("material_") + presets[index].name, [=] { lightingScene(options); }});
    }
}

void addGearsDemos(std::vector<Demo>& list) {
    list.push_back({"gears", [] { demos::GearsScene().draw(0, kWidth, kHeight); }});
    list.push_back({"gears_turned", [] { demos::GearsScene().draw(7.5f, kWidth, kHeight, 40, -25); }});
}

std::vector<Demo> allDemos() {
    std::vector<Demo> list = {
        {"colour_cube", colourCube},
        {"wave", wave},
        {"sphere_modes", sphereModes},
    };
    addLightingDemos(list);
    addGearsDemos(list);
    return list;
}

} // namespace

int main(int argc, char** argv) {
    std::string outDir = ".";
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--out") == 0) outDir = argv[i + 1];
    std::vector<unsigned char> buffer(size_t(kWidth) * kHeight * 4);
    int failures = 0;
    for (const Demo& demo : allDemos()) {
        OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
        if (!context || !OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, kWidth, kHeight)) {
            std::fprintf(stderr, "%s: could not create an OSMesa context\n", demo.name.c_str());
            return 1;
        }
        demo.draw();
        glFinish();
        const std::string path = outDir + "/" + demo.name + ".png";
        if (!demos::writePngBottomUp(path, kWidth, kHeight, buffer)) {
            std::fprintf(stderr, "%s: could not write %s\n", demo.name.c_str(), path.c_str());
            ++failures;
        } else {
            std::printf("%s\n", path.c_str());
        }
        OSMesaDestroyContext(context);
    }
    return failures == 0 ? 0 : 1;
}
