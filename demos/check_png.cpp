// Checks that PNG files exist, can be read, and are not blank (not one single colour).
// Usage: check_png [--min-colours N] FILE...   Exit status 0 when every file passes.

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <vector>

namespace {

// The number of distinct RGB colours, counting no further than `enough`.
size_t distinctColours(const std::vector<unsigned char>& pixels, int channels, size_t enough) {
    std::set<unsigned> colours;
    for (size_t i = 0; i + channels <= pixels.size() && colours.size() < enough; i += channels) {
        const unsigned green = channels > 1 ? pixels[i + 1] : pixels[i],
                       blue = channels > 2 ? pixels[i + 2] : pixels[i];
        colours.insert(pixels[i] << 16 | green << 8 | blue);
    }
    return colours.size();
}

bool checkFile(const std::string& path, size_t minColours) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        std::fprintf(stderr, "%s: cannot open (%s)\n", path.c_str(), OIIO::geterror().c_str());
        return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<unsigned char> pixels(size_t(spec.width) * spec.height * spec.nchannels);
    const bool read = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data());
    in->close();
    if (!read || pixels.empty()) {
        std::fprintf(stderr, "%s: cannot read its pixels\n", path.c_str());
        return false;
    }
    const size_t colours = distinctColours(pixels, spec.nchannels, minColours);
    if (colours < minColours) {
        std::fprintf(stderr, "%s: blank (%zu colour(s), want at least %zu)\n", path.c_str(), colours,
                     minColours);
        return false;
    }
    std::printf("%s: %dx%d, ok\n", path.c_str(), spec.width, spec.height);
    return true;
}

} // namespace

int main(int argc, char** argv) {
    size_t minColours = 16; // a lit scene has hundreds; a cleared buffer has one
    std::vector<std::string> paths;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--min-colours") == 0 && i + 1 < argc)
            minColours = std::strtoul(argv[++i], nullptr, 10);
        else
            paths.emplace_back(argv[i]);
    }
    if (paths.empty()) {
        std::fprintf(stderr, "usage: %s [--min-colours N] FILE...\n", argv[0]);
        return 2;
    }
    int failures = 0;
    for (const std::string& path : paths)
        failures += checkFile(path, minColours) ? 0 : 1;
    return failures == 0 ? 0 : 1;
}
