#include "scene.h"

namespace bench {

Scene* makeLitSpheres(long triangles);
Scene* makeColouredLights(long lights);
Scene* makeFog(long triangles);
Scene* makePhong(long triangles);
Scene* makeTextured(long triangles);
Scene* makeFill(long resolution);
Scene* makeFeatureOff(long feature);
Scene* makeOutlined(long triangles);
Scene* makeGears(long);
Scene* makeTiny(long count);
Scene* makeImmediate(long count);
Scene* makeElements(long triangles);
Scene* makeBeginEndPoints(long count);
Scene* makeBeginEndLineStrip(long count);
Scene* makeEvalMeshCurve(long segments);
Scene* makeBeginEndSpheres(long triangles);

const std::vector<SceneKind>& sceneKinds() {
    static const std::vector<SceneKind> kinds = {
        {"lit_spheres", "triangles", 200'000, false, makeLitSpheres},
        {"fill", "width = height", 1024, true, makeFill},
        {"lights", "coloured point lights (1..8)", 8, false, makeColouredLights},
        {"fog", "triangles", 200'000, false, makeFog},
        {"phong", "triangles", 200'000, false, makePhong},
        {"textured", "triangles", 200'000, false, makeTextured},
        {"feature_off", "feature switched off (0 none .. 8, bench/README.md)", 0, false, makeFeatureOff},
        {"outlined", "triangles", 50'000, false, makeOutlined},
        {"gears", "unused", 0, false, makeGears},
        {"tiny", "triangles", 200'000, false, makeTiny},
        {"immediate", "triangles", 100'000, false, makeImmediate},
        {"elements", "triangles", 1'000'000, false, makeElements},
        {"begin_points", "points in one glBegin/glEnd", 1'000'000, false, makeBeginEndPoints},
        {"begin_line_strip", "vertices in one glBegin/glEnd", 1'000'000, false, makeBeginEndLineStrip},
        {"eval_mesh1", "segments of one glEvalMesh1", 2'000'000, false, makeEvalMeshCurve},
        {"begin_spheres", "triangles", 200'000, false, makeBeginEndSpheres},
    };
    return kinds;
}

const SceneKind* findSceneKind(std::string_view name) {
    for (const auto& kind : sceneKinds())
        if (kind.name == name) return &kind;
    return nullptr;
}

} // namespace bench
