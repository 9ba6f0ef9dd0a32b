#include "scene_helpers.h"
namespace conformance {
std::span<const Scene> robustnessScenes() {
    return {};
}
} // namespace conformance
