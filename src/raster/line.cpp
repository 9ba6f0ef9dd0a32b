// Lines (GL 1.5 sections 3.4.1 and 3.4.2): llvmpipe's parallelogram (line_quad.h), walked along the
// line one major-axis step (a column of an x-major line, a row of a y-major one) at a time. Each
// step's pixels are the line's width of them from the lower long edge, which is followed from step to
// step by additions, so no pixel needs a division. Varyings are interpolated along the major axis,
// perspective-correct through 1/w when asked, depth linearly: every pixel of a step shares them, and
// they are computed once per step.

#include "raster/compare.h"
#include "raster/edge.h"
#include "raster/fixed_point.h"
#include "raster/fragment_ops.h"
#include "raster/line_eight_wide.h"
#include "raster/line_quad.h"
#include "raster/line_steps.h"
#include "raster/line_stipple.h"
#include "raster/line_walk.h"
#include "raster/raster.h"
#include "raster/simple_span.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

namespace swgl::raster {

namespace {

// The pixels of `quad` inside the pixel box [majorBegin, majorEnd) x [minorBegin, minorEnd) (y-down
// indices; major is x for an x-major quad): visit(major, minorBegin, minorEnd) for each step that
// covers any, in order of increasing major.
template <class Visit>
void walkLineQuad(const LineQuad& quad, int64_t majorBegin, int64_t majorEnd, int64_t minorBegin,
                  int64_t minorEnd, Visit&& visit) {
    if (majorBegin >= majorEnd || minorBegin >= minorEnd) return;
    const std::optional<LineEdges> edges = lineEdgesOf(quad);
    if (!edges) return;
    LineWalk walk(*edges, majorBegin);
    for (int64_t major = majorBegin;;) {
        if (walk.insideEnds()) {
            const int64_t from = std::max(minorBegin, walk.first.minor());
            const int64_t to = std::min(minorEnd, walk.first.minor() + quad.width);
            if (from < to) visit(major, from, to);
        }
        if (++major == majorEnd) break;
        walk.nextMajor();
    }
}

// rows.owns() for rows met mostly in order: one division per band rather than per row.
class OwnedRows {
  public:
    explicit OwnedRows(const RowSubset& rows) : rows_(rows) {}
    bool owns(int y) {
        const int band = y >> rows_.bandShift;
        if (band != band_) {
            band_ = band;
            owned_ = rows_.owns(y);
        }
        return owned_;
    }

  private:
    const RowSubset& rows_;
    int band_ = INT_MIN;
    bool owned_ = false;
};

// The line's parameter at the pixel centres of one major-axis coordinate, and the depth there.
struct LineParameter {
    const RasterVertex& v0;
    const RasterVertex& v1;
    bool xMajor; // t follows x (else y), decided from the window coordinates as llvmpipe's setup does
    float majorStart, majorDelta;
    float depthStart, depthDelta;

    LineParameter(const RasterVertex& a, const RasterVertex& b)
        : v0(a), v1(b), xMajor(std::fabs(b.x - a.x) >= std::fabs(b.y - a.y)), majorStart(xMajor ? a.x : a.y),
          majorDelta(xMajor ? b.x - a.x : b.y - a.y), depthStart(a.z), depthDelta(b.z - a.z) {}
    float at(int key) const { return lineParameterAt(key, majorStart, majorDelta); }
    uint32_t depthAt(float t) const { return depthToUnorm24(depthStart + depthDelta * t); }
};

// The two line writers below share one interface: step(key) before the pixels of each major-axis
// step (key: that step's x for an x-major line, y for a y-major one), then pixel(x, y) for each.

// Every fragment operation, through writeFragment: the fallback for any state.
class GenericLinePixels {
  public:
    GenericLinePixels(const RasterState& state, const FramebufferView& fb, const LineParameter& line,
                      const RasterVertex& provoking)
        : state_(state), fb_(fb), line_(line), earlyDepth_(earlyDepthTest(state, fb)),
          count_(std::clamp(std::max(state.numVaryings, state.colorVarying + 4), 0, kMaxVaryings)),
          provoking_(provoking), interpolates_(!state.flatShading || state.shading.enabled) {
        // Flat shading takes the colours from the provoking vertex; texture coordinates and the fog
        // distance are still interpolated where they are read (GL 1.5 section 2.14.7).
        fragment_.varyings = interpolates_ ? interpolated_ : provoking.varyings;
        fragment_.depthTestPassed = earlyDepth_;
    }
    void step(int key) {
        t_ = line_.at(key);
        fragment_.depth24 = line_.depthAt(t_);
        interpolatedAtStep_ = false;
    }
    void pixel(int x, int y) {
        fragment_.x = x;
        fragment_.y = y;
        // Hidden fragments skip interpolation when the order of operations allows it (as triangles do).
        if (earlyDepth_ && !depthTestPasses(state_, fb_, x, y, fragment_.depth24)) return;
        if (interpolates_ && !interpolatedAtStep_) {
            interpolateLine(state_.perspectiveCorrect, line_.v0.invW, line_.v1.invW, line_.v0.varyings,
                            line_.v1.varyings, t_, count_, interpolated_);
            if (state_.flatShading)
                useProvokingColors(state_.colorVarying, state_.shading.secondaryVarying, provoking_.varyings,
                                   interpolated_);
            interpolatedAtStep_ = true;
        }
        writeFragment(state_, fb_, fragment_);
    }

