#include "geometry/pipeline.h"

#include "geometry/primitive_assembly.h"
#include "geometry/texgen.h"
#include "lighting/lighting_eight_wide.h"
#include "raster/polygon_offset.h"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

namespace swgl::geometry {

namespace {

static_assert(std::is_trivially_copyable_v<lighting::PerPixelLighting>,
              "the triangle queue copies the per-pixel lighting block as bytes");

// A clipped triangle has at most 3 + one vertex per clip plane.
constexpr int kMaxClippedVertices = kMaxClippedTriangleVertices;

// Clamp to [0, 1] with NaN going to 0, so no NaN reaches a pixel.
float clamp01(float value) {
    return value > 0.0f ? std::min(value, 1.0f) : 0.0f;
}

void storeColor(float* varyings, const Vec4& color) {
    varyings[0] = clamp01(color.x);
    varyings[1] = clamp01(color.y);
    varyings[2] = clamp01(color.z);
    varyings[3] = clamp01(color.w);
}

// GL 1.5 section 3.10's blend, C = f C + (1 - f) C_fog on RGB, applied to a vertex colour.
void blendFog(float* color, float factor, const float* fogColor) {
    for (int c = 0; c < 3; ++c)
        color[c] = factor * color[c] + (1.0f - factor) * fogColor[c];
}

void storeVec3(float* varyings, const Vec3& value) {
    varyings[0] = value.x;
    varyings[1] = value.y;
    varyings[2] = value.z;
}

// The vertex stage's arithmetic is in Real: float, or double in the reference accuracy mode, where the
// matrices (GL state, float as in Mesa) are applied in double and results rounded to float once.
template <class Real>
const lighting::BasicPreparedLighting<Real>& preparedFor(const VertexLighting& lighting) {
    if constexpr (std::is_same_v<Real, double>)
        return lighting.referencePrepared;
    else
        return lighting.prepared;
}

// The eye-space normal as lighting uses it (GL 1.5 section 2.11.3): inverse-transpose transform, then
// GL_NORMALIZE or else GL_RESCALE_NORMAL.
template <class Real> Vector3<Real> eyeNormalOf(const VertexLighting& lighting, const Vec3& objectNormal) {
    const Vector4<Real> transformedNormal =
        lighting.normalMatrix.transformIn(Vector4<Real>{objectNormal.x, objectNormal.y, objectNormal.z, 0});
    Vector3<Real> normal{transformedNormal.x, transformedNormal.y, transformedNormal.z};
    if (lighting.normalize) return normalize(normal);
    if (lighting.rescaleNormal) return normal * Real(lighting.rescaleFactor);
    return normal;
}

// Walks a batch's glMaterial changes in vertex order.
class MaterialCursor {
  public:
    MaterialCursor(const VertexBatch& batch, const VertexLighting& lighting)
        : batch_(batch), lighting_(lighting) {}
    const lighting::Material& material(int vertex, int face) {
        const auto& changes = batch_.materialChanges;
        if (changes.empty()) return lighting_.material[face];
        while (next_ < changes.size() && changes[next_].firstVertex <= vertex)
            ++next_;
        const MaterialChange& change = changes[next_ - 1];
        return face == 0 ? change.front : change.back;
    }

