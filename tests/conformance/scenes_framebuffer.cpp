#include "scene_helpers.h"
namespace conformance {
std::span<const Scene> framebufferScenes() {
    return {};
}
} // namespace conformance
