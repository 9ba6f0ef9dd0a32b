#pragma once
// One GL context: all of its state, its display lists, the vertices of the glBegin/glEnd in progress,
// and the state derived for drawing. Entry points reach it through currentContext() (current.h).

#include "context/attrib_stack.h"
#include "context/buffer_objects.h"
#include "context/client_arrays.h"
#include "context/display_list.h"
#include "context/framebuffer.h"
#include "context/matrix_stack.h"
#include "context/select_feedback.h"
#include "context/state.h"
#include "context/texture_objects.h"
#include "geometry/pipeline.h"
#include "geometry/primitive_stream.h"
#include "geometry/vertex_batch.h"

#include <GL/gl.h>

#include <cstdint>
#include <memory>

namespace swgl::context {

// What validate() must recompute; setters set these bits, validate() clears them.
enum DirtyBit : uint32_t {
    kDirtyTransform = 1u << 0,   // a matrix changed
    kDirtyViewport = 1u << 1,    // viewport or depth range
    kDirtyClipPlanes = 1u << 2,  // user clip planes or their enables
    kDirtyRaster = 1u << 3,      // depth, masks, scissor, shade model: the RasterState
    kDirtyPolygon = 1u << 4,     // culling, front face, polygon mode
    kDirtyFramebuffer = 1u << 5, // the drawing surface changed
    kDirtyLighting = 1u << 6,    // lights, materials, light model, colour material, shade model
    kDirtyFog = 1u << 7,         // fog parameters and enable
    kDirtyTexture = 1u << 12,    // texture objects, binding, environment, texture matrix (bit kept apart)
    kDirtyAll = ~0u,
};

struct Context;

// Implemented by the platform layer (OSMesa, later GLX): told when GL requires finished rendering to be
// visible (glFlush, glFinish), e.g. to copy the framebuffer to the user's buffer.
class PlatformHooks {
  public:
    virtual ~PlatformHooks() = default;
    virtual void flush(Context& ctx) = 0;
};

// The server state groups (state.h, glPushAttrib order) are the AttribGroups base; client state and
// everything else follow.
struct Context : AttribGroups {
    Context();
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    PixelStoreState pixelStore;
    ClientArrayState arrays;

    MatrixStack modelview{kMaxModelviewStackDepth};
    MatrixStack projection{kMaxProjectionStackDepth};
    MatrixStack textureMatrix{kMaxTextureStackDepth};
    MatrixStack& currentMatrixStack();

    DisplayListStore lists;
    AttribStack attribStack; // glPushAttrib / glPushClientAttrib (attrib_stack.h)
    TextureObjects textures;
    // Texture 0 of GL_TEXTURE_1D (name 0 in `textures` is GL_TEXTURE_2D's): each target has its own
    // default texture (GL 1.5 section 3.8.12).
    TextureObject defaultTexture1D;
    // GL_PROXY_TEXTURE_1D's and _2D's level state (section 3.8.11): sizes and formats, never texels.
    TextureObject proxyTexture1D, proxyTexture2D;
    EvaluatorMaps evalMaps;     // glMap1 / glMap2; no attribute group saves them (evaluators.h)
    RenderModeState renderMode; // glRenderMode, the name stack, selection and feedback buffers
    // Buffer objects (GL 1.5 section 2.9); a shared_ptr so contexts that share objects can hold one table.
    std::shared_ptr<BufferObjects> buffers = std::make_shared<BufferObjects>();

    // --- glBegin/glEnd in progress (begin_end.h), or an evaluator mesh being generated ---
    bool insideBeginEnd = false;
    GLenum beginMode = GL_POINTS;
    geometry::VertexBatch batch;
    // Where the batch lies in the primitive, which is drawn a block of streamBlockVertices at a time.
    geometry::PrimitivePiece piece;
    int streamBlockVertices = geometry::kStreamBlockVertices; // SWGL_STREAM_BLOCK (tests make it small)

    // --- errors: the first one sticks until glGetError (GL 1.5 section 2.5) ---
    GLenum pendingError = GL_NO_ERROR;

    // --- the surface; owned by the platform layer, bound with bindDrawSurface ---
    Framebuffer* drawSurface = nullptr;
    PlatformHooks* platform = nullptr;
    bool viewportInitialized = false; // the first MakeCurrent sets the viewport to the surface

    // SWGL_ACCURACY in the environment when the context was made, for what no GL hint covers: "fast"
    // takes whole powers by repeated squaring (lighting_model.h), "reference" runs the vertex stage and
    // per-pixel lighting in double (pipeline.h), to measure the default's error against.
    enum class Accuracy : uint8_t { Default, Fast, Reference };
    Accuracy accuracy = Accuracy::Default;

    // --- derived state, written only by validate() ---
    uint32_t dirty = kDirtyAll;
    geometry::PipelineState pipeline;
    geometry::DrawScratch scratch;
    std::unique_ptr<raster::WorkerPool> workers; // created at the first draw
};

// Makes `surface` (may be null) the one ctx draws into, first finishing what ctx queued for the old one.
void bindDrawSurface(Context& ctx, Framebuffer* surface);

// Waits until every triangle queued for the current surface is drawn (geometry::drawBatch leaves
// filled triangles queued); called first by whatever reads or writes pixels other than by drawing.
void finishQueuedDrawing(Context& ctx);

// Records `error` unless an earlier one is still pending.
void setError(Context& ctx, GLenum error);

// With GL_COLOR_MATERIAL on, the current colour replaces the tracked material properties
// (GL 1.5 section 2.14.3); called whenever the current colour or the tracking changes.
void trackColorMaterial(Context& ctx);

// The first binding of a context to a surface sets the viewport and scissor box to the surface's size
// (GL 1.5 section 2.11.1), and the draw and read buffers to GL_BACK or GL_FRONT by whether the surface
// (already in drawSurface) is double-buffered; later bindings keep them, as Mesa does. For OSMesa, GLX
// and EGL alike.
void initializeViewportOnce(Context& ctx, int surfaceWidth, int surfaceHeight);

// Brings ctx.pipeline up to date with the state (validate.cpp).
void validate(Context& ctx);

// Draws ctx.batch as `mode` and empties it.
void flushBatch(Context& ctx, GLenum mode);

// Draws ctx.batch as `piece` of a `mode` primitive (into every draw buffer) and leaves in `piece` the
// stipple position and outline count the next piece starts from; the batch is left as it is.
void drawBatchPiece(Context& ctx, GLenum mode, geometry::PrimitivePiece& piece);

// The queue that will draw into ctx.drawSurface (non-null), its threads started (SWGL_THREADS) and the
// surface told that it holds pending drawing; for whatever queues work (drawing, glClear).
raster::TriangleQueue& queueForDrawSurface(Context& ctx);

} // namespace swgl::context
