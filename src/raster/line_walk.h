#pragma once
// The walk along a line's parallelogram (line_quad.h), one major-axis step at a time: the lower long
// edge's first covered pixel, followed by additions, and the two end edges' values. Shared by the
// scalar walk (line.cpp) and the eight-wide one (line_avx2.cpp).

#include "raster/edge.h"
#include "raster/line_quad.h"

#include <algorithm>
#include <cstdint>
#include <optional>

namespace swgl::raster {

// An edge of the quad in the walk's terms: value = c + stepMajor * major + stepMinor * minor.
struct AxisEdge {
    int64_t c, stepMajor, stepMinor;
};

// The first minor index an edge with stepMinor > 0 covers, followed from one major step to the next.
// A long edge moves at most one pixel across per step unless snapping tilted a near-diagonal past
// 45 degrees: that step is taken without a branch (the way it goes changes from step to step, which
// branches would mispredict), and the loops catch the rest.
class FirstCovered {
  public:
    FirstCovered(const AxisEdge& edge, int64_t major) : edge_(edge) {
        const int64_t atMinorZero = edge.c + edge.stepMajor * major;
        minor_ = -floorDiv(atMinorZero, edge.stepMinor);
        value_ = atMinorZero + edge.stepMinor * minor_; // in [0, stepMinor)
    }
    void nextMajor() {
        value_ += edge_.stepMajor;
        const int64_t across = int64_t(value_ >= edge_.stepMinor) - int64_t(value_ < 0);
        value_ -= across * edge_.stepMinor;
        minor_ -= across;
        for (; value_ < 0; ++minor_)
            value_ += edge_.stepMinor;
        for (; value_ >= edge_.stepMinor; --minor_)
            value_ -= edge_.stepMinor;
    }
    int64_t minor() const { return minor_; }
    // The edge's value at (major, minor()), in [0, stepMinor).
    int64_t value() const { return value_; }
    const AxisEdge& edge() const { return edge_; }

  private:
    AxisEdge edge_;
    int64_t minor_, value_;
};

// A step's pixels are the quad's width of them from first.minor() on, where both end edges admit the
// step (insideEnds).
struct LineWalk {
    FirstCovered first;
    int64_t endValue[2], endStep[2];

    bool insideEnds() const { return endValue[0] >= 0 && endValue[1] >= 0; }
    void nextMajor() {
        first.nextMajor();
        endValue[0] += endStep[0];
        endValue[1] += endStep[1];
    }
};

// The walk at major coordinate `major` (y-down indices; major is x for an x-major quad); none when the
// quad covers nothing.
inline std::optional<LineWalk> startLineWalk(const LineQuad& quad, int64_t major) {
    const auto alongAxes = [&quad](int i) {
        const EdgeFunction e = quadEdge(quad, i);
        return AxisEdge{e.c, quad.xMajor ? e.stepX : e.stepY, quad.xMajor ? e.stepY : e.stepX};
    };
    // Edges 0 and 2 run along the line, one each side (their steps across are opposite); 1 and 3 close
    // its ends and have no step across. Ends snapped to one major coordinate leave the sides flat too:
    // the end edges then lie on one line, one of them exclusive, and cover nothing.
    const AxisEdge side = alongAxes(0);
    if (side.stepMinor == 0) return std::nullopt;
    const AxisEdge end0 = alongAxes(1), end1 = alongAxes(3);
    // The lower side's first covered pixel, and the quad's width from there.
    return LineWalk{FirstCovered(side.stepMinor > 0 ? side : alongAxes(2), major),
                    {end0.c + end0.stepMajor * major, end1.c + end1.stepMajor * major},
                    {end0.stepMajor, end1.stepMajor}};
}

// The majors [begin, end) within [majorBegin, majorEnd) at which both end edges admit the step, `walk`
// being at majorBegin: each end edge's value is linear in the major, so it admits one run of them.
struct MajorRange {
    int64_t begin, end;
};
inline MajorRange liveMajors(const LineWalk& walk, int64_t majorBegin, int64_t majorEnd) {
    MajorRange live{majorBegin, majorEnd};
    for (int e = 0; e < 2; ++e) {
        const int64_t value = walk.endValue[e], step = walk.endStep[e];
        if (step > 0 && value < 0) {
            live.begin = std::max(live.begin, majorBegin + (-value + step - 1) / step);
        } else if (step < 0 && value >= 0) {
            live.end = std::min(live.end, majorBegin + value / -step + 1);
        } else if (value < 0) {
            live.end = live.begin; // flat or falling from below zero: never admits a step
        }
    }
    return live;
}

} // namespace swgl::raster
