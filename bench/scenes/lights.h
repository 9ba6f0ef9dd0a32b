// Light, material and camera set-up shared by the lit scenes.
#pragma once

#include <GL/gl.h>

namespace bench {

void setLight(GLenum light, GLenum name, float a, float b, float c, float d);
void setMaterial(GLenum name, float a, float b, float c, float d);

// The three lights of the lit-geometry issue: a directional, an attenuated point and a spot (in eye space,
// so call with the identity modelview).
void useThreeLights();

// `count` coloured point lights (1..8) around the view, in eye space.
void useColouredLights(int count);

// Specular white material of the given diffuse colour, shininess 32.
void useShinyMaterial(float red, float green, float blue);

// A perspective camera at the origin looking down -z; square frustum (the frames are square).
void usePerspective();

} // namespace bench
