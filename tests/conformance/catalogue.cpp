#include "catalogue.h"

#include <algorithm>

namespace conformance {

namespace {

std::vector<Scene> gatherScenes() {
    // A new feature group is registered by adding its list here (and its file to CMakeLists.txt).
    const std::span<const Scene> groups[] = {
        primitiveScenes(),      clippingScenes(),    depthScenes(),     polygonScenes(),
        coverageScenes(),       framebufferScenes(), transformScenes(), arrayScenes(),
        readbackScenes(),       robustnessScenes(),  lightingScenes(),  lightingSpotScenes(),
        materialScenes(),       fogScenes(),         textureScenes(),   pixelScenes(),
        offsetScenes(),         evaluatorScenes(),   secondaryScenes(), accumScenes(),
        pointParameterScenes(), blendScenes(),
    };
    std::vector<Scene> scenes;
    for (const auto& group : groups)
        scenes.insert(scenes.end(), group.begin(), group.end());
    return scenes;
}

} // namespace

const std::vector<Scene>& allScenes() {
    static const std::vector<Scene> scenes = gatherScenes();
    return scenes;
}

const Scene* findScene(std::string_view name) {
    const auto& scenes = allScenes();
    auto found = std::find_if(scenes.begin(), scenes.end(), [&](const Scene& s) { return s.name == name; });
    return found == scenes.end() ? nullptr : &*found;
}

} // namespace conformance
