#include "scene_helpers.h"
namespace conformance {
std::span<const Scene> polygonScenes() {
    return {};
}
} // namespace conformance
