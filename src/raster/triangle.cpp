// Triangle setup and traversal. Coverage: exact edge functions on the snapped grid (edge.h).
// Attributes: float plane equations from the unsnapped positions, as llvmpipe's setup computes them
// (plane.h), evaluated at pixel centres; depth linear in window space, varyings perspective-correct
// through 1/w when asked.

#include "raster/compare.h"
#include "raster/edge.h"
#include "raster/fixed_point.h"
#include "raster/fragment_ops.h"
#include "raster/fragment_shading.h"
#include "raster/lit_lanes_batch.h"
#include "raster/plane.h"
#include "raster/polygon_offset.h"
#include "raster/raster.h"
#include "raster/simple_span.h"
#include "raster/snap_corners.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace swgl::raster {

namespace {

// Everything interpolated over one triangle.
struct TriangleSetup {
    Plane depth;
    Plane invW;
    Plane varyings[kMaxVaryings];
    int varyingCount = 0;
    bool perspective = false;
    bool flat = false; // every varying is the provoking vertex's (flatVaryings): nothing else is read
    const float* flatVaryings = nullptr;
    // Flat shading where more than the colours is read: the varyings are interpolated, then the
    // primary and secondary colours replaced by the provoking vertex's (GL 1.5 section 2.14.7).
    const float* flatColorsFrom = nullptr;
    int colorVarying = 0, secondaryVarying = -1;
};

// Whether the group of four varyings starting at `first` (a multiple of 4) is unread (RasterState).
bool isUnreadGroup(uint32_t unreadGroups, int first) {
    return (unreadGroups >> (first / 4)) & 1u;
}

void setupAttributes(const RasterState& state, const RasterVertex& v0, const RasterVertex& v1,
                     const RasterVertex& v2, const RasterVertex& provoking, TriangleSetup* setup) {
    const TriangleGradients g = makeTriangleGradients(v0, v1, v2);
    setup->depth = makePlane(g, v0.z, v1.z, v2.z);
    setup->varyingCount = triangleVaryingCount(state);
    // Texture coordinates and the fog distance are interpolated under flat shading too.
    setup->flat = state.flatShading && !state.shading.enabled;
    setup->flatVaryings = provoking.varyings;
    if (state.flatShading && !setup->flat) {
        setup->flatColorsFrom = provoking.varyings;
        setup->colorVarying = state.colorVarying;
        setup->secondaryVarying = state.shading.secondaryVarying;
    }
    // With w = 1 at every corner (orthographic views) the 1/w plane is exactly 1 everywhere and the
    // planes of varying / w are those of the varyings, so the linear path gives the same bits without
    // a division per pixel.
    const bool unitW = v0.invW == 1.0f && v1.invW == 1.0f && v2.invW == 1.0f;
    setup->perspective = state.perspectiveCorrect && !setup->flat && !unitW;
    if (setup->flat) return;
    if (setup->perspective) setup->invW = makePlane(g, v0.invW, v1.invW, v2.invW);
    int i = 0;
    const uint32_t unread = state.unreadVaryingGroups;
    if (setup->perspective) {
        // The planes of varying / w, so that dividing by the interpolated 1/w is perspective-correct.
        for (; i + 4 <= setup->varyingCount; i += 4) {
            if (isUnreadGroup(unread, i)) continue;
            float corner0[4], corner1[4], corner2[4];
            for (int lane = 0; lane < 4; ++lane) {
                corner0[lane] = v0.varyings[i + lane] * v0.invW;
                corner1[lane] = v1.varyings[i + lane] * v1.invW;
                corner2[lane] = v2.varyings[i + lane] * v2.invW;
            }
            makeFourPlanes(g, corner0, corner1, corner2, &setup->varyings[i]);
        }
        for (; i < setup->varyingCount; ++i)
            setup->varyings[i] =
                makePlane(g, v0.varyings[i] * v0.invW, v1.varyings[i] * v1.invW, v2.varyings[i] * v2.invW);
        return;
    }
    for (; i + 4 <= setup->varyingCount; i += 4)
        if (!isUnreadGroup(unread, i))
            makeFourPlanes(g, &v0.varyings[i], &v1.varyings[i], &v2.varyings[i], &setup->varyings[i]);
    for (; i < setup->varyingCount; ++i)
        setup->varyings[i] = makePlane(g, v0.varyings[i], v1.varyings[i], v2.varyings[i]);
}

// The simple path's view of a triangle: planes, flat colour, and row 0 of the colour and depth
// buffers (onRow moves to another row).
SimpleSpan simpleSpanOf(const RasterState& state, const FramebufferView& fb, const TriangleSetup& setup) {
    const int colorIndex = state.colorVarying;
    SimpleSpan span{&setup.depth,
                    &setup.invW,
                    &setup.varyings[colorIndex],
                    setup.flat,
                    setup.perspective,
                    0,
                    fb.color,
                    (state.depthTest && fb.depth) ? fb.depth : nullptr,
                    fb.width,
                    state.depthFunc,
                    state.depthWrite};
    if (setup.flat) {
        uint8_t flatColor[4];
        for (int c = 0; c < 4; ++c)
            flatColor[c] = floatToUnorm8(setup.flatVaryings[colorIndex + c]);
        std::memcpy(&span.flatColor, flatColor, 4);
    }
    return span;
}

SimpleSpan onRow(const SimpleSpan& triangleSpan, const FramebufferView& fb, int py) {
    SimpleSpan span = triangleSpan;
    const size_t rowStart = size_t(py) * size_t(fb.width);
    span.colorRow += rowStart * 4;
    if (span.depthRow) span.depthRow += rowStart;
    return span;
}

void shadeSimpleSpan(const RasterState& state, const TriangleSetup& setup, const SimpleSpan& span, int py,
                     int x0, int x1) {
    // Several pixels at a time; what is left takes the scalar loop below, which computes the same values.
    x0 = shadeSimpleSpanWide(span, py, x0, x1);
    for (int px = x0; px < x1; ++px) {
        if (span.depthRow) {
            const uint32_t depth24 = depthToUnorm24(setup.depth.at(px, py));
            const uint32_t stored = span.depthRow[px];
            if (!compareDepth(state.depthFunc, depth24, stored & kDepthMax)) continue;
            if (state.depthWrite) span.depthRow[px] = (stored & ~kDepthMax) | depth24;
        }
        uint8_t* pixel = span.colorRow + size_t(px) * 4;
        if (setup.flat) {
            std::memcpy(pixel, &span.flatColor, 4);
            continue;
        }
        const float w = setup.perspective ? 1.0f / setup.invW.at(px, py) : 1.0f;
        for (int c = 0; c < 4; ++c) {
            const float value = span.color[c].at(px, py);
            pixel[c] = floatToUnorm8(setup.perspective ? value * w : value);
        }
    }
}

// The varyings at pixel (px, py) into out[], but for the unread groups (left as they are), the way
// setupAttributes grouped them.
void interpolateVaryings(const TriangleSetup& setup, uint32_t unreadGroups, int px, int py, float* out) {
    const float w = setup.perspective ? 1.0f / setup.invW.at(px, py) : 1.0f;
    auto interpolate = [&](int i) {
        const float value = setup.varyings[i].at(px, py);
        out[i] = setup.perspective ? value * w : value;
    };
    int i = 0;
    for (; i + 4 <= setup.varyingCount; i += 4)
        if (!isUnreadGroup(unreadGroups, i))
            for (int lane = 0; lane < 4; ++lane)
                interpolate(i + lane);
    for (; i < setup.varyingCount; ++i)
        interpolate(i);
    if (setup.flatColorsFrom)
        useProvokingColors(setup.colorVarying, setup.secondaryVarying, setup.flatColorsFrom, out);
}

// The texture coordinates (s / q, t / q) at pixel (px, py), interpolated as interpolateVaryings does.
ProjectedTexCoord texCoordAt(const TriangleSetup& setup, int texCoordVarying, int px, int py) {
    const float w = setup.perspective ? 1.0f / setup.invW.at(px, py) : 1.0f;
    float stpq[4];
    for (int i = 0; i < 4; ++i) {
        const float planeValue = setup.varyings[texCoordVarying + i].at(px, py);
        stpq[i] = setup.perspective ? planeValue * w : planeValue;
    }
    return projectTexCoord(stpq);
}

// Whether fragments need the texture coordinates' derivatives (TextureView::needsLod), which only
// interpolated coordinates have.
bool needsTexDerivatives(const RasterState& state, const TriangleSetup& setup) {
    const FragmentShading& shading = state.shading;
    return shading.enabled && shading.texture.enabled && shading.texture.view.needsLod() && !setup.flat &&
           shading.texCoordVarying >= 0 && shading.texCoordVarying + 4 <= setup.varyingCount;
}

// The derivatives over the 2x2 quad of pixels holding (px, py), as Mesa differentiates: the quad's
// first pixel against its neighbours to the right and above, the same for its four pixels.
TexCoordDerivatives texDerivativesAt(const TriangleSetup& setup, int texCoordVarying, int px, int py) {
    const int quadX = px & ~1, quadY = py & ~1;
    const ProjectedTexCoord origin = texCoordAt(setup, texCoordVarying, quadX, quadY);
    const ProjectedTexCoord right = texCoordAt(setup, texCoordVarying, quadX + 1, quadY);
    const ProjectedTexCoord above = texCoordAt(setup, texCoordVarying, quadX, quadY + 1);
    return {right.s - origin.s, right.t - origin.t, above.s - origin.s, above.t - origin.t};
}

// The per-fragment inputs of pixel (px, py), through the full fragment pipeline.
void shadeSpan(const RasterState& state, const FramebufferView& fb, const TriangleSetup& setup, int py,
               int x0, int x1) {
    float interpolated[kMaxVaryings];
    Fragment fragment;
    fragment.y = py;
    fragment.varyings = setup.flat ? setup.flatVaryings : interpolated;
    // Hidden fragments skip interpolation and shading when the order of operations allows it.
    const bool earlyDepth = earlyDepthTest(state, fb);
    fragment.depthTestPassed = earlyDepth;
    // Polygon stipple (GL 1.5 section 3.5.2) is part of rasterization: a 0 bit means no fragment.
    const uint32_t stippleRow = state.polygonStipple ? state.polygonStipplePattern[py & 31] : ~0u;
    const bool derivatives = needsTexDerivatives(state, setup);
    TexCoordDerivatives texDerivatives;
    for (int px = x0; px < x1; ++px) {
        if (!((stippleRow >> (px & 31)) & 1u)) continue;
        fragment.x = px;
        fragment.depth24 = depthToUnorm24(setup.depth.at(px, py));
        if (earlyDepth && !depthTestPasses(state, fb, px, py, fragment.depth24)) continue;
        if (!setup.flat) interpolateVaryings(setup, state.unreadVaryingGroups, px, py, interpolated);
        if (derivatives) {
            texDerivatives = texDerivativesAt(setup, state.shading.texCoordVarying, px, py);
            fragment.texDerivatives = &texDerivatives;
        }
        writeFragment(state, fb, fragment);
    }
}

// shadeSpan where the shading is followed by nothing but the depth test and a plain colour write
// (isSimpleAfterShading): the depth is tested and written and the colour stored here, as writeFragment
// would, without its per-fragment branches on the other operations.
void shadeSpanSimpleAfterShading(const RasterState& state, const FramebufferView& fb,
                                 const TriangleSetup& setup, int py, int x0, int x1) {
    float interpolated[kMaxVaryings];
    const float* varyings = setup.flat ? setup.flatVaryings : interpolated;
    const size_t rowStart = size_t(py) * size_t(fb.width);
    uint32_t* depthRow = (state.depthTest && fb.depth) ? fb.depth + rowStart : nullptr;
    uint8_t* colorRow = fb.color + rowStart * 4;
    const bool derivatives = needsTexDerivatives(state, setup);
    TexCoordDerivatives texDerivatives;
    for (int px = x0; px < x1; ++px) {
        const uint32_t depth24 = depthToUnorm24(setup.depth.at(px, py));
        if (depthRow && !compareUnsigned(state.depthFunc, depth24, depthRow[px] & kDepthMax)) continue;
        if (!setup.flat) interpolateVaryings(setup, state.unreadVaryingGroups, px, py, interpolated);
        if (derivatives) texDerivatives = texDerivativesAt(setup, state.shading.texCoordVarying, px, py);
        float rgba[4];
        shadeFragment(state.shading, {px, py, varyings, derivatives ? &texDerivatives : nullptr}, rgba);
        if (depthRow && state.depthWrite) depthRow[px] = (depthRow[px] & ~kDepthMax) | depth24;
        uint8_t* pixel = colorRow + size_t(px) * 4;
        for (int c = 0; c < 4; ++c)
            pixel[c] = floatToUnorm8(rgba[c]);
    }
}

// Fragments of one triangle waiting for per-pixel lighting: lit kFragmentBatch at a time
// (FragmentShading::lightFragments, the same colours as one at a time), then shaded on and written one
// by one, each as shadeSpan would. Tiny triangles have spans of a pixel or two, so the batch runs over
// the triangle's rows; it is written out before the triangle ends, as each fragment depends only on
// its own pixel.
class LitFragmentBatch {
  public:
    LitFragmentBatch(const RasterState& state, const FramebufferView& fb) : state_(state), fb_(fb) {}
    ~LitFragmentBatch() { write(); }