  private:
    const VertexBatch& batch_;
    const VertexLighting& lighting_;
    size_t next_ = 0;
};

template <class Real>
void lightVertex(const VertexLighting& lighting, const lighting::Material& front,
                 const lighting::Material& back, const Vector3<Real>& eyePos, const Vector3<Real>& eyeNormal,
                 const Vec4& vertexColor, float* varyings) {
    const lighting::BasicPreparedLighting<Real>& prepared = preparedFor<Real>(lighting);
    const lighting::BasicLitColor<Real> lit = lighting::evaluateLighting(
        prepared, lighting::effectiveMaterial(prepared, front, false, vertexColor), eyePos, eyeNormal);
    storeColor(varyings + kColorVarying, convertVector<float>(lit.primary));
    storeColor(varyings + kSecondaryColorVarying, convertVector<float>(lit.secondary));
    if (!prepared.twoSide) return;
    const lighting::BasicLitColor<Real> backLit =
        lighting::evaluateLighting(prepared, lighting::effectiveMaterial(prepared, back, true, vertexColor),
                                   eyePos, eyeNormal * Real(-1));
    storeColor(varyings + kBackColorVarying, convertVector<float>(backLit.primary));
    storeColor(varyings + kBackSecondaryVarying, convertVector<float>(backLit.secondary));
}

// Object to clip space, and to eye space where `eyePos` is wanted. Float: the product matrix, as Mesa;
// double: modelview, then projection.
template <class Real>
void positionVertex(const PipelineState& state, const Vec4& objectPos, bool needEyePos, ClipVertex& vertex,
                    Vector3<Real>& eyePos) {
    if constexpr (std::is_same_v<Real, double>) {
        const Vector4<double> eye = state.modelview.transformIn(convertVector<double>(objectPos));
        vertex.clipPos = convertVector<float>(state.projection.transformIn(eye));
        vertex.eyePos = convertVector<float>(eye);
        eyePos = toVec3(eye);
    } else {
        vertex.clipPos = state.modelviewProjection.transform(objectPos);
        vertex.eyePos = needEyePos ? state.modelview.transform(objectPos) : Vec4{};
        eyePos = toVec3(vertex.eyePos);
    }
}

// Generated or given, then through the texture matrix.
void storeTexCoord(const PipelineState& state, const VertexBatch& batch, int i, const Vec4& eyePos,
                   float* out) {
    const Vec4 sourceTexCoord =
        state.texGen.enabled
            ? generateTexCoord(state.texGen, batch.objectPos[i], eyePos, batch.normal[i], batch.texCoord[i])
            : batch.texCoord[i];
    const Vec4 texCoord =
        state.textureMatrixIsIdentity ? sourceTexCoord : state.textureMatrix.transform(sourceTexCoord);
    out[0] = texCoord.x;
    out[1] = texCoord.y;
    out[2] = texCoord.z;
    out[3] = texCoord.w;
}

// A vertex's first steps: its clip (and eye) position, edge flag and cleared varyings; returns the eye
// position lighting reads.
template <class Real>
Vector3<Real> startVertex(const VertexBatch& batch, const PipelineState& state, bool needEyePos, int i,
                          ClipVertex& vertex) {
    Vector3<Real> eyePos;
    positionVertex(state, batch.objectPos[i], needEyePos, vertex, eyePos);
    vertex.edgeFlag = true;
    std::fill_n(vertex.varyings, state.clipVaryingCount, 0.0f);
    return eyePos;
}

// A vertex's steps after its colours: per-pixel lighting's inputs, texture coordinates, fog, clip codes
// and window position.
template <class Real>
void finishVertex(const VertexBatch& batch, const PipelineState& state, const ViewportTransform& viewport,
                  int i, const Vector3<Real>& eyePos, TransformedBatch& out) {
    const VertexLighting& lighting = state.lighting;
    ClipVertex& vertex = out.vertices[i];
    float* varyings = vertex.varyings;
    if (lighting.enabled && lighting.perPixel) {
        storeVec3(varyings + kEyePositionVarying, convertVector<float>(eyePos));
        storeVec3(varyings + kEyeNormalVarying,
                  convertVector<float>(eyeNormalOf<Real>(lighting, batch.normal[i])));
    }
    // Texture coordinates matter only to texturing (they stay 0 otherwise) and to feedback, which with
    // texturing off returns them as given: no texgen, no texture matrix (Mesa 22, measured).
    if (state.raster.shading.texture.enabled)
        storeTexCoord(state, batch, i, vertex.eyePos, varyings + kTexCoordVarying);
    else if (state.recordTexCoords)
        for (int k = 0; k < 4; ++k)
            varyings[kTexCoordVarying + k] = batch.texCoord[i][k];
    // Fog's distance is |z_eye|, as Mesa computes it for GL_FRAGMENT_DEPTH, or the absolute fog
    // coordinate (Mesa 22 takes it per vertex: -5 fogs as 5, a -10..10 ramp as 10 throughout).
    const bool fogDistanceNeeded = state.fog || state.fogPerVertex;
    const float fogDistance =
        fogDistanceNeeded ? std::fabs(state.fogFromCoordinate ? batch.fogCoord[i] : vertex.eyePos.z) : 0.0f;
    if (state.fog) varyings[kFogDistanceVarying] = fogDistance;
    if (state.fogPerVertex) {
        // The rasterizer's fog parameters, its fog switched off (fogFactor does not read the switch).
        const raster::FogParams& fog = state.raster.shading.fog;
        const float factor = raster::fogFactor(fog, fogDistance);
        blendFog(varyings + kColorVarying, factor, fog.color);
        if (lighting.enabled && !lighting.perPixel && lighting.prepared.twoSide)
            blendFog(varyings + kBackColorVarying, factor, fog.color);
    }
    out.clipCodes[i] = clipCodes(vertex, state.clipPlanes);
    if (out.clipCodes[i] == 0)
        toWindowInto(vertex, viewport, state.viewport, state.clipVaryingCount, &out.windowVertices[i]);
}

bool needsEyePosition(const PipelineState& state) {
    return state.lighting.enabled || state.fog || state.fogPerVertex || state.texGen.needsEyePos ||
           state.pointSizing.attenuated ||
           (state.clipPlanes.enabledUserPlanes != 0 &&
            state.clipPlanes.userPlaneSpace == UserPlaneSpace::Eye);
}

// Whether a range is lit eight vertices at a time (lighting_eight_wide.h): float arithmetic, lighting
// per vertex with one material for the whole batch, and a lighting state the eight-wide code covers.
bool litEightWide(const VertexBatch& batch, const PipelineState& state) {
    const VertexLighting& lighting = state.lighting;
    return !state.referenceArithmetic && lighting.enabled && !lighting.perPixel &&
           batch.materialChanges.empty() && lighting::hasEightWideLighting(lighting.prepared);
}

// transformRange for litEightWide batches: the vertices' positions and normals a block of eight at a
// time, their colours from one eight-wide evaluation, then the rest one by one. A short last block
// repeats its last vertex in the spare lanes (lanes are independent, so every vertex gets the colours
// it gets in any block).
void transformRangeLitEightWide(const VertexBatch& batch, const PipelineState& state, int begin, int end,
                                TransformedBatch& out) {
    constexpr int kLanes = lighting::kLightingLanes;
    const VertexLighting& lighting = state.lighting;
    const ViewportTransform viewport = viewportTransform(state.viewport);
    for (int first = begin; first < end; first += kLanes) {
        const int count = std::min(kLanes, end - first);
        Vec3 eyePos[kLanes];
        lighting::EightVertices lanes;
        for (int k = 0; k < kLanes; ++k) {
            const int i = first + std::min(k, count - 1);
            eyePos[k] =
                k < count ? startVertex<float>(batch, state, true, i, out.vertices[i]) : eyePos[count - 1];
            const Vec3 normal = eyeNormalOf<float>(lighting, batch.normal[i]);
            lanes.eyeX[k] = eyePos[k].x, lanes.eyeY[k] = eyePos[k].y, lanes.eyeZ[k] = eyePos[k].z;
            lanes.normalX[k] = normal.x, lanes.normalY[k] = normal.y, lanes.normalZ[k] = normal.z;
        }
        lighting::EightLitColors lit;
        lighting::evaluateLightingEightWide(lighting.prepared, lighting.material[0], lanes, &lit);
        for (int k = 0; k < count; ++k) {
            float* varyings = out.vertices[first + k].varyings;
            storeColor(varyings + kColorVarying,
                       {lit.primary[0][k], lit.primary[1][k], lit.primary[2][k], lit.primary[3][k]});
            storeColor(varyings + kSecondaryColorVarying,
                       {lit.secondary[0][k], lit.secondary[1][k], lit.secondary[2][k], lit.secondary[3][k]});
            finishVertex<float>(batch, state, viewport, first + k, eyePos[k], out);
        }
    }
}

// Per-vertex work: object space to clip space, clip codes, lighting, varyings.
template <class Real>
void transformRange(const VertexBatch& batch, const PipelineState& state, int begin, int end,
                    TransformedBatch& out) {
    if constexpr (std::is_same_v<Real, float>) {
        if (litEightWide(batch, state)) return transformRangeLitEightWide(batch, state, begin, end, out);
    }
    const VertexLighting& lighting = state.lighting;
    const bool perVertexLighting = lighting.enabled && !lighting.perPixel;
    const bool needEyePos = needsEyePosition(state);
    MaterialCursor materials(batch, lighting);
    const ViewportTransform viewport = viewportTransform(state.viewport);
    for (int i = begin; i < end; ++i) {
        const Vector3<Real> eyePos = startVertex<Real>(batch, state, needEyePos, i, out.vertices[i]);
        float* varyings = out.vertices[i].varyings;
        if (perVertexLighting) {
            lightVertex(lighting, materials.material(i, 0), materials.material(i, 1), eyePos,
                        eyeNormalOf<Real>(lighting, batch.normal[i]), batch.color[i], varyings);
        } else {
            // Unlit, or lit per pixel: the colour (the colour-material input) is interpolated as is.
            storeColor(varyings + kColorVarying, batch.color[i]);
            if (state.unlitSecondaryColor)
                storeColor(varyings + kSecondaryColorVarying, batch.secondaryColor[i]);
        }
        finishVertex<Real>(batch, state, viewport, i, eyePos, out);
    }
}

// Vertices are independent of each other unless glMaterial changed inside the batch (the material
// cursor walks in order), so large batches are shared out among the workers in blocks.
void transformBatch(const VertexBatch& batch, const PipelineState& state, DrawScratch& scratch) {
    constexpr int kMinVerticesPerWorker = 1024, kVerticesPerBlock = 1024;
    const int count = batch.size();
    TransformedBatch& out = scratch.transformed;
    out.vertices.resize(count);
    out.clipCodes.resize(count);
    out.windowVertices.resize(count);
    raster::WorkerPool* workers = scratch.workers;
    const bool parallel = workers && workers->threadCount() > 1 && batch.materialChanges.empty() &&
                          count >= 2 * kMinVerticesPerWorker;
    const auto transformVertices = state.referenceArithmetic ? transformRange<double> : transformRange<float>;
    if (!parallel) return transformVertices(batch, state, 0, count, out);
    workers->forEachBlock(count, kVerticesPerBlock,
                          [&](int begin, int end) { transformVertices(batch, state, begin, end, out); });
}

// A point's size from its eye-space z, in the order of Mesa's fixed-function vertex program (GL 1.5
// section 3.3 leaves the distance's definition to the implementation; Mesa takes |z_eye|): the
// polynomial by two multiply-adds, one over its square root, times the size, then max with the
// minimum and min with the maximum. glPointSize's value enters unclamped (size 20, max 9, min 3 at
// a factor of 0.2445 draws 5 pixels in Mesa 22, measured).
float attenuatedPointSize(const PointSizing& sizing, float eyeZ) {
    const float distance = std::fabs(eyeZ);
    const float* abc = sizing.attenuation;
    const float factor = (distance * abc[2] + abc[1]) * distance + abc[0];
    const float size = (1.0f / std::sqrt(factor)) * sizing.size;
    return std::min(std::max(size, sizing.minSize), sizing.maxSize);
}

// Receives assembled primitives and carries each through clipping, facing and rasterization, or with a
// recorder (selection, feedback) through the same steps to the recorder instead of the rasterizer.
class PrimitiveSink {
  public:
    PrimitiveSink(DrawScratch& scratch, const PipelineState& state, PrimitiveType type, bool indexed,
                  const PrimitivePiece& piece, PrimitiveRecorder* recorder)
        : batch_(scratch.transformed), state_(state), type_(type),
          sharedCorners_(indexed || type != PrimitiveType::Triangles), stippleCounter_(piece.stippleCounter),
          outlineTriangles_(piece.outlineTriangles), assembledTriangles_(piece.assembledTriangles),
          triangles_(scratch.triangles), recorder_(recorder) {
        if (recorder_) return;
        setQueueTarget(state.raster);
        triangles_.setSharedVertices(batch_.windowVertices.data(), batch_.windowVertices.size());
    }

