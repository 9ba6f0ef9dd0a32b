#include "scene_helpers.h"
namespace conformance {
std::span<const Scene> clippingScenes() {
    return {};
}
} // namespace conformance
