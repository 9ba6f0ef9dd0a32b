#pragma once
// The geometry stage after the context has validated its state: object-space vertices in, pixels out.
// transform -> clip codes -> primitive assembly -> clip -> viewport -> facing/culling -> polygon mode ->
// rasterizer. See README.md in this folder.

#include "geometry/clip.h"
#include "geometry/vertex_batch.h"
#include "geometry/viewport.h"
#include "math/mat4.h"
#include "raster/raster.h"

#include <cstdint>
#include <vector>

namespace swgl::geometry {

// Values equal to GL_POINTS .. GL_POLYGON, so a validated GLenum converts with a static_cast.
enum class PrimitiveType : uint8_t {
    Points,
    Lines,
    LineLoop,
    LineStrip,
    Triangles,
    TriangleStrip,
    TriangleFan,
    Quads,
    QuadStrip,
    Polygon
};

enum class PolygonMode : uint8_t { Point, Line, Fill };
enum class CullMode : uint8_t { None, Front, Back, FrontAndBack };

// Where each attribute lives among the varyings handed to the rasterizer.
constexpr int kColorVarying = 0;    // RGBA, clamped to [0, 1]
constexpr int kTexCoordVarying = 4; // STRQ
constexpr int kVaryingCount = 8;

struct PipelineState {
    Mat4 modelview;
    Mat4 modelviewProjection; // projection * modelview, computed once per validate
    ClipPlanes clipPlanes;
    Viewport viewport;
    CullMode cullMode = CullMode::None;
    bool frontFaceCCW = true;
    PolygonMode frontMode = PolygonMode::Fill;
    PolygonMode backMode = PolygonMode::Fill;
    raster::RasterState raster;
    raster::FramebufferView framebuffer;
};

// Per-vertex results of one draw; owned by the caller and reused so draws do not reallocate.
struct TransformedBatch {
    std::vector<ClipVertex> vertices;
    std::vector<uint32_t> clipCodes;
};

// Draws `batch` as primitives of `type` (incomplete trailing primitives are ignored, GL 1.5 section 2.6.1).
void drawBatch(PrimitiveType type, const VertexBatch& batch, const PipelineState& state, TransformedBatch& scratch);

} // namespace swgl::geometry