    // The queue keeps a pointer to its target's state: an attenuated point's must not outlive the sink.
    ~PrimitiveSink() {
        if (pointTargetSet_) setQueueTarget(state_.raster);
    }
    PrimitiveSink(const PrimitiveSink&) = delete;
    PrimitiveSink& operator=(const PrimitiveSink&) = delete;

    // Where the next piece of the primitive starts its stipple and outline count.
    void handOn(PrimitivePiece& piece) const {
        piece.stippleCounter = stippleCounter_;
        piece.outlineTriangles = outlineTriangles_;
        piece.assembledTriangles = assembledTriangles_;
    }

    // A point or line end inside the view volume is drawn from the window position the vertex stage
    // computed once (the same toWindowInto of the same vertex), not converted again for every line. A
    // recorded point keeps no size.
    void point(int index) {
        if (batch_.clipCodes[index] != 0) return; // GL draws a point only when its vertex is inside
        const raster::RasterVertex& window = batch_.windowVertices[index];
        if (state_.pointSizing.attenuated && !recorder_)
            return addAttenuatedPoint(window, batch_.vertices[index].eyePos.z);
        emitPoint(window);
    }

    // A point sized by its distance goes to a target of its own size (the queue lets consecutive
    // points of one size share it).
    void addAttenuatedPoint(const raster::RasterVertex& window, float eyeZ) {
        pointState_ = state_.raster;
        pointState_.pointSize = attenuatedPointSize(state_.pointSizing, eyeZ);
        pointTargetSet_ = true;
        setQueueTarget(pointState_);
        triangles_.addPoint(window);
    }

