// The evaluator maps: which enums name them, how many values a control point has, and the initial maps
// (GL 1.5 section 5.1). Evaluation itself is in evaluate.cpp.
#include "context/evaluators.h"

namespace swgl::context {

namespace {

constexpr int kComponents[kEvalTargetCount] = {4, 1, 3, 1, 2, 3, 4, 3, 4};

// The initial current value of what each map generates (table 6.5), its one initial control point.
constexpr float kInitialPoints[kEvalTargetCount][4] = {
    {1, 1, 1, 1}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 0}, {0, 0, 0, 0},
    {0, 0, 0, 0}, {0, 0, 0, 1}, {0, 0, 0, 0}, {0, 0, 0, 1},
};

std::vector<float> initialPoint(int targetIndex) {
    const float* point = kInitialPoints[targetIndex];
    return std::vector<float>(point, point + kComponents[targetIndex]);
}

} // namespace

int evalTargetIndex(GLenum target, int dimensions) {
    const GLenum first = dimensions == 1 ? GL_MAP1_COLOR_4 : GL_MAP2_COLOR_4;
    if (target < first || target >= first + kEvalTargetCount) return -1;
    return int(target - first);
}

int evalComponents(int targetIndex) {
    return kComponents[targetIndex];
}

EvaluatorMaps::EvaluatorMaps() {
    for (int target = 0; target < kEvalTargetCount; ++target) {
        map1[target].points = initialPoint(target);
        map2[target].points = initialPoint(target);
    }
}

} // namespace swgl::context
