// Evaluators (GL 1.5 section 5.1): glMap1/glMap2, glMapGrid, glEvalCoord, glEvalPoint, glEvalMesh and
// glGetMap (section 6.1.3). Control points are copied when the command is issued, so a display list
// keeps those given at compile time. Errors follow Mesa's order of checks.

#include "context/evaluators.h"
#include "context/submit.h"

#include <GL/gl.h>

#include <cmath>
#include <type_traits>
#include <vector>

using namespace swgl;
using namespace swgl::context;

namespace {

// A map as the arguments describe it, checked; `error` is GL_NO_ERROR when it may be stored.
struct MapArguments {
    GLenum error = GL_NO_ERROR;
    int targetIndex = -1;
    int components = 0;
};

// Checks one dimension's domain, order and stride; the target must already be known.
GLenum checkAxis(float from, float to, int order) {
    if (from == to) return GL_INVALID_VALUE;
    if (order < 1 || order > kMaxEvalOrder) return GL_INVALID_VALUE;
    return GL_NO_ERROR;
}

MapArguments checkMap(GLenum target, int dimensions, const void* points) {
    MapArguments checked;
    if (!points) checked.error = GL_INVALID_VALUE;
    checked.targetIndex = evalTargetIndex(target, dimensions);
    if (checked.targetIndex < 0) {
        if (!checked.error) checked.error = GL_INVALID_ENUM;
        return checked;
    }
    checked.components = evalComponents(checked.targetIndex);
    return checked;
}

template <class T> void map1(GLenum target, float u1, float u2, GLint stride, GLint order, const T* points) {
    MapArguments checked;
    checked.error = checkAxis(u1, u2, order);
    if (!checked.error) checked = checkMap(target, 1, points);
    if (!checked.error && stride < checked.components) checked.error = GL_INVALID_VALUE;
    std::vector<float> packed;
    if (!checked.error) packed = packControlPoints1(points, checked.components, stride, order);
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (checked.error) return setError(ctx, checked.error);
        std::vector<float> points = packed; // copied before the map changes (out_of_memory.h)
        EvalMap1& map = ctx.evalMaps.map1[checked.targetIndex];
        map.order = order;
        map.u1 = u1, map.u2 = u2;
        map.points = std::move(points);
    });
}

template <class T>
void map2(GLenum target, float u1, float u2, GLint uStride, GLint uOrder, float v1, float v2, GLint vStride,
          GLint vOrder, const T* points) {
    MapArguments checked;
    checked.error = checkAxis(u1, u2, uOrder);
    if (!checked.error) checked.error = checkAxis(v1, v2, vOrder);
    if (!checked.error) checked = checkMap(target, 2, points);
    if (!checked.error && (uStride < checked.components || vStride < checked.components))
        checked.error = GL_INVALID_VALUE;
    std::vector<float> packed;
    if (!checked.error)
        packed = packControlPoints2(points, checked.components, uStride, uOrder, vStride, vOrder);
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (checked.error) return setError(ctx, checked.error);
        std::vector<float> points = packed;
        EvalMap2& map = ctx.evalMaps.map2[checked.targetIndex];
        map.uOrder = uOrder, map.vOrder = vOrder;
        map.u1 = u1, map.u2 = u2, map.v1 = v1, map.v2 = v2;
        map.points = std::move(points);
    });
}

// glGetMap's values for `target` and `query`, or an error.
GLenum readMap(const Context& ctx, GLenum target, GLenum query, std::vector<double>& values) {
    const int dimensions = evalTargetIndex(target, 1) >= 0 ? 1 : 2;
    const int targetIndex = evalTargetIndex(target, dimensions);
    if (targetIndex < 0) return GL_INVALID_ENUM;
    const EvalMap1& curve = ctx.evalMaps.map1[targetIndex];
    const EvalMap2& surface = ctx.evalMaps.map2[targetIndex];
    const bool isCurve = dimensions == 1;
    switch (query) {
    case GL_COEFF: {
        const std::vector<float>& points = isCurve ? curve.points : surface.points;
        values.assign(points.begin(), points.end());
        return GL_NO_ERROR;
    }
    case GL_ORDER:
        values = isCurve ? std::vector<double>{double(curve.order)}
                         : std::vector<double>{double(surface.uOrder), double(surface.vOrder)};
        return GL_NO_ERROR;
    case GL_DOMAIN:
        values = isCurve ? std::vector<double>{curve.u1, curve.u2}
                         : std::vector<double>{surface.u1, surface.u2, surface.v1, surface.v2};
        return GL_NO_ERROR;
    default:
        return GL_INVALID_ENUM;
    }
}