    void line(const AssembledLine& line) {
        uint32_t codeA = batch_.clipCodes[line.end[0]], codeB = batch_.clipCodes[line.end[1]];
        if (codeA & codeB) return;
        // gallium restarts the stipple at every line of GL_LINES, and only at glBegin for strips and
        // loops (a loop's closing segment continues the pattern).
        if (type_ == PrimitiveType::Lines) stippleCounter_ = 0;
        const std::vector<raster::RasterVertex>& window = batch_.windowVertices;
        if ((codeA | codeB) == 0)
            return drawWindowLine(window[line.end[0]], window[line.end[1]], provokingVertex(line.provoking));
        ClipVertex a = batch_.vertices[line.end[0]], b = batch_.vertices[line.end[1]];
        if (!clipLine(a, b, state_.clipPlanes, state_.clipVaryingCount)) return;
        drawWindowLine(toWindow(a, state_.viewport, state_.clipVaryingCount),
                       toWindow(b, state_.viewport, state_.clipVaryingCount),
                       provokingVertex(line.provoking));
    }

    void triangle(const AssembledTriangle& triangle) {
        ++assembledTriangles_;
        uint32_t codeOr = 0, codeAnd = ~0u;
        for (int corner : triangle.corner) {
            codeOr |= batch_.clipCodes[corner];
            codeAnd &= batch_.clipCodes[corner];
        }
        if (codeAnd) return;
        if (codeOr == 0 && sharesWindowVertices()) return drawUnclippedFilledTriangle(triangle);
        if (codeOr == 0) return drawUnclippedPolygon(triangle);
        ClipVertex corners[3];
        for (int k = 0; k < 3; ++k) {
            corners[k] = batch_.vertices[triangle.corner[k]];
            corners[k].edgeFlag = (triangle.boundaryEdges >> k) & 1;
        }
        ClipVertex clipped[kMaxClippedVertices];
        int count = 3;
        const ClipVertex* polygon = corners;
        if (codeOr) {
            count = clipPolygon(corners, 3, state_.clipPlanes, state_.clipVaryingCount, clipped,
                                kMaxClippedVertices);
            polygon = clipped;
        }
        if (count < 3) return;
        drawClippedPolygon(polygon, count, codeOr != 0, provokingVertex(triangle.provoking));
    }

