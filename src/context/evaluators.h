#pragma once
// Evaluators (GL 1.5 section 5.1): the maps glMap1 / glMap2 define, the state glPushAttrib's
// GL_EVAL_BIT saves, and the evaluation that turns glEvalCoord, glEvalPoint and glEvalMesh into
// vertices of the batch in progress.
//
// The maps themselves (order, domain, control points) belong to no attribute group (table 6.28: "-"),
// so they live in the Context (EvaluatorMaps); their enables, GL_AUTO_NORMAL and the grids are
// GL_EVAL_BIT state (EvalState, one of the AttribGroups).

#include <GL/gl.h>

#include <vector>

namespace swgl::context {

struct Context;

constexpr int kMaxEvalOrder = 30; // GL_MAX_EVAL_ORDER, as Mesa

// The nine kinds of map, in the order of their enums: GL_MAP1_COLOR_4 + index is the 1D target and
// GL_MAP2_COLOR_4 + index the 2D one.
enum EvalTarget : int {
    kEvalColor4,
    kEvalIndex,
    kEvalNormal,
    kEvalTexCoord1,
    kEvalTexCoord2,
    kEvalTexCoord3,
    kEvalTexCoord4,
    kEvalVertex3,
    kEvalVertex4,
    kEvalTargetCount,
};

// The target index of a GL_MAP1_* (dimensions 1) or GL_MAP2_* (dimensions 2) enum, or -1.
int evalTargetIndex(GLenum target, int dimensions);
// Values per control point: 4 for GL_MAP*_COLOR_4, 1 for GL_MAP*_INDEX, ...
int evalComponents(int targetIndex);

// glMapGrid, the map enables and GL_AUTO_NORMAL (table 6.28, GL_EVAL_BIT).
struct EvalState {
    bool map1Enabled[kEvalTargetCount] = {};
    bool map2Enabled[kEvalTargetCount] = {};
    bool autoNormal = false;
    int grid1Segments = 1;
    float grid1U1 = 0, grid1U2 = 1;
    int grid2USegments = 1, grid2VSegments = 1;
    float grid2U1 = 0, grid2U2 = 1, grid2V1 = 0, grid2V2 = 1;
};

// Control points are stored packed, components fastest: the 2D map's point (i, j) (i along u) starts
// at (i * vOrder + j) * components, the order glGetMap(GL_COEFF) returns them in.
struct EvalMap1 {
    int order = 1;
    float u1 = 0, u2 = 1;
    std::vector<float> points;
};

struct EvalMap2 {
    int uOrder = 1, vOrder = 1;
    float u1 = 0, u2 = 1, v1 = 0, v2 = 1;
    std::vector<float> points;
};

// Every map starts with order 1 over [0, 1] and one control point equal to the initial current value of
// what it generates (section 5.1): colour (1,1,1,1), index 1, normal (0,0,1), texture (0,0,0,1),
// vertex (0,0,0,1).
struct EvaluatorMaps {
    EvaluatorMaps();
    EvalMap1 map1[kEvalTargetCount];
    EvalMap2 map2[kEvalTargetCount];
};

// Copies `order` control points `stride` floats apart into packed form (T is float or double).
template <class T>
std::vector<float> packControlPoints1(const T* points, int components, int stride, int order) {
    std::vector<float> packed;
    packed.reserve(size_t(order) * components);
    for (int i = 0; i < order; ++i)
        for (int c = 0; c < components; ++c)
            packed.push_back(static_cast<float>(points[i * stride + c]));
    return packed;
}

template <class T>
std::vector<float> packControlPoints2(const T* points, int components, int uStride, int uOrder, int vStride,
                                      int vOrder) {
    std::vector<float> packed;
    packed.reserve(size_t(uOrder) * vOrder * components);
    for (int i = 0; i < uOrder; ++i)
        for (int j = 0; j < vOrder; ++j)
            for (int c = 0; c < components; ++c)
                packed.push_back(static_cast<float>(points[i * uStride + j * vStride + c]));
    return packed;
}

// glEvalCoord1 / glEvalCoord2 inside glBegin/glEnd: appends the evaluated vertex to ctx.batch; nothing
// when no vertex map of that dimension is enabled. Current values are left unchanged.
void evalCoord1(Context& ctx, float u);
void evalCoord2(Context& ctx, float u, float v);

// glEvalPoint1 / glEvalPoint2: glEvalCoord at grid point i (and j).
void evalPoint1(Context& ctx, int i);
void evalPoint2(Context& ctx, int i, int j);

// glEvalMesh1 (GL_POINT, GL_LINE) and glEvalMesh2 (GL_POINT, GL_LINE, GL_FILL) over grid points
// i1..i2 (and j1..j2); draws at once. `mode` has been checked.
void evalMesh1(Context& ctx, GLenum mode, int i1, int i2);
void evalMesh2(Context& ctx, GLenum mode, int i1, int i2, int j1, int j2);

} // namespace swgl::context