// glGetMap is a query: never compiled. Integers are rounded to nearest, as Mesa does.
template <class T> void getMap(GLenum target, GLenum query, T* out) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        std::vector<double> values;
        if (GLenum error = readMap(ctx, target, query, values)) return setError(ctx, error);
        if (!out) return;
        for (size_t i = 0; i < values.size(); ++i) {
            if constexpr (std::is_integral_v<T>)
                out[i] = static_cast<T>(std::lround(values[i]));
            else
                out[i] = static_cast<T>(values[i]);
        }
    });
}

void mapGrid1(GLint segments, float u1, float u2) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (segments < 1) return setError(ctx, GL_INVALID_VALUE);
        ctx.eval.grid1Segments = segments;
        ctx.eval.grid1U1 = u1, ctx.eval.grid1U2 = u2;
    });
}

void mapGrid2(GLint uSegments, float u1, float u2, GLint vSegments, float v1, float v2) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (uSegments < 1 || vSegments < 1) return setError(ctx, GL_INVALID_VALUE);
        EvalState& eval = ctx.eval;
        eval.grid2USegments = uSegments, eval.grid2VSegments = vSegments;
        eval.grid2U1 = u1, eval.grid2U2 = u2, eval.grid2V1 = v1, eval.grid2V2 = v2;
    });
}

// Like glVertex, an evaluated vertex outside glBegin/glEnd has no effect and raises no error.
void evalCoordinate1(float u) {
    submit([=](Context& ctx) {
        if (ctx.insideBeginEnd) evalCoord1(ctx, u);
    });
}

void evalCoordinate2(float u, float v) {
    submit([=](Context& ctx) {
        if (ctx.insideBeginEnd) evalCoord2(ctx, u, v);
    });
}

} // namespace

extern "C" {

void glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) {
    atCallTime([&] { map1(target, u1, u2, stride, order, points); });
}
void glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble* points) {
    atCallTime([&] { map1(target, float(u1), float(u2), stride, order, points); });
}
void glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2,
             GLint vstride, GLint vorder, const GLfloat* points) {
    atCallTime([&] { map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points); });
}
void glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1, GLdouble v2,
             GLint vstride, GLint vorder, const GLdouble* points) {
    atCallTime([&] {
        map2(target, float(u1), float(u2), ustride, uorder, float(v1), float(v2), vstride, vorder, points);
    });
}

void glGetMapfv(GLenum target, GLenum query, GLfloat* v) {
    getMap(target, query, v);
}
void glGetMapdv(GLenum target, GLenum query, GLdouble* v) {
    getMap(target, query, v);
}
void glGetMapiv(GLenum target, GLenum query, GLint* v) {
    getMap(target, query, v);
}

void glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) {
    mapGrid1(un, u1, u2);
}
void glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) {
    mapGrid1(un, float(u1), float(u2));
}
void glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
    mapGrid2(un, u1, u2, vn, v1, v2);
}
void glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) {
    mapGrid2(un, float(u1), float(u2), vn, float(v1), float(v2));
}

void glEvalCoord1f(GLfloat u) {
    evalCoordinate1(u);
}
void glEvalCoord1d(GLdouble u) {
    evalCoordinate1(float(u));
}
void glEvalCoord1fv(const GLfloat* u) {
    if (u) evalCoordinate1(u[0]);
}
void glEvalCoord1dv(const GLdouble* u) {
    if (u) evalCoordinate1(float(u[0]));
}
void glEvalCoord2f(GLfloat u, GLfloat v) {
    evalCoordinate2(u, v);
}
void glEvalCoord2d(GLdouble u, GLdouble v) {
    evalCoordinate2(float(u), float(v));
}
void glEvalCoord2fv(const GLfloat* uv) {
    if (uv) evalCoordinate2(uv[0], uv[1]);
}
void glEvalCoord2dv(const GLdouble* uv) {
    if (uv) evalCoordinate2(float(uv[0]), float(uv[1]));
}

void glEvalPoint1(GLint i) {
    submit([=](Context& ctx) {
        if (ctx.insideBeginEnd) evalPoint1(ctx, i);
    });
}
void glEvalPoint2(GLint i, GLint j) {
    submit([=](Context& ctx) {
        if (ctx.insideBeginEnd) evalPoint2(ctx, i, j);
    });
}

void glEvalMesh1(GLenum mode, GLint i1, GLint i2) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (mode != GL_POINT && mode != GL_LINE) return setError(ctx, GL_INVALID_ENUM);
        evalMesh1(ctx, mode, i1, i2);
    });
}
void glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return setError(ctx, GL_INVALID_ENUM);
        evalMesh2(ctx, mode, i1, i2, j1, j2);
    });
}

} // extern "C"
