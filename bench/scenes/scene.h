// The benchmark scenes: each sets its state once (setUp) and then draws one frame (draw) as often as the
// timer asks. Plain GL 1.x calls only, so the same binary measures Mesa's OSMesa and ours.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace bench {

struct FrameSize {
    int width = 1024;
    int height = 1024;
};

// What a scene reports about itself, for the driver's slopes and table.
struct SceneFacts {
    long triangles = 0; // submitted per frame
    int lights = 0;
    std::string note; // e.g. "GL_PHONG_WIN unsupported: drew GL_SMOOTH"
};

class Scene {
  public:
    virtual ~Scene() = default;
    // Called with a current context; builds meshes, display lists and state that do not change per frame.
    virtual SceneFacts setUp(FrameSize size) = 0;
    // One frame, clear included; the caller adds glFinish.
    virtual void draw() = 0;
};

struct SceneKind {
    std::string_view name;
    std::string_view parameterMeaning; // what --param sets
    long defaultParameter;
    // The parameter decides the frame size for resolution scenes; others draw at --size.
    bool parameterIsResolution;
    Scene* (*make)(long parameter);
};

const std::vector<SceneKind>& sceneKinds();
const SceneKind* findSceneKind(std::string_view name);

} // namespace bench
