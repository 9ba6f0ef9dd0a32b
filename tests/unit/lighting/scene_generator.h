#pragma once
// Random lighting scenes for the lighting unit tests: random lights, materials and light-model switches
// from a fixed seed.

#include "lighting_test_support.h"

#include <random>

namespace swgl::lighting_test {

class SceneGenerator {
  public:
    explicit SceneGenerator(uint32_t seed) : random_(seed) {}

    float uniform(float low, float high) { return std::uniform_real_distribution<float>(low, high)(random_); }
    bool coin() { return std::bernoulli_distribution(0.5)(random_); }
    Vec4 color() { return {uniform(0, 1), uniform(0, 1), uniform(0, 1), uniform(0, 1)}; }
    Vec3 point(float range) {
        return {uniform(-range, range), uniform(-range, range), uniform(-range, range)};
    }
    Vec3 unitVector() {
        std::normal_distribution<float> gaussian;
        return normalize(Vec3{gaussian(random_), gaussian(random_), gaussian(random_)});
    }
    // An exponent: often the bounds 0 and 128, else anywhere between.
    float exponent() {
        const int pick = std::uniform_int_distribution<int>(0, 5)(random_);
        return pick == 0 ? 0.0f : pick == 1 ? 128.0f : uniform(0, 128);
    }

    lighting::Light light() {
        lighting::Light light;
        light.ambient = color();
        light.diffuse = color();
        light.specular = color();
        const Vec3 position = point(10);
        const float w = coin() ? 0.0f : uniform(0.25f, 4);
        light.eyePosition = {position.x, position.y, position.z, w};
        light.eyeSpotDirection = unitVector() * uniform(0.5f, 2); // GL does not require a unit direction
        light.spotCutoff = coin() ? 180.0f : uniform(0, 90);
        light.spotExponent = exponent();
        if (coin()) {
            light.constantAttenuation = uniform(0, 2);
            light.linearAttenuation = uniform(0, 1);
            light.quadraticAttenuation = uniform(0, 0.5f);
        }
        return light;
    }

    lighting::Material material() {
        lighting::Material material;
        material.ambient = color();
        material.diffuse = color();
        material.specular = color();
        material.emission = color() * 0.25f;
        material.shininess = exponent();
        return material;
    }

    LightingScene scene() {
        LightingScene scene;
        const int lightCount = std::uniform_int_distribution<int>(1, lighting::kMaxLights)(random_);
        for (int i = 0; i < lightCount; ++i) {
            const int slot = std::uniform_int_distribution<int>(0, lighting::kMaxLights - 1)(random_);
            scene.lights[slot] = light();
            scene.lightEnabled[slot] = true;
        }
        scene.model.ambient = color();
        scene.model.localViewer = coin();
        scene.model.twoSide = coin();
        scene.model.separateSpecular = coin();
        scene.model.specularModel =
            coin() ? lighting::SpecularModel::HalfVector : lighting::SpecularModel::ReflectionVector;
        scene.material[0] = material();
        scene.material[1] = material();
        scene.colorMaterial = coin();
        scene.colorMaterialMode.front = coin();
        scene.colorMaterialMode.back = coin();
        scene.colorMaterialMode.property =
            static_cast<lighting::ColorMaterialProperty>(std::uniform_int_distribution<int>(0, 4)(random_));
        return scene;
    }

  private:
    std::mt19937 random_;
};

} // namespace swgl::lighting_test