    // The next fragment's slot; add() queues it.
    Fragment& next() { return pending_[count_].fragment; }
    float* nextVaryings() { return pending_[count_].varyings; }
    TexCoordDerivatives* nextTexDerivatives() { return &pending_[count_].texDerivatives; }
    void add() {
        if (++count_ == kFragmentBatch) write();
    }

    void write() {
        if (count_ == 0) return;
        const FragmentShading& shading = state_.shading;
        FragmentInput inputs[kFragmentBatch];
        float primary[kFragmentBatch][4], secondary[kFragmentBatch][4];
        for (int k = 0; k < count_; ++k)
            inputs[k] = {pending_[k].fragment.x, pending_[k].fragment.y, pending_[k].fragment.varyings,
                         pending_[k].fragment.texDerivatives};
        shading.lightFragments(shading.lighting, inputs, count_, primary, secondary);
        for (int k = 0; k < count_; ++k) {
            float rgba[4];
            shadeLitFragment(shading, inputs[k], primary[k], secondary[k], rgba);
            writeShadedFragment(state_, fb_, pending_[k].fragment, rgba);
        }
        count_ = 0;
    }

  private:
    struct PendingFragment {
        Fragment fragment;
        float varyings[kMaxVaryings];
        TexCoordDerivatives texDerivatives;
    };
    const RasterState& state_;
    const FramebufferView& fb_;
    PendingFragment pending_[kFragmentBatch];
    int count_ = 0;
};

// shadeSpan with per-pixel lighting, through `batch`.
void shadeLitSpan(const RasterState& state, const FramebufferView& fb, const TriangleSetup& setup, int py,
                  int x0, int x1, LitFragmentBatch& batch) {
    const bool earlyDepth = earlyDepthTest(state, fb);
    const uint32_t stippleRow = state.polygonStipple ? state.polygonStipplePattern[py & 31] : ~0u;
    const bool derivatives = needsTexDerivatives(state, setup);
    for (int px = x0; px < x1; ++px) {
        if (!((stippleRow >> (px & 31)) & 1u)) continue;
        const uint32_t depth24 = depthToUnorm24(setup.depth.at(px, py));
        if (earlyDepth && !depthTestPasses(state, fb, px, py, depth24)) continue;
        Fragment& fragment = batch.next();
        fragment.x = px;
        fragment.y = py;
        fragment.depth24 = depth24;
        fragment.depthTestPassed = earlyDepth;
        fragment.varyings = setup.flat ? setup.flatVaryings : batch.nextVaryings();
        if (!setup.flat) interpolateVaryings(setup, state.unreadVaryingGroups, px, py, batch.nextVaryings());
        fragment.texDerivatives = nullptr;
        if (derivatives) {
            *batch.nextTexDerivatives() = texDerivativesAt(setup, state.shading.texCoordVarying, px, py);
            fragment.texDerivatives = batch.nextTexDerivatives();
        }
        batch.add();
    }
}

// shadeLitSpan through a LitLanesBatch: interpolateVaryings' values of the eye position and normal alone.
void shadeLitLanesSpan(const RasterState& state, const FramebufferView& fb, const TriangleSetup& setup,
                       int py, int x0, int x1, LitLanesBatch& batch) {
    const uint32_t* depthRow =
        (state.depthTest && fb.depth) ? fb.depth + size_t(py) * size_t(fb.width) : nullptr;
    const Plane* eyePlanes = &setup.varyings[state.shading.eyePositionVarying];
    const Plane* normalPlanes = &setup.varyings[state.shading.eyeNormalVarying];
    for (int px = x0; px < x1; ++px) {
        const uint32_t depth24 = depthToUnorm24(setup.depth.at(px, py));
        if (depthRow && !compareUnsigned(state.depthFunc, depth24, depthRow[px] & kDepthMax)) continue;
        const float w = setup.perspective ? 1.0f / setup.invW.at(px, py) : 1.0f;
        float eyePosition[3], normal[3];
        for (int i = 0; i < 3; ++i) {
            const float eyeValue = eyePlanes[i].at(px, py), normalValue = normalPlanes[i].at(px, py);
            eyePosition[i] = setup.perspective ? eyeValue * w : eyeValue;
            normal[i] = setup.perspective ? normalValue * w : normalValue;
        }
        batch.add(px, py, depth24, eyePosition, normal);
    }
}

} // namespace

