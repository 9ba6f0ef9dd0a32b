#include "image.h"

#include <OpenImageIO/imageio.h>

#include <cstring>

namespace conformance {

Image imageFromBottomUp(const std::uint8_t* rgba, int width, int height) {
    Image image{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
    const std::size_t rowBytes = std::size_t(width) * 4;
    for (int y = 0; y < height; ++y)
        std::memcpy(image.pixel(0, y), rgba + rowBytes * (height - 1 - y), rowBytes);
    return image;
}

std::string writePng(const std::string& path, const Image& image) {
    auto output = OIIO::ImageOutput::create(path);
    if (!output) return "cannot create a PNG writer for " + path + ": " + OIIO::geterror();
    OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
    if (!output->open(path, spec)) return "cannot open " + path + ": " + output->geterror();
    if (!output->write_image(OIIO::TypeDesc::UINT8, image.rgba.data()))
        return "cannot write " + path + ": " + output->geterror();
    if (!output->close()) return "cannot close " + path + ": " + output->geterror();
    return {};
}

std::optional<Image> readPng(const std::string& path, std::string* error) {
    auto input = OIIO::ImageInput::open(path);
    if (!input) {
        if (error) *error = "cannot open " + path + ": " + OIIO::geterror();
        return std::nullopt;
    }
    const OIIO::ImageSpec& spec = input->spec();
    Image image{spec.width, spec.height,
                std::vector<std::uint8_t>(std::size_t(spec.width) * spec.height * 4)};
    std::vector<std::uint8_t> raw(std::size_t(spec.width) * spec.height * spec.nchannels);
    if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data())) {
        if (error) *error = "cannot read " + path + ": " + input->geterror();
        return std::nullopt;
    }
    const int channels = spec.nchannels;
    const bool hasColour = channels >= 3;
    const int alphaChannel = channels == 4 ? 3 : channels == 2 ? 1 : -1;
    for (std::size_t i = 0; i < std::size_t(spec.width) * spec.height; ++i) {
        const std::uint8_t* source = &raw[i * channels];
        std::uint8_t* target = &image.rgba[i * 4];
        for (int c = 0; c < 3; ++c)
            target[c] = source[hasColour ? c : 0]; // grey fills R, G and B
        target[3] = alphaChannel < 0 ? 255 : source[alphaChannel];
    }
    return image;
}

} // namespace conformance
