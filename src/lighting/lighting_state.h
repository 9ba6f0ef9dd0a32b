#pragma once
// The GL state of the lighting model (GL 1.5 section 2.14, tables 6.11-6.12): materials, lights, the
// light model and colour material. Plain data, set by src/api/lighting_api.cpp; prepareLighting()
// (lighting_model.h) turns it into what the per-vertex and per-pixel evaluation reads.

#include "math/vec.h"

#include <cstdint>

namespace swgl::lighting {

constexpr int kMaxLights = 8;

struct Material {
    Vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
    Vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
    Vec4 specular{0, 0, 0, 1};
    Vec4 emission{0, 0, 0, 1};
    float shininess = 0;
    float colorIndexes[3] = {0, 1, 1}; // ambient, diffuse, specular indices (colour-index mode only)
};

struct Light {
    Vec4 ambient{0, 0, 0, 1};
    Vec4 diffuse{0, 0, 0, 1};        // (1, 1, 1, 1) for light 0
    Vec4 specular{0, 0, 0, 1};       // (1, 1, 1, 1) for light 0
    Vec4 eyePosition{0, 0, 1, 0};    // transformed by the modelview current at glLight time
    Vec3 eyeSpotDirection{0, 0, -1}; // transformed by the modelview's upper 3x3 at glLight time
    float spotExponent = 0;
    float spotCutoff = 180;
    float constantAttenuation = 1, linearAttenuation = 0, quadraticAttenuation = 0;
};

enum class SpecularModel : uint8_t {
    HalfVector,      // GL's (n . h)^shininess, the default
    ReflectionVector // the classic Phong (r . v)^shininess, through GL_SWGL_reflection_specular
};

struct LightModel {
    Vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
    bool localViewer = false;
    bool twoSide = false;
    bool separateSpecular = false; // GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR
    SpecularModel specularModel = SpecularModel::HalfVector;
};

// Which material property follows the current colour (glColorMaterial), for which faces.
enum class ColorMaterialProperty : uint8_t { Ambient, Diffuse, Specular, Emission, AmbientAndDiffuse };

struct ColorMaterial {
    bool front = true, back = true; // GL_FRONT_AND_BACK by default
    ColorMaterialProperty property = ColorMaterialProperty::AmbientAndDiffuse;
};

// Replaces the tracked properties of `material` by `color` (GL 1.5 section 2.14.3).
inline void applyColorMaterial(ColorMaterialProperty property, const Vec4& color, Material& material) {
    switch (property) {
    case ColorMaterialProperty::Ambient:
        material.ambient = color;
        break;
    case ColorMaterialProperty::Diffuse:
        material.diffuse = color;
        break;
    case ColorMaterialProperty::Specular:
        material.specular = color;
        break;
    case ColorMaterialProperty::Emission:
        material.emission = color;
        break;
    case ColorMaterialProperty::AmbientAndDiffuse:
        material.ambient = color;
        material.diffuse = color;
        break;
    }
}

} // namespace swgl::lighting
