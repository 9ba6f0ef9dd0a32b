// Reading back the GL colour buffer and writing it as a PNG file (OpenImageIO).
#pragma once

#include <string>
#include <vector>

namespace demos {

// Writes width x height RGBA8 pixels whose first row is the bottom one (GL's order) as a top-down PNG.
bool writePngBottomUp(const std::string& path, int width, int height, const std::vector<unsigned char>& rgba);

// glReadPixels of the current read buffer into a PNG file.
bool saveFramebufferPng(const std::string& path, int width, int height);

} // namespace demos
