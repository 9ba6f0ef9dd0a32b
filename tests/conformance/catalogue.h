// The full scene catalogue: every group's scenes in one ordered list, names unique.
#pragma once

#include "scene.h"

#include <string_view>
#include <vector>

namespace conformance {

const std::vector<Scene>& allScenes();
const Scene* findScene(std::string_view name);

} // namespace conformance
