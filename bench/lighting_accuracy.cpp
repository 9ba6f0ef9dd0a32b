// Lighting accuracy: the same lit sphere rendered flat | Gouraud | Phong (GL_PHONG_WIN) through libswgl,
// side by side in one PNG, each with its per-channel error against the true sphere lit per pixel in
// double (tests/reference/lit_sphere.h). Writes lighting_accuracy.png and lighting_accuracy.html (a
// snippet for the main job's report) into --out.
//
//   lighting_accuracy --out DIR

#include "reference/lit_sphere.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace {

using namespace swgl::reference;

struct Mode {
    ShadeMode mode;
    const char* name;
};
constexpr Mode kModes[] = {
    {ShadeMode::Flat, "flat"}, {ShadeMode::Gouraud, "Gouraud"}, {ShadeMode::Phong, "Phong"}};

// Copies a bottom-up RGBA image into column `slot` of a top-down RGB strip.
void place(const std::vector<uint8_t>& rgba, int width, int height, int slot, int slots,
           std::vector<uint8_t>& strip) {
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c)
                strip[(size_t(height - 1 - y) * width * slots + slot * width + x) * 3 + c] =
                    rgba[(size_t(y) * width + x) * 4 + c];
}

bool writePng(const std::string& path, const std::vector<uint8_t>& rgb, int width, int height) {
    auto output = OIIO::ImageOutput::create(path);
    if (!output) return false;
    const OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
    return output->open(path, spec) && output->write_image(OIIO::TypeDesc::UINT8, rgb.data()) &&
           output->close();
}

} // namespace

int main(int argc, char** argv) {
    std::string outDir = ".";
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--out") == 0) outDir = argv[i + 1];
    const SphereScene scene = defaultSphereScene();
    const ReferenceImage reference = referenceSphere(scene);
    const int slots = 3;
    std::vector<uint8_t> strip(size_t(scene.width) * slots * scene.height * 3);
    std::string rows;
    for (int slot = 0; slot < slots; ++slot) {
        const std::vector<uint8_t> image = renderSphere(scene, kModes[slot].mode);
        if (image.empty()) return 1;
        place(image, scene.width, scene.height, slot, slots, strip);
        const ImageError all = imageError(image, reference, false),
                         interior = imageError(image, reference, true);
        char row[256];
        std::snprintf(row, sizeof row,
                      "<tr><td>%s</td><td>%.2f</td><td>%.3f</td><td>%.2f</td><td>%.3f</td></tr>\n",
                      kModes[slot].name, interior.maxError, interior.meanError, all.maxError, all.meanError);
        rows += row;
        std::printf("%-8s interior max %6.2f mean %6.3f | all max %6.2f mean %6.3f (8-bit steps)\n",
                    kModes[slot].name, interior.maxError, interior.meanError, all.maxError, all.meanError);
    }
    if (!writePng(outDir + "/lighting_accuracy.png", strip, scene.width * slots, scene.height)) return 1;
    std::ofstream html(outDir + "/lighting_accuracy.html");
    html
        << "<h2>Lighting accuracy: flat | Gouraud | Phong (GL_PHONG_WIN)</h2>\n"
        << "<p>A " << scene.slices << " x " << scene.stacks
        << " sphere through swgl against the true sphere lit per pixel in double. Error per channel in 8-bit "
           "steps; interior: surface within 60 degrees of facing the viewer.</p>\n"
        << "<img src=\"lighting_accuracy.png\">\n<table>\n"
        << "<tr><th>mode</th><th>interior max</th><th>interior mean</th><th>all max</th><th>all "
           "mean</th></tr>\n"
        << rows << "</table>\n";
    return html ? 0 : 1;
}
