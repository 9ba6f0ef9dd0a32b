#include "geometry/pipeline.h"

#include "geometry/primitive_assembly.h"

#include <algorithm>
#include <vector>

namespace swgl::geometry {

namespace {

// A clipped triangle has at most 3 + one vertex per clip plane.
constexpr int kMaxClippedVertices = kMaxClippedTriangleVertices;

float clamp01(float value) { return std::clamp(value, 0.0f, 1.0f); }

// Per-vertex work: object space to clip space, clip codes, varyings.
void transformBatch(const VertexBatch& batch, const PipelineState& state, TransformedBatch& out) {
    const int count = batch.size();
    out.vertices.resize(count);
    out.clipCodes.resize(count);
    const bool needEyePos =
        state.clipPlanes.enabledUserPlanes != 0 && state.clipPlanes.userPlaneSpace == UserPlaneSpace::Eye;
    for (int i = 0; i < count; ++i) {
        ClipVertex& vertex = out.vertices[i];
        vertex.clipPos = state.modelviewProjection.transform(batch.objectPos[i]);
        vertex.eyePos = needEyePos ? state.modelview.transform(batch.objectPos[i]) : Vec4{};
        const Vec4& color = batch.color[i];
        // Vertex colours are clamped before interpolation (GL 1.5 section 2.14.6).
        vertex.varyings[kColorVarying + 0] = clamp01(color.x);
        vertex.varyings[kColorVarying + 1] = clamp01(color.y);
        vertex.varyings[kColorVarying + 2] = clamp01(color.z);
        vertex.varyings[kColorVarying + 3] = clamp01(color.w);
        const Vec4& texCoord = batch.texCoord[i];
        vertex.varyings[kTexCoordVarying + 0] = texCoord.x;
        vertex.varyings[kTexCoordVarying + 1] = texCoord.y;
        vertex.varyings[kTexCoordVarying + 2] = texCoord.z;
        vertex.varyings[kTexCoordVarying + 3] = texCoord.w;
        vertex.edgeFlag = true;
        out.clipCodes[i] = clipCodes(vertex, state.clipPlanes);
    }
}

// Receives assembled primitives and carries each through clipping, facing and rasterization.
class PrimitiveSink {
  public:
    PrimitiveSink(const TransformedBatch& batch, const PipelineState& state) : batch_(batch), state_(state) {}

    void point(int index) {
        if (batch_.clipCodes[index] != 0) return; // GL draws a point only when its vertex is inside
        raster::RasterVertex window = toWindow(batch_.vertices[index], state_.viewport, kVaryingCount);
        raster::drawPoint(state_.raster, state_.framebuffer, window);
    }

    void line(const AssembledLine& line) {
        uint32_t codeA = batch_.clipCodes[line.end[0]], codeB = batch_.clipCodes[line.end[1]];
        if (codeA & codeB) return;
        ClipVertex a = batch_.vertices[line.end[0]], b = batch_.vertices[line.end[1]];
        if ((codeA | codeB) && !clipLine(a, b, state_.clipPlanes, kVaryingCount)) return;
        drawWindowLine(toWindow(a, state_.viewport, kVaryingCount), toWindow(b, state_.viewport, kVaryingCount),
                       provokingVertex(line.provoking));
    }

    void triangle(const AssembledTriangle& triangle) {
        uint32_t codeOr = 0, codeAnd = ~0u;
        for (int corner : triangle.corner) {
            codeOr |= batch_.clipCodes[corner];
            codeAnd &= batch_.clipCodes[corner];
        }
        if (codeAnd) return;
        ClipVertex corners[3];
        for (int k = 0; k < 3; ++k) {
            corners[k] = batch_.vertices[triangle.corner[k]];
            corners[k].edgeFlag = (triangle.boundaryEdges >> k) & 1;
        }
        ClipVertex clipped[kMaxClippedVertices];
        int count = 3;
        const ClipVertex* polygon = corners;
        if (codeOr) {
            count = clipPolygon(corners, 3, state_.clipPlanes, kVaryingCount, clipped, kMaxClippedVertices);
            polygon = clipped;
        }
        if (count < 3) return;
        drawClippedPolygon(polygon, count, codeOr != 0, provokingVertex(triangle.provoking));
    }