  private:
    // What the queue draws the next primitives with: `raster` and the pipeline's framebuffer and
    // per-pixel lighting.
    void setQueueTarget(const raster::RasterState& raster) {
        const bool perPixelLighting = state_.raster.shading.lighting != nullptr;
        triangles_.setTarget(raster, state_.framebuffer,
                             perPixelLighting ? &state_.perPixelLighting : nullptr,
                             sizeof(state_.perPixelLighting));
    }

    // A filled triangle inside the view volume with no per-face colour choice can be drawn from the
    // per-vertex window coordinates directly; anything else takes the general path below.
    bool sharesWindowVertices() const {
        const bool twoSided = state_.lighting.enabled && state_.lighting.prepared.twoSide;
        return state_.frontMode == PolygonMode::Fill && state_.backMode == PolygonMode::Fill && !twoSided &&
               !recorder_;
    }

    void emitPoint(const raster::RasterVertex& vertex) {
        if (recorder_) return recorder_->point(vertex);
        triangles_.addPoint(vertex);
    }

    // Whether a recorded outline's first edge restarts the stipple: Mesa 22 returns GL_LINE_RESET_TOKEN
    // for the first edge of every triangle of GL_TRIANGLES, strips and fans, of each quad (GL_QUADS and
    // GL_QUAD_STRIP), of a polygon, and of every triangle the clipper cut (measured through
    // glFeedbackBuffer).
    bool recordedOutlineResets(bool clipped) const {
        const int triangle = assembledTriangles_ - 1; // culled and clipped-away ones count too
        switch (type_) {
        case PrimitiveType::Quads:
        case PrimitiveType::QuadStrip:
            return clipped || triangle % 2 == 0;
        case PrimitiveType::Polygon:
            return clipped || triangle == 0;
        default:
            return true;
        }
    }

    // A clipped polygon reaches gallium's offset and unfilled stages as the clipper's fan of triangles
    // (v[i-1], v[i], v[0]), each offset by its own plane: fan triangle i of `window`, offset if enabled.
    void fanTriangle(const raster::RasterVertex* window, int i, bool offset,
                     raster::RasterVertex out[3]) const {
        out[0] = window[i - 1], out[1] = window[i], out[2] = window[0];
        offsetOutline(out, 3, offset);
    }

    // GL_POINT polygons the clipper cut, for the recorder: each fan triangle dotted at the corners that
    // start a shown edge, in corner order (measured through glFeedbackBuffer).
    void recordClippedDots(const raster::RasterVertex* window, const bool* edgeFlags, int count) {
        for (int i = 2; i < count; ++i) {
            raster::RasterVertex corner[3];
            fanTriangle(window, i, state_.raster.offsetPoint, corner);
            if (edgeFlags[i - 1]) recorder_->point(corner[0]);
            if (i == count - 1 && edgeFlags[i]) recorder_->point(corner[1]);
            if (i == 2 && edgeFlags[0]) recorder_->point(corner[2]);
        }
    }

