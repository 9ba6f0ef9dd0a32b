#include "materials.h"

#include <GL/gl.h>

namespace demos {

namespace {

// Published material parameters: the table "Material properties" in McReynolds & Blythe, "Advanced
// Graphics Programming Using OpenGL" (SIGGRAPH course notes, 1997; Morgan Kaufmann, 2005), widely
// reproduced (e.g. by F. Devernay). Shininess there is a fraction of 128; these are already scaled.
constexpr MaterialPreset kPresets[] = {
    {"brass",
     {0.329412f, 0.223529f, 0.027451f, 1},
     {0.780392f, 0.568627f, 0.113725f, 1},
     {0.992157f, 0.941176f, 0.807843f, 1},
     27.8974f},
    {"bronze",
     {0.2125f, 0.1275f, 0.054f, 1},
     {0.714f, 0.4284f, 0.18144f, 1},
     {0.393548f, 0.271906f, 0.166721f, 1},
     25.6f},
    {"chrome", {0.25f, 0.25f, 0.25f, 1}, {0.4f, 0.4f, 0.4f, 1}, {0.774597f, 0.774597f, 0.774597f, 1}, 76.8f},
    {"copper",
     {0.19125f, 0.0735f, 0.0225f, 1},
     {0.7038f, 0.27048f, 0.0828f, 1},
     {0.256777f, 0.137622f, 0.086014f, 1},
     12.8f},
    {"gold",
     {0.24725f, 0.1995f, 0.0745f, 1},
     {0.75164f, 0.60648f, 0.22648f, 1},
     {0.628281f, 0.555802f, 0.366065f, 1},
     51.2f},
    {"silver",
     {0.19225f, 0.19225f, 0.19225f, 1},
     {0.50754f, 0.50754f, 0.50754f, 1},
     {0.508273f, 0.508273f, 0.508273f, 1},
     51.2f},
    {"pewter",
     {0.105882f, 0.058824f, 0.113725f, 1},
     {0.427451f, 0.470588f, 0.541176f, 1},
     {0.333333f, 0.333333f, 0.521569f, 1},
     9.84615f},
    {"emerald",
     {0.0215f, 0.1745f, 0.0215f, 1},
     {0.07568f, 0.61424f, 0.07568f, 1},
     {0.633f, 0.727811f, 0.633f, 1},
     76.8f},
    {"jade",
     {0.135f, 0.2225f, 0.1575f, 1},
     {0.54f, 0.89f, 0.63f, 1},
     {0.316228f, 0.316228f, 0.316228f, 1},
     12.8f},
    {"ruby",
     {0.1745f, 0.01175f, 0.01175f, 1},
     {0.61424f, 0.04136f, 0.04136f, 1},
     {0.727811f, 0.626959f, 0.626959f, 1},
     76.8f},
    {"pearl",
     {0.25f, 0.20725f, 0.20725f, 1},
     {1.0f, 0.829f, 0.829f, 1},
     {0.296648f, 0.296648f, 0.296648f, 1},
     11.264f},
    {"black_plastic", {0, 0, 0, 1}, {0.01f, 0.01f, 0.01f, 1}, {0.5f, 0.5f, 0.5f, 1}, 32},
    {"red_plastic", {0, 0, 0, 1}, {0.5f, 0, 0, 1}, {0.7f, 0.6f, 0.6f, 1}, 32},
    {"cyan_plastic",
     {0, 0.1f, 0.06f, 1},
     {0, 0.50980392f, 0.50980392f, 1},
     {0.50196078f, 0.50196078f, 0.50196078f, 1},
     32},
    {"white_plastic", {0, 0, 0, 1}, {0.55f, 0.55f, 0.55f, 1}, {0.7f, 0.7f, 0.7f, 1}, 32},
    {"black_rubber", {0.02f, 0.02f, 0.02f, 1}, {0.01f, 0.01f, 0.01f, 1}, {0.4f, 0.4f, 0.4f, 1}, 10},
};

} // namespace

std::span<const MaterialPreset> materialPresets() {
    return kPresets;
}

void applyMaterial(const MaterialPreset& preset, unsigned face) {
    glMaterialfv(face, GL_AMBIENT, preset.ambient);
    glMaterialfv(face, GL_DIFFUSE, preset.diffuse);
    glMaterialfv(face, GL_SPECULAR, preset.specular);
    glMaterialf(face, GL_SHININESS, preset.shininess);
}

} // namespace demos
