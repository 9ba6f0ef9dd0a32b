#include "raster/texture.h"

namespace swgl::raster {

// Placeholder until the texturing stage lands: leaves the colour unchanged. RasterState never enables
// a TextureStage before then (validate() has no texture objects to bind).
void applyTexture(const TextureStage&, float, float, float*) {}

} // namespace swgl::raster
