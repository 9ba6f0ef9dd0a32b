#pragma once
// The geometry stage after the context has validated its state: object-space vertices in, pixels out.
// transform -> clip codes -> primitive assembly -> clip -> viewport -> facing/culling -> polygon mode ->
// rasterizer. See README.md in this folder.

#include "geometry/clip.h"
#include "geometry/primitive_recorder.h"
#include "geometry/texgen.h"
#include "geometry/vertex_batch.h"
#include "geometry/viewport.h"
#include "lighting/lighting_model.h"
#include "lighting/per_pixel_lighting.h"
#include "math/mat4.h"
#include "raster/parallel_raster.h"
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

// Where each attribute lives among the varyings. The rasterizer interpolates a prefix of them; the
// back-face colours are only carried through clipping, until facing picks front or back.
constexpr int kColorVarying = 0;          // RGBA primary colour (front), clamped to [0, 1]
constexpr int kTexCoordVarying = 4;       // STRQ
constexpr int kSecondaryColorVarying = 8; // RGB(A) specular colour (front), or unlit GL_COLOR_SUM's
constexpr int kFogDistanceVarying = 12;   // |z_eye| or |fog coordinate|, the distance fog uses
constexpr int kBackColorVarying = 13;     // two-sided lighting: the back face's primary colour
constexpr int kBackSecondaryVarying = 17; // ... and its secondary colour
constexpr int kEyePositionVarying = 21;   // per-pixel lighting: eye-space position (xyz)
constexpr int kEyeNormalVarying = 24;     // ... eye-space normal (xyz)
constexpr int kBackFaceVarying = 27;      // ... 1 on back faces lit with the back material
constexpr int kRasterVaryingCount = 13;   // what the rasterizer needs without per-pixel lighting
constexpr int kVaryingCount = 28;         // everything

// The vertex lighting stage as validate() derived it.
struct VertexLighting {
    bool enabled = false;
    bool perPixel = false; // GL_PHONG_WIN: lighting is evaluated per fragment instead
    lighting::PreparedLighting prepared;
    lighting::ReferenceLighting referencePrepared; // the same in double, read in the reference mode
    lighting::Material material[2];                // front, back, as current when the batch began
    Mat4 normalMatrix;                             // inverse transpose of the modelview (upper 3x3 used)
    bool normalize = false;
    bool rescaleNormal = false;
    float rescaleFactor = 1.0f;
};

// GL 1.4 point sizes per vertex (GL 1.5 section 3.3), as Mesa's fixed-function vertex program
// computes them: size / sqrt(a + b d + c d^2) with d = |z_eye|, then max with minSize, min with
// maxSize. Only where the attenuation is not (1, 0, 0); else raster.pointSize holds the one size.
struct PointSizing {
    bool attenuated = false;
    float attenuation[3] = {1, 0, 0};
    float size = 1, minSize = 1, maxSize = 255;
};

struct PipelineState {
    Mat4 modelview;
    Mat4 modelviewProjection; // projection * modelview, computed once per validate
    Mat4 projection;          // read by the reference mode, which applies modelview and projection in turn
    // The reference accuracy mode (SWGL_ACCURACY=reference): the vertex stage (transforms, normals,
    // lighting) and per-pixel lighting in double, rounded to float once per result.
    bool referenceArithmetic = false;
    ClipPlanes clipPlanes;
    Viewport viewport;
    CullMode cullMode = CullMode::None;
    bool frontFaceCCW = true;
    PolygonMode frontMode = PolygonMode::Fill;
    PolygonMode backMode = PolygonMode::Fill;
    raster::RasterState raster;
    raster::FramebufferView framebuffer;

    VertexLighting lighting;
    lighting::PerPixelLighting perPixelLighting; // read by raster through raster.shading.lighting
    bool fog = false;                            // compute kFogDistanceVarying
    bool fogFromCoordinate = false;              // ... from the batch's fog coordinates, not z_eye
    PointSizing pointSizing;
    bool fogPerVertex = false;        // GL_FASTEST fog, with raster.shading.fog's parameters
    bool unlitSecondaryColor = false; // unlit GL_COLOR_SUM: the batch's secondary colours
    TexGenStage texGen;               // texture coordinate generation, before the matrix
    bool textureMatrixIsIdentity = true;
    Mat4 textureMatrix = Mat4::identity();
    int clipVaryingCount = kRasterVaryingCount; // varyings carried through clipping
    bool recordTexCoords = false;               // texture coordinates for feedback, even with texturing off
};

// Per-vertex results of one draw; owned by the caller and reused so draws do not reallocate.
struct TransformedBatch {
    std::vector<ClipVertex> vertices;
    std::vector<uint32_t> clipCodes;
    // Window coordinates of the vertices inside the view volume (clip code 0), computed once per
    // vertex so that triangles needing no clipping share them.
    std::vector<raster::RasterVertex> windowVertices;
};

// What drawBatch works in, owned by the caller and reused from draw to draw: per-vertex results, the
// triangles on their way to the framebuffer, and the threads that share the vertex work (may be null:
// one thread).
struct DrawScratch {
    TransformedBatch transformed;
    raster::TriangleQueue triangles; // may hold triangles after drawBatch returns: see drawBatch
    raster::WorkerPool* workers = nullptr;
    std::vector<uint8_t> elementEdgeFlags; // edge flags per element of an indexed batch
};

// Where one batch lies in a primitive drawn in pieces: a glBegin/glEnd longer than a block is drawn a
// block at a time (primitive_stream.h), each piece starting with the vertices the one before handed on.
// The default is a whole primitive.
struct PrimitivePiece {
    bool first = true; // begins the primitive: a polygon's first edge, a loop's first line are here
    bool last = true;  // ends it (glEnd): a loop's closing line, a polygon's closing edge are here
    // Triangle strip: the piece's first triangle is an odd one of the strip (its winding swapped).
    bool oddFirstTriangle = false;
    // Carried out of one piece into the next, as a whole primitive carries them from primitive to
    // primitive: the line stipple position, the GL_LINE polygons drawn so far (quads restart the
    // stipple at every other one), and the triangles assembled so far (a recorded polygon outline
    // resets the feedback stipple at the polygon's first triangle only).
    int stippleCounter = 0;
    int outlineTriangles = 0;
    int assembledTriangles = 0;
};

// Draws `batch` as primitives of `type` (incomplete trailing primitives are ignored, GL 1.5 section 2.6.1).
// The primitives may still be in scratch.triangles when it returns (textured ones never are), drawn in
// order with later draws': call scratch.triangles.finish() before anything else reads or writes the
// framebuffer.
void drawBatch(PrimitiveType type, const VertexBatch& batch, const PipelineState& state,
               DrawScratch& scratch);
// The same for one piece of a primitive; leaves in `piece` the stipple position and outline count the
// next piece starts from.
void drawBatch(PrimitiveType type, const VertexBatch& batch, const PipelineState& state, DrawScratch& scratch,
               PrimitivePiece& piece);

// The same primitives, through the same transform, clipping, facing, culling and polygon mode, handed
// to `recorder` instead of the rasterizer (GL_SELECT and GL_FEEDBACK); nothing is queued. `piece` as
// for drawBatch: a long glBegin/glEnd is recorded a piece at a time too.
void recordBatch(PrimitiveType type, const VertexBatch& batch, const PipelineState& state,
                 DrawScratch& scratch, PrimitiveRecorder& recorder, PrimitivePiece& piece);

} // namespace swgl::geometry
