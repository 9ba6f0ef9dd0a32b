// One conformance scene: a named function that draws with plain GL 1.x calls into a freshly created
// OSMesa context. The runner owns the context and the image; a scene owns only GL state it sets.
#pragma once

#include <span>
#include <string_view>

namespace conformance {

// Size of every scene's framebuffer. Not square, so a swapped width/height shows up at once.
struct Canvas {
    int width = 160;
    int height = 120;
};

struct Scene {
    std::string_view name; // file stem of the image and suffix of the CTest test name
    void (*draw)(const Canvas& canvas);
    // OSMesaCreateContextExt's accumBits for the scene's context: 0 (no accumulation buffer) but for
    // the scenes that use one, so every other scene keeps the context it was measured with.
    int accumBits = 0;
};

// One list per feature group, each defined in its own scenes_<group>.cpp file.
std::span<const Scene> primitiveScenes();
std::span<const Scene> clippingScenes();
std::span<const Scene> depthScenes();
std::span<const Scene> polygonScenes();
std::span<const Scene> coverageScenes();
std::span<const Scene> framebufferScenes();
std::span<const Scene> transformScenes();
std::span<const Scene> arrayScenes();
std::span<const Scene> readbackScenes();
std::span<const Scene> robustnessScenes();
std::span<const Scene> textureScenes();
std::span<const Scene> lightingScenes();
std::span<const Scene> lightingSpotScenes();
std::span<const Scene> materialScenes();
std::span<const Scene> fogScenes();
std::span<const Scene> pixelScenes();
std::span<const Scene> offsetScenes(); // polygon offset, line stipple, push/pop attrib
std::span<const Scene> evaluatorScenes();
std::span<const Scene> secondaryScenes();      // GL 1.4 secondary colour and fog coordinate
std::span<const Scene> blendScenes();          // GL 1.4 blend equations, constant colour, separate functions
std::span<const Scene> pointParameterScenes(); // GL 1.4 glPointParameter
std::span<const Scene> accumScenes();          // the accumulation buffer (glAccum, glClearAccum)

} // namespace conformance
