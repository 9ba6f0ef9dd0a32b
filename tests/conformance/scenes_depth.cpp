#include "scene_helpers.h"
namespace conformance {
std::span<const Scene> depthScenes() {
    return {};
}
} // namespace conformance
