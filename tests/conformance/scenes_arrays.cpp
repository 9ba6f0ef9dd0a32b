#include "scene_helpers.h"
namespace conformance {
std::span<const Scene> arrayScenes() {
    return {};
}
} // namespace conformance