    // GL_LINE polygons the clipper cut, for the recorder: each fan triangle outlined from its closing
    // edge, so the shown edges come in polygon order from v0.
    void recordClippedOutline(const raster::RasterVertex* window, const bool* edgeFlags, int count) {
        bool reset = recordedOutlineResets(true);
        const auto line = [&](const raster::RasterVertex& from, const raster::RasterVertex& to) {
            recorder_->line(from, to, reset);
            reset = false;
        };
        for (int i = 2; i < count; ++i) {
            raster::RasterVertex corner[3];
            fanTriangle(window, i, state_.raster.offsetLine, corner);
            if (i == 2 && edgeFlags[0]) line(corner[2], corner[0]);
            if (edgeFlags[i - 1]) line(corner[0], corner[1]);
            if (i == count - 1 && edgeFlags[i]) line(corner[1], corner[2]);
        }
    }

    // A filled triangle for the recorder, offset by its own plane as gallium's offset stage does each
    // triangle of a clipped fan (the rasterizer offsets the fragments of drawn ones itself).
    void recordFilledTriangle(const raster::RasterVertex& a, const raster::RasterVertex& b,
                              const raster::RasterVertex& c) {
        raster::RasterVertex corners[3] = {a, b, c};
        offsetOutline(corners, 3, state_.raster.offsetFill);
        recorder_->triangle(corners[0], corners[1], corners[2]);
    }

    // An unclipped triangle's outline for the recorder, from its closing edge as the rasterizer's.
    void recordOutline(const raster::RasterVertex* window, const bool* edgeFlags) {
        bool reset = recordedOutlineResets(false);
        for (const int from : raster::kOutlineEdgeOrder) {
            if (!edgeFlags[from]) continue;
            recorder_->line(window[from], window[(from + 1) % 3], reset);
            reset = false;
        }
    }

    // Where triangles share vertices (indexed, strips, fans, quads), queued by vertex number: the queue
    // copies a vertex its neighbours share once.
    void drawUnclippedFilledTriangle(const AssembledTriangle& triangle) {
        const std::vector<raster::RasterVertex>& window = batch_.windowVertices;
        const int* corner = triangle.corner;
        const raster::RasterVertex &a = window[corner[0]], &b = window[corner[1]], &c = window[corner[2]];
        if (isCulledOrEmpty(a, b, c)) return;
        if (sharedCorners_)
            triangles_.addShared(corner[0], corner[1], corner[2], triangle.provoking);
        else
            triangles_.add(a, b, c, window[triangle.provoking]);
    }

    // Any other triangle inside the view volume (outlined, dotted, two-sided): copies of its window
    // vertices, which the facing and offset steps may change.
    void drawUnclippedPolygon(const AssembledTriangle& triangle) {
        const std::vector<raster::RasterVertex>& window = batch_.windowVertices;
        raster::RasterVertex corners[3];
        bool edgeFlags[3];
        for (int k = 0; k < 3; ++k) {
            corners[k] = window[triangle.corner[k]];
            edgeFlags[k] = (triangle.boundaryEdges >> k) & 1;
        }
        // The provoking vertex of a quad or polygon need not be a corner of this triangle.
        const bool provokingInside = batch_.clipCodes[triangle.provoking] == 0;
        drawPolygon(corners, edgeFlags, 3, false,
                    provokingInside ? window[triangle.provoking] : provokingVertex(triangle.provoking));
    }

    raster::RasterVertex provokingVertex(int index) const {
        // Only its varyings are used (flat shading), so a provoking vertex outside the view volume is fine.
        raster::RasterVertex vertex{};
        std::copy_n(batch_.vertices[index].varyings, state_.clipVaryingCount, vertex.varyings);
        return vertex;
    }

    void drawWindowLine(const raster::RasterVertex& a, const raster::RasterVertex& b,
                        const raster::RasterVertex& provoking) {
        if (recorder_) return recorder_->line(a, b, false);
        triangles_.addLine(a, b, provoking, stippleCounter_);
        stippleCounter_ += raster::lineStippleAdvance(state_.raster, a, b);
    }

    // A triangle's edges in drawPolygon's order, queued as one item.
    void drawWindowOutline(const raster::RasterVertex window[3], const bool edgeFlags[3],
                           const raster::RasterVertex& provoking) {
        triangles_.addOutline(window, edgeFlags, provoking, stippleCounter_);
        for (const int from : raster::kOutlineEdgeOrder)
            if (edgeFlags[from])
                stippleCounter_ +=
                    raster::lineStippleAdvance(state_.raster, window[from], window[(from + 1) % 3]);
    }

    // gallium's draw module restarts the stipple of polygon outlines at every triangle of
    // GL_TRIANGLES and at the first triangle of each quad; strips, fans and polygons only at glBegin.
    void restartOutlineStipple() {
        const bool restart = type_ == PrimitiveType::Triangles ||
                             (type_ == PrimitiveType::Quads && outlineTriangles_ % 2 == 0);
        if (restart) stippleCounter_ = 0;
        ++outlineTriangles_;
    }

