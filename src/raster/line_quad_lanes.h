#pragma once
// makeLineQuad's steps (line_quad.cpp) in lanes, a line each, written once over a lane policy F:
// line_quad.cpp instantiates them with four SSE2 lanes, line_avx2.cpp with eight AVX2 lanes. Masks
// are lanes of all ones, F::select is a bitwise select as makeLineQuad's pick, and every float
// operation is the one makeLineQuad does, in its order, so every width gives the same quads. Include
// only from a file built for F's instruction set; everything here has internal linkage.
//
// F provides: Floats, Ints, kWidth; set1, add, sub, mul, div, less, lessEqual, greater, greaterEqual,
// equal, bitAnd, bitOr, bitXor, andNot (andNot(a, b) = ~a & b), floor, snapHalfAway (std::round(value *
// 256) to Ints), asInts, selectInts; loadPoints (the x and y of kWidth points); storeInts.

#include "raster/line_quad.h"

namespace swgl::raster {
namespace {

template <class F> struct QuadLanes {
    using Floats = typename F::Floats;
    using Ints = typename F::Ints;

    static Floats allSet() { return F::equal(F::set1(0.0f), F::set1(0.0f)); }
    static Floats none() { return F::set1(0.0f); }
    static Floats select(Floats mask, Floats whenSet, Floats otherwise) {
        return F::bitOr(F::bitAnd(mask, whenSet), F::andNot(mask, otherwise));
    }
    static Floats negate(Floats value) { return F::bitXor(value, F::set1(-0.0f)); }
    static Floats absolute(Floats value) { return F::andNot(F::set1(-0.0f), value); }
    static Floats nonNegative(Floats value) { return F::greaterEqual(value, F::set1(0.0f)); }
    // a == b for masks: not (a xor b).
    static Floats same(Floats a, Floats b) { return F::andNot(F::bitXor(a, b), allSet()); }
    static Floats invert(Floats mask) { return F::andNot(mask, allSet()); }

    struct EndPoint {
        Floats along, across, fracAcross;
    };

    // endLightsPixel (line_quad.cpp) in lanes.
    static Floats endLightsPixels(const EndPoint& p, Floats majorDelta, Floats minorDelta, Floats slope,
                                  Floats xMajor, bool first) {
        const Floats insideDiamond = F::less(F::add(absolute(p.along), absolute(p.across)), F::set1(0.5f));
        const Floats pointsBackwards =
            select(xMajor, same(nonNegative(p.along), nonNegative(negate(majorDelta))),
                   same(nonNegative(negate(p.along)), nonNegative(majorDelta)));
        const Floats acrossAgrees =
            select(xMajor, same(nonNegative(negate(p.across)), nonNegative(minorDelta)),
                   same(nonNegative(p.across), nonNegative(negate(minorDelta))));
        const Floats intersect = F::add(p.fracAcross, F::mul(p.along, slope));
        const Floats admitsZero = first ? none() : invert(xMajor);
        const Floats zero = F::set1(0.0f);
        const Floats crosses =
            F::bitAnd(F::less(intersect, F::set1(1.0f)),
                      select(admitsZero, F::greaterEqual(intersect, zero), F::greater(intersect, zero)));
        const Floats decided = first ? F::andNot(pointsBackwards, F::bitOr(invert(acrossAgrees), crosses))
                                     : F::bitAnd(pointsBackwards, F::bitOr(acrossAgrees, crosses));
        return select(insideDiamond, first ? allSet() : none(), decided);
    }

    // The quads of lines a[k] to b[k], k < kWidth, into lanes `first` .. first + kWidth - 1 of `out`.
    static void make(const YDownPoint* a, const YDownPoint* b, int first, LineQuadLanes& out) {
        Floats ax, ay, bx, by;
        F::loadPoints(a, ax, ay);
        F::loadPoints(b, bx, by);
        const Floats xMajor = F::greaterEqual(absolute(F::sub(ax, bx)), absolute(F::sub(ay, by)));
        Floats aMajor = select(xMajor, ax, ay), aMinor = select(xMajor, ay, ax);
        Floats bMajor = select(xMajor, bx, by), bMinor = select(xMajor, by, bx);
        const Floats majorDelta = F::sub(aMajor, bMajor), minorDelta = F::sub(aMinor, bMinor);
        const Floats slope = F::div(minorDelta, majorDelta);
        const Floats half = F::set1(0.5f), zero = F::set1(0.0f);
        const Floats aMinorFraction = F::sub(aMinor, F::floor(aMinor));
        const Floats bMinorFraction = F::sub(bMinor, F::floor(bMinor));
        const EndPoint start{F::sub(F::sub(aMajor, F::floor(aMajor)), half), F::sub(aMinorFraction, half),
                             aMinorFraction};
        EndPoint end{F::sub(F::sub(bMajor, F::floor(bMajor)), half), F::sub(bMinorFraction, half),
                     bMinorFraction};
        end.across = select(F::bitAnd(F::equal(end.across, F::set1(-0.5f)), F::less(minorDelta, zero)), half,
                            end.across);
        const Floats drawStart = endLightsPixels(start, majorDelta, minorDelta, slope, xMajor, true);
        const Floats drawEnd = endLightsPixels(end, majorDelta, minorDelta, slope, xMajor, false);

        const Floats increasing = F::less(majorDelta, zero);
        const auto reaches = [&](Floats along, bool startEnd) {
            const Floats forward = startEnd ? increasing : invert(increasing);
            return select(xMajor, select(forward, F::lessEqual(along, zero), F::greater(along, zero)),
                          select(forward, F::less(along, zero), F::greaterEqual(along, zero)));
        };
        const Floats towardsFarSide = select(increasing, F::set1(-0.5f), half);
        const auto shiftWhere = [&](Floats moves, Floats along) {
            return select(moves, F::add(negate(along), towardsFarSide), zero);
        };
        const Floats startShift = shiftWhere(F::bitXor(reaches(start.along, true), drawStart), start.along);
        const Floats endShift = shiftWhere(F::bitXor(reaches(end.along, false), drawEnd), end.along);
        aMajor = F::add(aMajor, startShift);
        aMinor = F::add(aMinor, F::mul(startShift, slope));
        bMajor = F::add(bMajor, endShift);
        bMinor = F::add(bMinor, F::mul(endShift, slope));
        const Ints aMajorFixed = F::snapHalfAway(F::sub(aMajor, half));
        const Ints aMinorFixed = F::snapHalfAway(F::sub(aMinor, half));
        const Ints bMajorFixed = F::snapHalfAway(F::sub(bMajor, half));
        const Ints bMinorFixed = F::snapHalfAway(F::sub(bMinor, half));
        // llvmpipe orders the corners from the right-hand (x-major) or upper (y-major) end.
        const Ints swapEnds =
            F::asInts(select(xMajor, F::less(majorDelta, zero), F::greater(majorDelta, zero)));
        F::storeInts(out.firstMajor + first, F::selectInts(swapEnds, bMajorFixed, aMajorFixed));
        F::storeInts(out.lastMajor + first, F::selectInts(swapEnds, aMajorFixed, bMajorFixed));
        F::storeInts(out.firstMinor + first, F::selectInts(swapEnds, bMinorFixed, aMinorFixed));
        F::storeInts(out.lastMinor + first, F::selectInts(swapEnds, aMinorFixed, bMinorFixed));
        F::storeInts(out.xMajor + first, F::asInts(xMajor));
    }
};

} // namespace
} // namespace swgl::raster