  private:
    const RasterState& state_;
    const FramebufferView& fb_;
    const LineParameter& line_;
    bool earlyDepth_;
    int count_;
    const RasterVertex& provoking_;
    bool interpolates_;
    Fragment fragment_;
    float interpolated_[kMaxVaryings];
    float t_ = 0.0f;
    bool interpolatedAtStep_ = false;
};

// isSimpleFragmentPath's state: the depth test and a plain colour write, each pixel's bytes exactly as
// writeFragment would store them. What it reads is copied in, so that the compiler may keep it in
// registers across the pixel loop.
class SimpleLinePixels {
  public:
    SimpleLinePixels(const RasterState& state, const SimpleLineTarget& target, const LineParameter& line,
                     const RasterVertex& provoking)
        : line_(line), color_(target.color), depth_(target.depth), rowWidth_(size_t(target.rowWidth)),
          depthFunc_(target.depthFunc), depthWrite_(target.depthWrite), flat_(target.flat),
          perspective_(target.perspective), invW0_(line.v0.invW), invW1_(line.v1.invW) {
        std::memcpy(color0_, line.v0.varyings + state.colorVarying, sizeof(color0_));
        std::memcpy(color1_, line.v1.varyings + state.colorVarying, sizeof(color1_));
        if (flat_)
            for (int channel = 0; channel < 4; ++channel)
                bytes_[channel] = floatToUnorm8(provoking.varyings[state.colorVarying + channel]);
    }
    void step(int key) {
        t_ = line_.at(key);
        depth24_ = line_.depthAt(t_);
        colorAtStep_ = flat_;
    }
    void pixel(int x, int y) {
        const size_t index = size_t(y) * rowWidth_ + size_t(x);
        if (depth_) {
            const uint32_t stored = depth_[index];
            if (!compareUnsigned(depthFunc_, depth24_, stored & kDepthMax)) return;
            if (depthWrite_) depth_[index] = (stored & ~kDepthMax) | depth24_;
        }
        if (!colorAtStep_) {
            lineColorBytes(perspective_, invW0_, invW1_, color0_, color1_, t_, bytes_);
            colorAtStep_ = true;
        }
        std::memcpy(color_ + index * 4, bytes_, 4);
    }