int triangleVaryingCount(const RasterState& state) {
    if (state.colorVarying < 0 || state.colorVarying > kMaxVaryings - 4) return 0;
    return std::clamp(std::max(state.numVaryings, state.colorVarying + 4), 0, kMaxVaryings);
}

int64_t snappedTriangleArea(const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2) {
    const float* const corner[3] = {&v0.x, &v1.x, &v2.x}; // x, y lie side by side
    SnappedCorners p;
    return snapCorners(corner, &p) ? snappedArea(p) : 0;
}

SimpleTriangleTarget simpleTriangleTargetOf(const RasterState& state, const FramebufferView& fb) {
    SimpleTriangleTarget target;
    target.usable = isSimpleFragmentPath(state, fb) && hasEightWidePath() && state.colorVarying == 0 &&
                    triangleVaryingCount(state) > 0;
    target.clip = scissorBounds(state, fb);
    target.color = fb.color;
    target.depth = (state.depthTest && fb.depth) ? fb.depth : nullptr;
    target.rowWidth = fb.width;
    target.depthFunc = state.depthFunc;
    target.depthWrite = state.depthWrite;
    target.perspectiveCorrect = state.perspectiveCorrect;
    target.flat = state.flatShading;
    target.offsetFill = state.offsetFill;
    target.offsetFactor = state.offsetFactor;
    target.offsetUnits = state.offsetUnits;
    return target;
}