    // Polygon offset of GL_POINT / GL_LINE polygons, applied to the vertices as gallium's offset stage
    // does before its unfilled stage (polygon_offset.h); for the recorder, feedback's offset.
    void offsetOutline(raster::RasterVertex* window, int count, bool enabled) const {
        if (!enabled) return;
        const raster::RasterState& raster = state_.raster;
        const float offset =
            recorder_ ? raster::feedbackPolygonOffsetOf(raster.offsetFactor, window[0], window[1], window[2])
                      : raster::polygonOffsetOf(raster.offsetFactor, raster.offsetUnits, window[0], window[1],
                                                window[2]);
        raster::applyDepthOffset(offset, window, count);
    }

    bool isCulled(bool frontFacing) const {
        switch (state_.cullMode) {
        case CullMode::None:
            return false;
        case CullMode::Front:
            return frontFacing;
        case CullMode::Back:
            return !frontFacing;
        case CullMode::FrontAndBack:
            return true;
        }
        return false;
    }

    bool isFrontFacing(int64_t snappedArea) const { return (snappedArea > 0) == state_.frontFaceCCW; }

    // Two-sided lighting (GL 1.5 section 2.14.1): a back-facing polygon takes the back colours, or for
    // per-pixel lighting is marked so the fragment stage uses the back material and flipped normal.
    void selectBackFace(raster::RasterVertex& vertex) const {
        const VertexLighting& lighting = state_.lighting;
        if (!lighting.enabled || !lighting.prepared.twoSide) return;
        if (lighting.perPixel) {
            vertex.varyings[kBackFaceVarying] = 1.0f;
            return;
        }
        std::copy_n(vertex.varyings + kBackColorVarying, 4, vertex.varyings + kColorVarying);
        std::copy_n(vertex.varyings + kBackSecondaryVarying, 4, vertex.varyings + kSecondaryColorVarying);
    }

    void drawClippedPolygon(const ClipVertex* polygon, int count, bool clipped,
                            const raster::RasterVertex& provoking) {
        raster::RasterVertex window[kMaxClippedVertices];
        bool edgeFlags[kMaxClippedVertices];
        for (int i = 0; i < count; ++i) {
            window[i] = toWindow(polygon[i], state_.viewport, state_.clipVaryingCount);
            edgeFlags[i] = polygon[i].edgeFlag;
        }
        drawPolygon(window, edgeFlags, count, clipped, provoking);
    }

    // The polygon's window vertices (changed in place by the facing and offset steps) and the edge
    // flags of the edges that start at them.
    void drawPolygon(raster::RasterVertex* window, const bool* edgeFlags, int count, bool clipped,
                     raster::RasterVertex provoking) {
        // Polygon mode, culling and two-sided lighting need one facing for the whole polygon: the sign of
        // its total area. Outlines and points drawn alike on both faces need none.
        const bool twoSided = state_.lighting.enabled && state_.lighting.prepared.twoSide;
        const bool facingMatters = state_.frontMode != state_.backMode || state_.cullMode != CullMode::None ||
                                   twoSided || state_.frontMode == PolygonMode::Fill;
        int64_t polygonArea = 0;
        if (facingMatters)
            for (int i = 1; i + 1 < count; ++i)
                polygonArea += raster::snappedTriangleArea(window[0], window[i], window[i + 1]);
        // Selection and feedback see zero-area triangles too (Mesa 22 returns them).
        if (polygonArea == 0 && state_.frontMode == PolygonMode::Fill &&
            state_.backMode == PolygonMode::Fill && !recorder_)
            return;
        const bool front = !facingMatters || isFrontFacing(polygonArea);
        if (isCulled(front)) return;
        if (!front) {
            for (int i = 0; i < count; ++i)
                selectBackFace(window[i]);
            selectBackFace(provoking);
        }
        PolygonMode mode = front ? state_.frontMode : state_.backMode;
        if (mode == PolygonMode::Point) {
            if (recorder_ && clipped) return recordClippedDots(window, edgeFlags, count);
            offsetOutline(window, count, state_.raster.offsetPoint);
            for (int i = 0; i < count; ++i)
                if (edgeFlags[i]) emitPoint(window[i]);
            return;
        }
        if (mode == PolygonMode::Line) {
            restartOutlineStipple();
            if (recorder_ && clipped) return recordClippedOutline(window, edgeFlags, count);
            offsetOutline(window, count, state_.raster.offsetLine);
            if (recorder_) return recordOutline(window, edgeFlags);
            if (count == 3) return drawWindowOutline(window, edgeFlags, provoking);
            // gallium's unfilled stage emits the closing edge first: (last, 0), then (0, 1), (1, 2), ...
            for (int k = 0; k < count; ++k) {
                const int i = (k + count - 1) % count;
                if (edgeFlags[i]) drawWindowLine(window[i], window[(i + 1) % count], provoking);
            }
            return;
        }
        // Fill: each triangle with its own facing test, as llvmpipe's setup culls each triangle. An
        // unclipped triangle keeps its vertex order; a clipped polygon becomes gallium's fan
        // (v[i-1], v[i], v[0]). The rasterizer offsets filled triangles itself; recorded ones get it here.
        if (!clipped) {
            drawFilledTriangle(window[0], window[1], window[2], provoking);
            return;
        }
        for (int i = 2; i < count; ++i)
            drawFilledTriangle(window[i - 1], window[i], window[0], provoking);
    }

