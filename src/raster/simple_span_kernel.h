#pragma once
// The simple path's pixel kernels (simple_span.h: spans, and small triangles by coverage masks),
// written once over a lane policy L: simple_span_avx2.cpp instantiates them with eight AVX2 lanes,
// simple_span_avx512.cpp with sixteen AVX-512 lanes. Include only from a file built for L's
// instruction set; everything here has internal linkage, so each such file keeps its own copy and no
// function built for one instruction set can stand in for another's.
//
// Every lane computes what the scalar loop computes, in its order (plane evaluation, 1/w, clamp,
// *255, round to nearest even), so all widths give the same bytes. Groups of L::kWidth pixels start at
// multiples of L::kWidth; lanes outside the span or triangle are never changed.
//
// L provides: Float, Int, Mask; kWidth (1 << kWidthBits); set1, add, mul, div, min, max, zero (Float);
// roundToInt; setInt, addInt, mulInt, shiftLeftInt, orInt, andInt, andNotInt (Int); laneIndices (Int
// 0..kWidth-1), laneOffsets (Float 0..kWidth-1); notNegative (lanes whose Int is >= 0), inRange (lanes i with
// begin <= i < end), both, none (Mask); depthPasses<Func>; loadWords, storeWhere, storeColorsWhere.

#include "raster/simple_span.h"

#include <cstdint>
#include <type_traits>