void drawTriangle(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
                  const RasterVertex& v1, const RasterVertex& v2, const RasterVertex& provoking,
                  const RowSubset& rows, LitLanesBatch* litLanes) {
    SnappedPoint p[3];
    if (!snapPoint(v0.x, v0.y, &p[0]) || !snapPoint(v1.x, v1.y, &p[1]) || !snapPoint(v2.x, v2.y, &p[2])) {
        return;
    }
    const int64_t area = snappedArea(p[0], p[1], p[2]);
    if (area == 0 || triangleVaryingCount(state) == 0) return;
    const PixelBounds bounds = coverageBounds(p, scissorBounds(state, fb));
    if (bounds.empty() || !rows.intersects(bounds.y0, bounds.y1)) return;

    // Edges need counter-clockwise order. llvmpipe sees GL's counter-clockwise triangles clockwise
    // (its y points down) and then sets up attributes from (v1, v0, v2); do the same so the float
    // plane equations round alike.
    const bool counterClockwise = area > 0;
    if (!counterClockwise) std::swap(p[1], p[2]);
    const EdgeFunction edges[3] = {makeEdge(p[0], p[1]), makeEdge(p[1], p[2]), makeEdge(p[2], p[0])};

    // Polygon offset moves the vertices' depth before the planes are set up (polygon_offset.h).
    const RasterVertex* corner[3] = {&v0, &v1, &v2};
    RasterVertex offsetCorners[3];
    if (state.offsetFill) {
        offsetCorners[0] = v0, offsetCorners[1] = v1, offsetCorners[2] = v2;
        applyDepthOffset(polygonOffsetOf(state.offsetFactor, state.offsetUnits, v0, v1, v2), offsetCorners,
                         3);
        corner[0] = &offsetCorners[0], corner[1] = &offsetCorners[1], corner[2] = &offsetCorners[2];
    }
    TriangleSetup setup;
    if (counterClockwise) {
        setupAttributes(state, *corner[1], *corner[0], *corner[2], provoking, &setup);
    } else {
        setupAttributes(state, *corner[0], *corner[1], *corner[2], provoking, &setup);
    }

    const bool simple = isSimpleFragmentPath(state, fb);
    const SimpleSpan triangleSpan = simple ? simpleSpanOf(state, fb, setup) : SimpleSpan{};
    SmallTriangleEdges small;
    if (simple && hasEightWidePath() && toSmallTriangleEdges(edges, bounds, &small)) {
        shadeSmallTriangleWide(triangleSpan, small, bounds, rows);
        return;
    }
    // Each row's span of covered pixels, to `shade(py, x0, x1)`.
    const auto forEachSpan = [&](const auto& shade) {
        rows.forEachOwnedRow(bounds.y0, bounds.y1, [&](int py) {
            int64_t x0 = bounds.x0, x1 = bounds.x1;
            for (const EdgeFunction& edge : edges)
                clipSpanToEdge(edge.atRow(py), edge.stepX, &x0, &x1);
            if (x0 < x1) shade(py, int(x0), int(x1));
        });
    };
    // Each batch lives in its own branch: an empty std::optional of one was zeroed (a kilobyte of
    // stores) on every triangle of the generic path.
    if (simple) {
        forEachSpan([&](int py, int x0, int x1) {
            shadeSimpleSpan(state, setup, onRow(triangleSpan, fb, py), py, x0, x1);
        });
    } else if (litLanes || usesLitLanes(state, fb)) { // the queue passes a batch only where it holds
        const auto shadeInto = [&](LitLanesBatch& batch) {
            forEachSpan(
                [&](int py, int x0, int x1) { shadeLitLanesSpan(state, fb, setup, py, x0, x1, batch); });
        };
        if (litLanes) {
            shadeInto(*litLanes); // the caller writes it out
        } else {
            LitLanesBatch ownBatch(state, fb); // written out when drawTriangle returns
            shadeInto(ownBatch);
        }
    } else if (state.shading.enabled && state.shading.lightFragments) {
        LitFragmentBatch batch(state, fb); // written out when drawTriangle returns
        forEachSpan([&](int py, int x0, int x1) { shadeLitSpan(state, fb, setup, py, x0, x1, batch); });
    } else if (state.shading.enabled && isSimpleAfterShading(state, fb)) {
        forEachSpan(
            [&](int py, int x0, int x1) { shadeSpanSimpleAfterShading(state, fb, setup, py, x0, x1); });
    } else {
        forEachSpan([&](int py, int x0, int x1) { shadeSpan(state, fb, setup, py, x0, x1); });
    }
}

} // namespace swgl::raster