    // Without culling the facing does not matter here, and the rasterizer drops a triangle of zero
    // snapped area itself (drawTriangle and the queue's simple path compute that area anyway).
    bool isCulledOrEmpty(const raster::RasterVertex& a, const raster::RasterVertex& b,
                         const raster::RasterVertex& c) const {
        if (state_.cullMode == CullMode::None) return false;
        const int64_t area = raster::snappedTriangleArea(a, b, c);
        return area == 0 || isCulled(isFrontFacing(area));
    }

    void drawFilledTriangle(const raster::RasterVertex& a, const raster::RasterVertex& b,
                            const raster::RasterVertex& c, const raster::RasterVertex& provoking) {
        if (isCulledOrEmpty(a, b, c)) return;
        if (recorder_) return recordFilledTriangle(a, b, c);
        triangles_.add(a, b, c, provoking);
    }

    const TransformedBatch& batch_;
    const PipelineState& state_;
    PrimitiveType type_;
    bool sharedCorners_;         // triangles may name one vertex several times
    int stippleCounter_ = 0;     // line stipple position, carried along strips and loops
    int outlineTriangles_ = 0;   // GL_LINE polygons drawn, for the stipple restarts of quads
    int assembledTriangles_ = 0; // triangles assembled, for the recorded outlines' restarts
    raster::TriangleQueue& triangles_;
    PrimitiveRecorder* recorder_;    // null: rasterize
    raster::RasterState pointState_; // the target of the last attenuated point (addAttenuatedPoint)
    bool pointTargetSet_ = false;
};

// Turns element numbers (positions in an index list) into vertex numbers for the sink.
template <class Sink> class IndexedSink {
  public:
    IndexedSink(Sink& sink, const std::vector<uint32_t>& indices) : sink_(sink), indices_(indices) {}
    void point(int element) { sink_.point(vertexOf(element)); }
    void line(AssembledLine line) {
        for (int& end : line.end)
            end = vertexOf(end);
        line.provoking = vertexOf(line.provoking);
        sink_.line(line);
    }
    void triangle(AssembledTriangle triangle) {
        for (int& corner : triangle.corner)
            corner = vertexOf(corner);
        triangle.provoking = vertexOf(triangle.provoking);
        sink_.triangle(triangle);
    }

  private:
    int vertexOf(int element) const { return static_cast<int>(indices_[element]); }
    Sink& sink_;
    const std::vector<uint32_t>& indices_;
};

} // namespace

namespace {

void processBatch(PrimitiveType type, const VertexBatch& batch, const PipelineState& state,
                  DrawScratch& scratch, PrimitivePiece& piece, PrimitiveRecorder* recorder) {
    transformBatch(batch, state, scratch);
    PrimitiveSink sink(scratch, state, type, !batch.indices.empty(), piece, recorder);
    if (batch.indices.empty()) {
        assemblePrimitives(type, batch.size(), batch.edgeFlag.data(), piece, sink);
    } else {
        std::vector<uint8_t>& edgeFlags = scratch.elementEdgeFlags;
        edgeFlags.resize(batch.indices.size());
        for (size_t i = 0; i < batch.indices.size(); ++i)
            edgeFlags[i] = batch.edgeFlag[batch.indices[i]];
        IndexedSink<PrimitiveSink> indexed(sink, batch.indices);
        assemblePrimitives(type, batch.elementCount(), edgeFlags.data(), piece, indexed);
    }
    sink.handOn(piece);
}

} // namespace

void drawBatch(PrimitiveType type, const VertexBatch& batch, const PipelineState& state,
               DrawScratch& scratch) {
    PrimitivePiece whole;
    processBatch(type, batch, state, scratch, whole, nullptr);
}

void drawBatch(PrimitiveType type, const VertexBatch& batch, const PipelineState& state, DrawScratch& scratch,
               PrimitivePiece& piece) {
    processBatch(type, batch, state, scratch, piece, nullptr);
}

void recordBatch(PrimitiveType type, const VertexBatch& batch, const PipelineState& state,
                 DrawScratch& scratch, PrimitiveRecorder& recorder, PrimitivePiece& piece) {
    processBatch(type, batch, state, scratch, piece, &recorder);
}

} // namespace swgl::geometry
