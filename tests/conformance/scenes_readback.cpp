#include "scene_helpers.h"
namespace conformance {
std::span<const Scene> readbackScenes() {
    return {};
}
} // namespace conformance
