#include "scene_helpers.h"
namespace conformance {
std::span<const Scene> transformScenes() {
    return {};
}
} // namespace conformance
