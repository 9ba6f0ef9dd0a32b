#include "scene_helpers.h"
namespace conformance {
std::span<const Scene> coverageScenes() {
    return {};
}
} // namespace conformance