  private:
    raster::RasterVertex provokingVertex(int index) const {
        // Only its varyings are used (flat shading), so a provoking vertex outside the view volume is fine.
        raster::RasterVertex vertex{};
        std::copy_n(batch_.vertices[index].varyings, kVaryingCount, vertex.varyings);
        return vertex;
    }

    void drawWindowLine(const raster::RasterVertex& a, const raster::RasterVertex& b,
                        const raster::RasterVertex& provoking) {
        raster::drawLine(state_.raster, state_.framebuffer, a, b, provoking);
    }

    bool isCulled(bool frontFacing) const {
        switch (state_.cullMode) {
        case CullMode::None: return false;
        case CullMode::Front: return frontFacing;
        case CullMode::Back: return !frontFacing;
        case CullMode::FrontAndBack: return true;
        }
        return false;
    }

    bool isFrontFacing(int64_t snappedArea) const { return (snappedArea > 0) == state_.frontFaceCCW; }

    void drawClippedPolygon(const ClipVertex* polygon, int count, bool clipped, const raster::RasterVertex& provoking) {
        raster::RasterVertex window[kMaxClippedVertices];
        for (int i = 0; i < count; ++i) window[i] = toWindow(polygon[i], state_.viewport, kVaryingCount);

        // Polygon mode and culling need one facing for the whole polygon: the sign of its total area.
        int64_t polygonArea = 0;
        for (int i = 1; i + 1 < count; ++i)
            polygonArea += raster::snappedTriangleArea(window[0], window[i], window[i + 1]);
        if (polygonArea == 0 && state_.frontMode == PolygonMode::Fill && state_.backMode == PolygonMode::Fill)
            return;
        bool front = isFrontFacing(polygonArea);
        if (isCulled(front)) return;
        PolygonMode mode = front ? state_.frontMode : state_.backMode;
        if (mode == PolygonMode::Point) {
            for (int i = 0; i < count; ++i)
                if (polygon[i].edgeFlag) raster::drawPoint(state_.raster, state_.framebuffer, window[i]);
            return;
        }
        if (mode == PolygonMode::Line) {
            for (int i = 0; i < count; ++i)
                if (polygon[i].edgeFlag) drawWindowLine(window[i], window[(i + 1) % count], provoking);
            return;
        }
        // Fill: each triangle with its own facing test, as llvmpipe's setup culls each triangle. An
        // unclipped triangle keeps its vertex order; a clipped polygon becomes gallium's fan
        // (v[i-1], v[i], v[0]).
        if (!clipped) {
            drawFilledTriangle(window[0], window[1], window[2], provoking);
            return;
        }
        for (int i = 2; i < count; ++i) drawFilledTriangle(window[i - 1], window[i], window[0], provoking);
    }

    void drawFilledTriangle(const raster::RasterVertex& a, const raster::RasterVertex& b,
                            const raster::RasterVertex& c, const raster::RasterVertex& provoking) {
        int64_t area = raster::snappedTriangleArea(a, b, c);
        if (area == 0 || isCulled(isFrontFacing(area))) return;
        raster::drawTriangle(state_.raster, state_.framebuffer, a, b, c, provoking);
    }

    const TransformedBatch& batch_;
    const PipelineState& state_;
};

} // namespace

void drawBatch(PrimitiveType type, const VertexBatch& batch, const PipelineState& state, TransformedBatch& scratch) {
    transformBatch(batch, state, scratch);
    PrimitiveSink sink(scratch, state);
    assemblePrimitives(type, batch.size(), batch.edgeFlag.data(), sink);
}

} // namespace swgl::geometry
