// The classic OpenGL material presets (brass, chrome, plastics...).
#pragma once

#include <span>

namespace demos {

struct MaterialPreset {
    const char* name;
    float ambient[4];
    float diffuse[4];
    float specular[4];
    float shininess; // GL_SHININESS, 0..128
};

// The whole table, in a fixed order (headless renders name their files after it).
std::span<const MaterialPreset> materialPresets();

// Sets the preset on the given face(s) with glMaterial.
void applyMaterial(const MaterialPreset& preset, unsigned face);

} // namespace demos