  private:
    const LineParameter line_;
    uint8_t* color_;
    uint32_t* depth_;
    size_t rowWidth_;
    CompareFunc depthFunc_;
    bool depthWrite_, flat_, perspective_;
    float invW0_, invW1_, color0_[4], color1_[4];
    uint8_t bytes_[4] = {};
    float t_ = 0.0f;
    uint32_t depth24_ = 0;
    bool colorAtStep_ = false;
};

// Hands each covered pixel in the box (y-down rows [rowDown0, rowDown1), columns [x0, x1)) of the
// rows `rows` owns to pixels.pixel(x, y), y in GL's upward rows, each step's after pixels.step(key).
template <class Pixels>
void shadeLineQuad(const LineQuad& quad, int64_t x0, int64_t x1, int64_t rowDown0, int64_t rowDown1,
                   int height, const RowSubset& rows, Pixels& pixels) {
    OwnedRows owned(rows);
    if (quad.xMajor) {
        walkLineQuad(quad, x0, x1, rowDown0, rowDown1, [&](int64_t x, int64_t rowFrom, int64_t rowTo) {
            pixels.step(int(x));
            for (int64_t rowDown = rowFrom; rowDown < rowTo; ++rowDown) {
                const int y = int(height - 1 - rowDown);
                if (owned.owns(y)) pixels.pixel(int(x), y);
            }
        });
    } else {
        walkLineQuad(quad, rowDown0, rowDown1, x0, x1, [&](int64_t rowDown, int64_t xFrom, int64_t xTo) {
            const int y = int(height - 1 - rowDown);
            if (!owned.owns(y)) return;
            pixels.step(y);
            for (int64_t x = xFrom; x < xTo; ++x)
                pixels.pixel(int(x), y);
        });
    }
}

// A thin line's parameter, depth and colour for the eight-wide path (line_eight_wide.h).
void setShading(const RasterState& state, const SimpleLineTarget& target, const LineParameter& parameter,
                const RasterVertex& provoking, ThinLine& line) {
    line.target = &target;
    line.majorStart = parameter.majorStart;
    line.majorDelta = parameter.majorDelta;
    line.depthStart = parameter.depthStart;
    line.depthDelta = parameter.depthDelta;
    line.invW0 = parameter.v0.invW;
    line.invW1 = parameter.v1.invW;
    std::memcpy(line.color0, parameter.v0.varyings + state.colorVarying, sizeof(line.color0));
    std::memcpy(line.color1, parameter.v1.varyings + state.colorVarying, sizeof(line.color1));
    if (target.flat)
        for (int channel = 0; channel < 4; ++channel)
            line.flatColor[channel] = floatToUnorm8(provoking.varyings[state.colorVarying + channel]);
}

// The eight-wide path for a line one pixel wide; false when it leaves the line to the scalar walk.
struct PixelBox {
    int64_t x0, x1, rowDown0, rowDown1;
};
bool drawThinLine(const RasterState& state, const SimpleLineTarget& target, const LineParameter& parameter,
                  const RasterVertex& provoking, const LineQuad& quad, const PixelBox& box,
                  const RowSubset& rows) {
    ThinLine line;
    line.xMajor = quad.xMajor;
    line.majorBegin = quad.xMajor ? box.x0 : box.rowDown0;
    line.majorEnd = quad.xMajor ? box.x1 : box.rowDown1;
    line.minorBegin = quad.xMajor ? box.rowDown0 : box.x0;
    line.minorEnd = quad.xMajor ? box.rowDown1 : box.x1;
    if (line.majorBegin >= line.majorEnd || line.minorBegin >= line.minorEnd) return true;
    const std::optional<LineEdges> edges = lineEdgesOf(quad);
    if (!edges) return true;
    setShading(state, target, parameter, provoking, line);
    return drawThinLineEightWide(line, *edges, rows);
}

} // namespace

void drawLine(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
              const RasterVertex& v1, const RasterVertex& provoking) {
    int stippleCounter = 0;
    drawLine(state, fb, v0, v1, provoking, &stippleCounter);
}

LineTarget lineTargetOf(const RasterState& state, const FramebufferView& fb) {
    LineTarget target;
    target.widthInPixels = lineWidthInPixels(state.lineWidth);
    target.clip = scissorBounds(state, fb);
    target.colorUsable = state.colorVarying >= 0 && state.colorVarying <= kMaxVaryings - 4;
    target.simple = isSimpleFragmentPath(state, fb);
    target.thin = target.simple && target.widthInPixels == 1 && hasEightWidePath();
    target.pixels.color = fb.color;
    target.pixels.depth = state.depthTest ? fb.depth : nullptr;
    target.pixels.rowWidth = fb.width;
    target.pixels.height = fb.height;
    target.pixels.depthFunc = state.depthFunc;
    target.pixels.depthWrite = state.depthWrite;
    target.pixels.flat = state.flatShading;
    target.pixels.perspective = state.perspectiveCorrect;
    return target;
}

void drawSolidLine(const RasterState& state, const FramebufferView& fb, const RasterVertex& v0,
                   const RasterVertex& v1, const RasterVertex& provoking, const RowSubset& rows) {
    drawSolidLine(state, fb, lineTargetOf(state, fb), v0, v1, provoking, rows);
}

namespace {

// Whether a solid line has pixels to draw on the rows `rows` owns: usable ends that differ, a colour
// in range, and (with several workers) a row of this worker's within its reach.
bool solidLineWanted(const LineTarget& target, const RasterVertex& v0, const RasterVertex& v1,
                     const RowSubset& rows) {
    if (!isUsableCoordinate(v0.x) || !isUsableCoordinate(v0.y) || !isUsableCoordinate(v1.x) ||
        !isUsableCoordinate(v1.y)) {
        return false;
    }
    if (!target.colorUsable) return false;
    if (v1.x - v0.x == 0.0f && v1.y - v0.y == 0.0f) return false;
    if (rows.workerCount > 1) {
        // A line on none of this worker's rows costs it no setup. Its pixels lie within half its width
        // of the ends across them, the ends move up to a pixel along it, and snapping adds less.
        const float reach = float(target.widthInPixels) / 2 + 2;
        const int yBegin = std::max(0, int(std::min(v0.y, v1.y) - reach));
        const int yEnd = std::max(0, int(std::max(v0.y, v1.y) + reach) + 1);
        if (!rows.intersects(yBegin, yEnd)) return false;
    }
    return true;
}

YDownPoint yDown(const FramebufferView& fb, const RasterVertex& v) {
    return {v.x, float(fb.height) - v.y};
}

// The pixels of a wanted line's quad.
void drawSolidLineQuad(const RasterState& state, const FramebufferView& fb, const LineTarget& target,
                       const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& provoking,
                       const LineQuad& quad, const RowSubset& rows) {
    // Pixel bounds as llvmpipe computes them (y down): centres at or right of/below the corners'
    // minimum, the y bound one sub-pixel further for the bottom-edge rule. Shifts round towards minus
    // infinity (C++20).
    const int64_t minX = *std::min_element(quad.x, quad.x + 4), maxX = *std::max_element(quad.x, quad.x + 4);
    const int64_t minY = *std::min_element(quad.y, quad.y + 4), maxY = *std::max_element(quad.y, quad.y + 4);
    const PixelBounds& clip = target.clip;
    const int64_t x0 = std::max<int64_t>(clip.x0, (minX + kSubpixelOne - 1) >> kSubpixelBits);
    const int64_t x1 = std::min<int64_t>(clip.x1, (maxX + kSubpixelOne - 1) >> kSubpixelBits);
    const int64_t rowDown0 = std::max<int64_t>(fb.height - clip.y1, (minY + kSubpixelOne) >> kSubpixelBits);
    const int64_t rowDown1 = std::min<int64_t>(fb.height - clip.y0, (maxY + kSubpixelOne) >> kSubpixelBits);

    const LineParameter line(v0, v1);
    if (target.thin &&
        drawThinLine(state, target.pixels, line, provoking, quad, {x0, x1, rowDown0, rowDown1}, rows))
        return;
    if (target.simple) {
        SimpleLinePixels pixels(state, target.pixels, line, provoking);
        shadeLineQuad(quad, x0, x1, rowDown0, rowDown1, fb.height, rows, pixels);
    } else {
        GenericLinePixels pixels(state, fb, line, provoking);
        shadeLineQuad(quad, x0, x1, rowDown0, rowDown1, fb.height, rows, pixels);
    }
}

} // namespace

void drawSolidLine(const RasterState& state, const FramebufferView& fb, const LineTarget& target,
                   const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& provoking,
                   const RowSubset& rows) {
    if (!solidLineWanted(target, v0, v1, rows)) return;
    const LineQuad quad = makeLineQuad(yDown(fb, v0), yDown(fb, v1), target.widthInPixels);
    drawSolidLineQuad(state, fb, target, v0, v1, provoking, quad, rows);
}

void drawSolidLines(const RasterState& state, const FramebufferView& fb, const LineTarget& target,
                    const SolidLine* lines, int count, const RowSubset& rows) {
    for (; count > kLineLanes; lines += kLineLanes, count -= kLineLanes)
        drawSolidLines(state, fb, target, lines, kLineLanes, rows);
    // The wanted ones' quads made together (makeLineQuads), then their pixels in order.
    const SolidLine* wanted[kLineLanes];
    YDownPoint a[kLineLanes], b[kLineLanes];
    int wantedCount = 0;
    for (int k = 0; k < count; ++k) {
        const SolidLine& line = lines[k];
        if (!solidLineWanted(target, *line.v0, *line.v1, rows)) continue;
        wanted[wantedCount] = &line;
        a[wantedCount] = yDown(fb, *line.v0);
        b[wantedCount] = yDown(fb, *line.v1);
        ++wantedCount;
    }
    if (wantedCount == 0) return;
    for (int k = wantedCount; k < kLineLanes; ++k) { // idle lanes repeat a wanted line
        a[k] = a[0];
        b[k] = b[0];
    }
    LineQuadLanes quads;
    makeLineQuads(a, b, target.widthInPixels, quads);
    // One pixel wide: the walks set up in lanes too, each line then drawn in order.
    ThinLine thin[kLineLanes];
    ThinLineStart starts[kLineLanes];
    const int setUp = target.thin ? setUpThinLines(quads, target.clip, fb.height, thin, starts) : 0;
    for (int k = 0; k < wantedCount; ++k) {
        const SolidLine& line = *wanted[k];
        if ((setUp >> k) & 1) {
            setShading(state, target.pixels, LineParameter(*line.v0, *line.v1), *line.provoking, thin[k]);
            if (drawThinLineFrom(thin[k], starts[k], rows)) continue;
        }
        drawSolidLineQuad(state, fb, target, *line.v0, *line.v1, *line.provoking, quads.quad(k), rows);
    }
}

} // namespace swgl::raster
