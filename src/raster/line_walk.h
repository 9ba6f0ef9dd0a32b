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

// The quad's edges in the walk's terms: the lower long side (stepMinor > 0), whose first covered pixel
// the walk follows, and the two end edges.
struct LineEdges {
    AxisEdge lowerSide;
    AxisEdge ends[2];
};

// None when the quad covers nothing.
inline std::optional<LineEdges> lineEdgesOf(const LineQuad& quad) {
    const auto alongAxes = [&quad](int i) {
        const EdgeFunction e = quadEdge(quad, i);
        return AxisEdge{e.c, quad.xMajor ? e.stepX : e.stepY, quad.xMajor ? e.stepY : e.stepX};
    };
    // Edges 0 and 2 run along the line, one each side (their steps across are opposite); 1 and 3 close
    // its ends and have no step across. Ends snapped to one major coordinate leave the sides flat too:
    // the end edges then lie on one line, one of them exclusive, and cover nothing.
    const AxisEdge side = alongAxes(0);
    if (side.stepMinor == 0) return std::nullopt;
    return LineEdges{side.stepMinor > 0 ? side : alongAxes(2), {alongAxes(1), alongAxes(3)}};
}

// A step's pixels are the quad's width of them from first.minor() on, where both end edges admit the
// step (insideEnds).
struct LineWalk {
    FirstCovered first;
    int64_t endValue[2], endStep[2];

    LineWalk(const LineEdges& edges, int64_t major)
        : first(edges.lowerSide, major), endValue{edges.ends[0].c + edges.ends[0].stepMajor * major,
                                                  edges.ends[1].c + edges.ends[1].stepMajor * major},
          endStep{edges.ends[0].stepMajor, edges.ends[1].stepMajor} {}
    bool insideEnds() const { return endValue[0] >= 0 && endValue[1] >= 0; }
    void nextMajor() {
        first.nextMajor();
        endValue[0] += endStep[0];
        endValue[1] += endStep[1];
    }
};

// The majors [begin, end) within [majorBegin, majorEnd) at which both end edges admit the step: each
// end edge's value is linear in the major, so it admits one run of them.
struct MajorRange {
    int64_t begin, end;
};
inline MajorRange liveMajors(const LineEdges& edges, int64_t majorBegin, int64_t majorEnd) {
    MajorRange live{majorBegin, majorEnd};
    for (const AxisEdge& end : edges.ends) {
        const int64_t value = end.c + end.stepMajor * majorBegin, step = end.stepMajor;
        if (step > 0 && value < 0) {
            live.begin = std::max(live.begin, majorBegin - floorDiv(value, step)); // ceil(-value / step)
        } else if (step < 0 && value >= 0) {
            live.end = std::min(live.end, majorBegin + floorDiv(value, -step) + 1);
        } else if (value < 0) {
            live.end = live.begin; // flat or falling from below zero: never admits a step
        }
    }
    return live;
}

} // namespace swgl::raster
