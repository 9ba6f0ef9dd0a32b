// Small drawing helpers shared by the scene groups. Plain GL 1.x calls only.
#pragma once

#include "scene.h"

#include <GL/gl.h>

#include <cstdint>

namespace conformance {

// Projection maps object x, y straight to window pixels (origin bottom left), z in [-1, 1] to depth.
void usePixelCoordinates(const Canvas& canvas);

// Clears colour (to the given colour), depth (to 1) and stencil (to 0).
void clearAll(float red, float green, float blue);

// A fixed palette of clearly distinct, fully saturated-ish colours; the index wraps.
void setPaletteColour(int index);
const float* paletteColour(int index); // RGB, three floats

// Draws one point of size 1 per pixel at pixel centres: how read-back values get encoded into the image.
// `rgba` holds width * height pixels, bottom row first, as glReadPixels returns them.
void drawPixelBlock(int left, int bottom, int width, int height, const std::uint8_t* rgba);

// A rectangle whose corner colours are an affine function of position (red, green, magenta, cyan), so
// the colour inside does not depend on which diagonal splits the quad (GL leaves that open).
void drawGradientRect(float left, float bottom, float right, float top);

// An axis-aligned rectangle as a GL_QUADS quad at depth z, in the current colour.
void drawRect(float left, float bottom, float right, float top, float z = 0.0f);

} // namespace conformance
