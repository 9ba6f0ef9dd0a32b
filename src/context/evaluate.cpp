// Evaluation of the maps (GL 1.5 section 5.1): Bernstein polynomials summed over the control points,
// in float, term by term. glEvalCoord becomes one batch vertex; glEvalMesh becomes primitives drawn at
// once, in the primitive types and order Mesa draws them (GL_FILL as one triangle strip per grid row).
#include "context/context.h"
#include "context/evaluators.h"

namespace swgl::context {

namespace {

// B_i^n(t) = C(n, i) t^i (1 - t)^(n - i) for i = 0..n, with n = order - 1.
void bernsteinBasis(int order, float t, float* basis) {
    const int degree = order - 1;
    float powersOfT[kMaxEvalOrder], powersOfS[kMaxEvalOrder];
    powersOfT[0] = powersOfS[0] = 1.0f;
    for (int i = 1; i <= degree; ++i) {
        powersOfT[i] = powersOfT[i - 1] * t;
        powersOfS[i] = powersOfS[i - 1] * (1.0f - t);
    }
    double binomial = 1.0; // C(29, 14) needs 27 bits: kept exact in double
    for (int i = 0; i <= degree; ++i) {
        basis[i] = static_cast<float>(binomial) * powersOfT[i] * powersOfS[degree - i];
        binomial = binomial * (degree - i) / (i + 1);
    }
}

// d/dt B_i^n(t) = n (B_(i-1)^(n-1)(t) - B_i^(n-1)(t)); zero for a constant (order 1) map.
void bernsteinDerivative(int order, float t, float* derivative) {
    const int degree = order - 1;
    float lower[kMaxEvalOrder] = {};
    if (degree > 0) bernsteinBasis(order - 1, t, lower);
    for (int i = 0; i <= degree; ++i) {
        const float previous = i > 0 ? lower[i - 1] : 0.0f;
        const float same = i < degree ? lower[i] : 0.0f;
        derivative[i] = float(degree) * (previous - same);
    }
}

// Where u falls in the map's domain: 0 at u1, 1 at u2.
float domainParameter(float u, float u1, float u2) {
    return (u - u1) / (u2 - u1);
}

// A value of up to four components, missing ones as a glTexCoord or glVertex of fewer would leave them.
struct Evaluated {
    float v[4] = {0, 0, 0, 1};
    Vec4 asVec4() const { return {v[0], v[1], v[2], v[3]}; }
    Vec3 asVec3() const { return {v[0], v[1], v[2]}; }
};

Evaluated evaluateCurve(const EvalMap1& map, int components, float u) {
    float basis[kMaxEvalOrder];
    bernsteinBasis(map.order, domainParameter(u, map.u1, map.u2), basis);
    Evaluated result;
    for (int c = 0; c < components; ++c) {
        float sum = 0.0f;
        for (int i = 0; i < map.order; ++i)
            sum += basis[i] * map.points[i * components + c];
        result.v[c] = sum;
    }
    return result;
}

// A surface point and, when asked, its partial derivatives along the normalised u and v. Mesa
// differentiates along the normalised parameters too, so a reversed domain does not flip the normal.
struct SurfacePoint {
    Evaluated value, alongU, alongV;
};

SurfacePoint evaluateSurface(const EvalMap2& map, int components, float u, float v, bool withDerivatives) {
    const float uParam = domainParameter(u, map.u1, map.u2), vParam = domainParameter(v, map.v1, map.v2);
    float uBasis[kMaxEvalOrder], vBasis[kMaxEvalOrder], uSlope[kMaxEvalOrder] = {},
                                                        vSlope[kMaxEvalOrder] = {};
    bernsteinBasis(map.uOrder, uParam, uBasis);
    bernsteinBasis(map.vOrder, vParam, vBasis);
    if (withDerivatives) {
        bernsteinDerivative(map.uOrder, uParam, uSlope);
        bernsteinDerivative(map.vOrder, vParam, vSlope);
    }
    SurfacePoint result;
    for (int c = 0; c < components; ++c) {
        float value = 0.0f, alongU = 0.0f, alongV = 0.0f;
        for (int i = 0; i < map.uOrder; ++i) {
            // The curve in v of row i, and its slope in v.
            float row = 0.0f, rowSlope = 0.0f;
            for (int j = 0; j < map.vOrder; ++j) {
                const float point = map.points[(i * map.vOrder + j) * components + c];
                row += vBasis[j] * point;
                rowSlope += vSlope[j] * point;
            }
            value += uBasis[i] * row;
            alongU += uSlope[i] * row;
            alongV += uBasis[i] * rowSlope;
        }
        result.value.v[c] = value;
        result.alongU.v[c] = alongU;
        result.alongV.v[c] = alongV;
    }
    return result;
}

// GL_AUTO_NORMAL: the normalised cross product of the partial derivatives (Mesa normalises it). For a
// homogeneous map the derivatives are those of (x/w, y/w, z/w), each scaled by w^2, which the
// normalisation removes.
Vec3 autoNormal(const SurfacePoint& point, bool homogeneous) {
    Vec3 alongU = point.alongU.asVec3(), alongV = point.alongV.asVec3();
    if (homogeneous) {
        const Vec3 position = point.value.asVec3();
        const float w = point.value.v[3];
        alongU = alongU * w - position * point.alongU.v[3];
        alongV = alongV * w - position * point.alongV.v[3];
    }
    return normalize(cross(alongU, alongV));
}

// The vertex map of a dimension: GL_MAP*_VERTEX_4 wins over GL_MAP*_VERTEX_3; -1 when neither is on.
int vertexMap(const bool* enabled) {
    if (enabled[kEvalVertex4]) return kEvalVertex4;
    if (enabled[kEvalVertex3]) return kEvalVertex3;
    return -1;
}

// The texture coordinate map with the most components that is enabled, or -1.
int texCoordMap(const bool* enabled) {
    for (int target = kEvalTexCoord4; target >= kEvalTexCoord1; --target)
        if (enabled[target]) return target;
    return -1;
}

// The values a generated vertex starts from: the current ones, which evaluation never changes.
struct GeneratedVertex {
    Vec4 color, texCoord;
    Vec3 normal;
};

GeneratedVertex fromCurrent(const Context& ctx) {
    return {ctx.current.color, ctx.current.texCoord, ctx.current.normal};
}

void appendVertex(Context& ctx, const Vec4& position, const GeneratedVertex& vertex) {
    // No map generates secondary colours or fog coordinates: evaluated vertices take the current ones.
    ctx.batch.append(position, vertex.color, ctx.current.secondaryColor, ctx.current.fogCoord, vertex.normal,
                     vertex.texCoord, ctx.current.edgeFlag);
}

float gridCoordinate(int i, int segments, float from, float to) {
    // i = segments gives `to` exactly (section 5.1), not from + segments * step rounded.
    if (i == segments) return to;
    return from + float(i) * ((to - from) / float(segments));
}

float gridU1(const EvalState& eval, int i) {
    return gridCoordinate(i, eval.grid1Segments, eval.grid1U1, eval.grid1U2);
}
float gridU2(const EvalState& eval, int i) {
    return gridCoordinate(i, eval.grid2USegments, eval.grid2U1, eval.grid2U2);
}
float gridV2(const EvalState& eval, int j) {
    return gridCoordinate(j, eval.grid2VSegments, eval.grid2V1, eval.grid2V2);
}

} // namespace

void evalCoord1(Context& ctx, float u) {
    const EvalState& eval = ctx.eval;
    const int positionMap = vertexMap(eval.map1Enabled);
    if (positionMap < 0) return;
    const EvalMap1* maps = ctx.evalMaps.map1;
    GeneratedVertex vertex = fromCurrent(ctx);
    if (eval.map1Enabled[kEvalColor4]) vertex.color = evaluateCurve(maps[kEvalColor4], 4, u).asVec4();
    if (eval.map1Enabled[kEvalNormal]) vertex.normal = evaluateCurve(maps[kEvalNormal], 3, u).asVec3();
    if (const int map = texCoordMap(eval.map1Enabled); map >= 0)
        vertex.texCoord = evaluateCurve(maps[map], evalComponents(map), u).asVec4();
    appendVertex(ctx, evaluateCurve(maps[positionMap], evalComponents(positionMap), u).asVec4(), vertex);
}

void evalCoord2(Context& ctx, float u, float v) {
    const EvalState& eval = ctx.eval;
    const int positionMap = vertexMap(eval.map2Enabled);
    if (positionMap < 0) return;
    const EvalMap2* maps = ctx.evalMaps.map2;
    GeneratedVertex vertex = fromCurrent(ctx);
    if (eval.map2Enabled[kEvalColor4])
        vertex.color = evaluateSurface(maps[kEvalColor4], 4, u, v, false).value.asVec4();
    if (eval.map2Enabled[kEvalNormal])
        vertex.normal = evaluateSurface(maps[kEvalNormal], 3, u, v, false).value.asVec3();
    if (const int map = texCoordMap(eval.map2Enabled); map >= 0)
        vertex.texCoord = evaluateSurface(maps[map], evalComponents(map), u, v, false).value.asVec4();
    const SurfacePoint position =
        evaluateSurface(maps[positionMap], evalComponents(positionMap), u, v, eval.autoNormal);
    // The analytic normal replaces the current one and that of GL_MAP2_NORMAL.
    if (eval.autoNormal) vertex.normal = autoNormal(position, positionMap == kEvalVertex4);
    appendVertex(ctx, position.value.asVec4(), vertex);
}

void evalPoint1(Context& ctx, int i) {
    evalCoord1(ctx, gridU1(ctx.eval, i));
}

void evalPoint2(Context& ctx, int i, int j) {
    evalCoord2(ctx, gridU2(ctx.eval, i), gridV2(ctx.eval, j));
}

// Room for a mesh's `rows` x `columns` points taken at once: a mesh too large for memory is refused
// (std::bad_alloc, GL_OUT_OF_MEMORY from the command's guard) before any point is evaluated.
void reservePoints(Context& ctx, int columns, int rows) {
    ctx.batch.clear();
    if (columns > 0 && rows > 0) ctx.batch.reserve(size_t(columns) * size_t(rows));
}

void evalMesh1(Context& ctx, GLenum mode, int i1, int i2) {
    if (vertexMap(ctx.eval.map1Enabled) < 0) return; // no vertex map: no effect
    reservePoints(ctx, i2 - i1 + 1, 1);
    for (int i = i1; i <= i2; ++i)
        evalPoint1(ctx, i);
    flushBatch(ctx, mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
}

void evalMesh2(Context& ctx, GLenum mode, int i1, int i2, int j1, int j2) {
    if (vertexMap(ctx.eval.map2Enabled) < 0) return;
    if (mode == GL_POINT) {
        reservePoints(ctx, i2 - i1 + 1, j2 - j1 + 1);
        for (int j = j1; j <= j2; ++j)
            for (int i = i1; i <= i2; ++i)
                evalPoint2(ctx, i, j);
        flushBatch(ctx, GL_POINTS);
    } else if (mode == GL_LINE) {
        // Every grid row as a line strip along u, then every column along v.
        for (int j = j1; j <= j2; ++j) {
            ctx.batch.clear();
            for (int i = i1; i <= i2; ++i)
                evalPoint2(ctx, i, j);
            flushBatch(ctx, GL_LINE_STRIP);
        }
        for (int i = i1; i <= i2; ++i) {
            ctx.batch.clear();
            for (int j = j1; j <= j2; ++j)
                evalPoint2(ctx, i, j);
            flushBatch(ctx, GL_LINE_STRIP);
        }
    } else {
        // The spec's quad strips, drawn as Mesa draws them: triangle strips of (i, j), (i, j + 1).
        for (int j = j1; j < j2; ++j) {
            ctx.batch.clear();
            for (int i = i1; i <= i2; ++i) {
                evalPoint2(ctx, i, j);
                evalPoint2(ctx, i, j + 1);
            }
            flushBatch(ctx, GL_TRIANGLE_STRIP);
        }
    }
}

} // namespace swgl::context