namespace swgl::raster {
namespace {

// Calls call(std::integral_constant<CompareFunc, func>{}): the run-time function as a template argument.
// Each kernel is built once per depth function, chosen once per span or triangle, so no group pays
// for the choice.
template <class Call> auto withDepthFunc(CompareFunc func, const Call& call) {
    using F = CompareFunc;
    switch (func) {
    case F::Never:
        return call(std::integral_constant<F, F::Never>{});
    case F::Less:
        return call(std::integral_constant<F, F::Less>{});
    case F::Equal:
        return call(std::integral_constant<F, F::Equal>{});
    case F::LessEqual:
        return call(std::integral_constant<F, F::LessEqual>{});
    case F::Greater:
        return call(std::integral_constant<F, F::Greater>{});
    case F::NotEqual:
        return call(std::integral_constant<F, F::NotEqual>{});
    case F::GreaterEqual:
        return call(std::integral_constant<F, F::GreaterEqual>{});
    case F::Always:
        break;
    }
    return call(std::integral_constant<F, F::Always>{});
}

// (a0 + dadx * x) + dady * y, as Plane::at rounds it.
template <class L>
typename L::Float evaluate(const Plane& plane, typename L::Float x, typename L::Float dadyTimesY) {
    return L::add(L::add(L::set1(plane.a0), L::mul(L::set1(plane.dadx), x)), dadyTimesY);
}

// clamp to [0, 1] with NaN -> 0 (max returns its second operand for NaN), scale, round to even.
template <class L> typename L::Int toUnorm(typename L::Float value, typename L::Float scale) {
    return L::roundToInt(L::mul(L::min(L::max(value, L::zero()), L::set1(1.0f)), scale));
}

template <class L> typename L::Int packPixels(const typename L::Int channel[4]) {
    const typename L::Int rg = L::orInt(channel[0], L::template shiftLeftInt<8>(channel[1]));
    const typename L::Int ba =
        L::orInt(L::template shiftLeftInt<16>(channel[2]), L::template shiftLeftInt<24>(channel[3]));
    return L::orInt(rg, ba);
}

// The colour of a group: interpolated through 1/w or linearly, or the flat colour. Inline: called, it
// took its lanes through memory (a sixteen-wide group's registers spilled around the call).
template <class L>
[[gnu::always_inline]] inline typename L::Int shadeColors(const SimpleSpan& span, typename L::Float x,
                                                          typename L::Float invWDadyY,
                                                          const typename L::Float colorDadyY[4]) {
    if (span.flat) return L::setInt(int(span.flatColor));
    const typename L::Float scale = L::set1(255.0f);
    typename L::Int channel[4];
    if (!span.perspective) {
        for (int c = 0; c < 4; ++c)
            channel[c] = toUnorm<L>(evaluate<L>(span.color[c], x, colorDadyY[c]), scale);
        return packPixels<L>(channel);
    }
    const typename L::Float w = L::div(L::set1(1.0f), evaluate<L>(*span.invW, x, invWDadyY));
    for (int c = 0; c < 4; ++c)
        channel[c] = toUnorm<L>(L::mul(evaluate<L>(span.color[c], x, colorDadyY[c]), w), scale);
    return packPixels<L>(channel);
}

// What is the same on the whole row: dady * y of each plane (Plane::at computes it as one product too).
template <class L> struct RowConstants { typename L::Float depthDadyY, invWDadyY, colorDadyY[4]; };

template <class L> RowConstants<L> rowConstants(const SimpleSpan& span, int py) {
    const float y = float(py);
    RowConstants<L> row;
    row.depthDadyY = L::set1(span.depth->dady * y);
    row.invWDadyY = (span.flat || !span.perspective) ? L::zero() : L::set1(span.invW->dady * y);
    for (int c = 0; c < 4; ++c)
        row.colorDadyY[c] = span.flat ? L::zero() : L::set1(span.color[c].dady * y);
    return row;
}

// Groups start at multiples of the width: consecutive triangles on a row then load and store the very
// words the previous one stored, which the CPU forwards from its store buffer; overlapping unaligned
// groups would stall on every load.
template <class L> int groupStart(int x) {
    return x & ~(L::kWidth - 1);
}

// Where one row's pixels and depths lie (depth null: no depth test).
struct RowTarget {
    uint32_t* color;
    uint32_t* depth;
};

RowTarget rowTarget(const SimpleSpan& span, int py) {
    const size_t rowStart = size_t(py) * size_t(span.rowWidth);
    return {reinterpret_cast<uint32_t*>(span.colorRow) + rowStart,
            span.depthRow ? span.depthRow + rowStart : nullptr};
}

// Pixels px .. px + kWidth - 1 of the row (px a multiple of kWidth), those in `covered` and in [x0, x1).
template <class L, CompareFunc DepthFunc>
[[gnu::always_inline]] inline void shadeGroup(const SimpleSpan& span, const RowConstants<L>& row,
                                              RowTarget target, int px, int x0, int x1,
                                              typename L::Mask covered) {
    const typename L::Int depthMask = L::setInt(int(kDepthMax));
    // All the group's words lie in the framebuffer row: plain loads and stores may touch them all.
    const bool plainAccess = px + L::kWidth <= span.rowWidth;
    const typename L::Mask inSpan = L::inRange(x0 - px, x1 - px);
    const typename L::Float x = L::add(L::set1(float(px)), L::laneOffsets());
    typename L::Mask write = L::both(inSpan, covered);
    if (target.depth) {
        const typename L::Int depth24 =
            toUnorm<L>(evaluate<L>(*span.depth, x, row.depthDadyY), L::set1(float(kDepthMax)));
        const typename L::Int storedWords = L::loadWords(target.depth + px, inSpan, plainAccess);
        write =
            L::both(write, L::template depthPasses<DepthFunc>(depth24, L::andInt(storedWords, depthMask)));
        if (L::none(write)) return;
        if (span.depthWrite) {
            const typename L::Int written = L::orInt(L::andNotInt(depthMask, storedWords), depth24);
            L::storeWhere(target.depth + px, written, storedWords, write, inSpan, plainAccess);
        }
    } else if (L::none(write)) {
        return;
    }
    L::storeColorsWhere(target.color + px, shadeColors<L>(span, x, row.invWDadyY, row.colorDadyY), write,
                        inSpan, plainAccess);
}

// Pixels [x0, x1) of row py (span.colorRow and span.depthRow point at that row).
template <class L, CompareFunc DepthFunc> void shadeSpan(const SimpleSpan& span, int py, int x0, int x1) {
    const RowConstants<L> row = rowConstants<L>(span, py);
    const RowTarget target{reinterpret_cast<uint32_t*>(span.colorRow), span.depthRow};
    const typename L::Mask everyLane = L::inRange(0, L::kWidth);
    for (int px = groupStart<L>(x0); px < x1; px += L::kWidth)
        shadeGroup<L, DepthFunc>(span, row, target, px, x0, x1, everyLane);
}

// The rows of `box` that `rows` owns, covered a group at a time by the edge functions' signs.
template <class L, CompareFunc DepthFunc>
void shadeSmallTriangle(const SimpleSpan& span, const SmallTriangleEdges& edges, const PixelBounds& box,
                        const RowSubset& rows) {
    const int firstGroup = groupStart<L>(box.x0);
    // Lane i of a row's first group is pixel firstGroup + i, up to kWidth - 1 pixels left of the box
    // (the caller's 32-bit bound allows for sixteen); these per-lane offsets are the same on every row.
    const typename L::Int laneFromX0 = L::addInt(L::laneIndices(), L::setInt(firstGroup - box.x0));
    typename L::Int laneOffset[3], groupStep[3];
    for (int e = 0; e < 3; ++e) {
        const typename L::Int stepX = L::setInt(edges.stepX[e]);
        laneOffset[e] = L::mulInt(stepX, laneFromX0);
        groupStep[e] = L::template shiftLeftInt<L::kWidthBits>(stepX);
    }
    rows.forEachOwnedRow(
        box.y0, box.y1, [&](int py) __attribute__((always_inline)) {
            typename L::Int edgeValue[3];
            for (int e = 0; e < 3; ++e) {
                const int32_t atRowStart = edges.atOrigin[e] + edges.stepY[e] * (py - box.y0);
                edgeValue[e] = L::addInt(L::setInt(atRowStart), laneOffset[e]);
            }
            // A small triangle's box has rows that cover no pixel centre: they skip the row's set-up.
            RowConstants<L> row;
            RowTarget target{};
            bool rowReady = false;
            for (int px = firstGroup; px < box.x1; px += L::kWidth) {
                // Covered where no edge value is negative: the sign bit of their bitwise or.
                const typename L::Mask covered =
                    L::notNegative(L::orInt(L::orInt(edgeValue[0], edgeValue[1]), edgeValue[2]));
                if (!L::none(covered)) {
                    if (!rowReady) {
                        row = rowConstants<L>(span, py);
                        target = rowTarget(span, py);
                        rowReady = true;
                    }
                    shadeGroup<L, DepthFunc>(span, row, target, px, box.x0, box.x1, covered);
                }
                for (int e = 0; e < 3; ++e)
                    edgeValue[e] = L::addInt(edgeValue[e], groupStep[e]);
            }
        });
}

} // namespace
} // namespace swgl::raster
