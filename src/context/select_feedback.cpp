#include "context/select_feedback.h"

#include "context/context.h"
#include "geometry/primitive_recorder.h"

#include <algorithm>
#include <cstdint>

namespace swgl::context {

namespace {

// What one feedback vertex holds for each type (GL 1.5 table 5.2); colours are RGBA (k = 4).
struct FeedbackLayout {
    GLenum type;
    bool z, w, color, texture;
};

constexpr FeedbackLayout kFeedbackLayouts[] = {
    {GL_2D, false, false, false, false},           {GL_3D, true, false, false, false},
    {GL_3D_COLOR, true, false, true, false},       {GL_3D_COLOR_TEXTURE, true, false, true, true},
    {GL_4D_COLOR_TEXTURE, true, true, true, true},
};

const FeedbackLayout* findLayout(GLenum type) {
    for (const FeedbackLayout& layout : kFeedbackLayouts)
        if (layout.type == type) return &layout;
    return nullptr;
}

// ---------------------------------------------------------------- selection

// Mesa scales window depths by (float)~0u = 2^32 in float and converts through a 64-bit integer, so
// depth 1.0 wraps to 0 in the record (measured: a hit at the far plane reads max 0).
GLuint scaledDepth(float z) {
    return static_cast<GLuint>(static_cast<int64_t>(z * 4294967296.0f));
}

void writeSelectionWord(SelectionState& selection, GLuint value) {
    if (selection.written < selection.size && selection.buffer) selection.buffer[selection.written] = value;
    ++selection.written;
}

void updateHit(SelectionState& selection, float z) {
    selection.hitFlag = true;
    selection.hitMinZ = std::min(selection.hitMinZ, z);
    selection.hitMaxZ = std::max(selection.hitMaxZ, z);
}

// Section 5.2: the name count, min and max depth, then the names, bottom of the stack first.
void writeHitRecord(SelectionState& selection) {
    writeSelectionWord(selection, GLuint(selection.names.size()));
    writeSelectionWord(selection, scaledDepth(selection.hitMinZ));
    writeSelectionWord(selection, scaledDepth(selection.hitMaxZ));
    for (GLuint name : selection.names)
        writeSelectionWord(selection, name);
    ++selection.hits;
    selection.hitFlag = false;
    selection.hitMinZ = 1.0f;
    selection.hitMaxZ = -1.0f;
}

void writePendingHit(SelectionState& selection) {
    if (selection.hitFlag) writeHitRecord(selection);
}

class SelectionRecorder final : public geometry::PrimitiveRecorder {
  public:
    explicit SelectionRecorder(SelectionState& selection) : selection_(selection) {}
    void point(const raster::RasterVertex& v) override { updateHit(selection_, v.z); }
    void line(const raster::RasterVertex& a, const raster::RasterVertex& b, bool) override {
        updateHit(selection_, a.z);
        updateHit(selection_, b.z);
    }
    void triangle(const raster::RasterVertex& a, const raster::RasterVertex& b,
                  const raster::RasterVertex& c) override {
        for (const raster::RasterVertex* v : {&a, &b, &c})
            updateHit(selection_, v->z);
    }

  private:
    SelectionState& selection_;
};

// ---------------------------------------------------------------- feedback

// One vertex's values as feedback returns them: window x, y (y up), z, clip w, RGBA, STRQ.
struct FeedbackVertex {
    float window[4];
    float color[4];
    float texCoord[4];
};

void writeFeedbackValue(FeedbackState& feedback, GLfloat value) {
    if (feedback.written < feedback.size && feedback.buffer) feedback.buffer[feedback.written] = value;
    ++feedback.written;
}

void writeFeedbackVertex(FeedbackState& feedback, const FeedbackVertex& vertex) {
    const FeedbackLayout& layout = *findLayout(feedback.type);
    const int positions = layout.w ? 4 : layout.z ? 3 : 2;
    for (int i = 0; i < positions; ++i)
        writeFeedbackValue(feedback, vertex.window[i]);
    for (int i = 0; layout.color && i < 4; ++i)
        writeFeedbackValue(feedback, vertex.color[i]);
    for (int i = 0; layout.texture && i < 4; ++i)
        writeFeedbackValue(feedback, vertex.texCoord[i]);
}

// Mesa returns w as 1 / (1 / w) from its window vertices, as this does from invW.
FeedbackVertex feedbackVertexOf(const raster::RasterVertex& v) {
    const float* color = v.varyings + geometry::kColorVarying;
    const float* texCoord = v.varyings + geometry::kTexCoordVarying;
    return {{v.x, v.y, v.z, 1.0f / v.invW},
            {color[0], color[1], color[2], color[3]},
            {texCoord[0], texCoord[1], texCoord[2], texCoord[3]}};
}

class FeedbackRecorder final : public geometry::PrimitiveRecorder {
  public:
    explicit FeedbackRecorder(FeedbackState& feedback) : feedback_(feedback) {}
    void point(const raster::RasterVertex& v) override {
        writeFeedbackValue(feedback_, GL_POINT_TOKEN);
        writeFeedbackVertex(feedback_, feedbackVertexOf(v));
    }
    void line(const raster::RasterVertex& a, const raster::RasterVertex& b, bool resetStipple) override {
        writeFeedbackValue(feedback_, resetStipple ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN);
        writeFeedbackVertex(feedback_, feedbackVertexOf(a));
        writeFeedbackVertex(feedback_, feedbackVertexOf(b));
    }
    // gallium hands feedback triangles, never larger polygons: a quad is two GL_POLYGON_TOKENs of 3.
    void triangle(const raster::RasterVertex& a, const raster::RasterVertex& b,
                  const raster::RasterVertex& c) override {
        writeFeedbackValue(feedback_, GL_POLYGON_TOKEN);
        writeFeedbackValue(feedback_, 3.0f);
        for (const raster::RasterVertex* v : {&a, &b, &c})
            writeFeedbackVertex(feedback_, feedbackVertexOf(*v));
    }

  private:
    FeedbackState& feedback_;
};

// Leaving a mode (section 5.2-5.3): the value glRenderMode returns, the buffer rewound.
GLint leaveRenderMode(RenderModeState& state) {
    GLint result = 0;
    if (state.mode == GL_SELECT) {
        SelectionState& selection = state.selection;
        writePendingHit(selection);
        result = selection.written > selection.size ? -1 : selection.hits;
        selection.written = 0;
        selection.hits = 0;
        selection.names.clear();
    } else if (state.mode == GL_FEEDBACK) {
        FeedbackState& feedback = state.feedback;
        result = feedback.written > feedback.size ? -1 : feedback.written;
        feedback.written = 0;
    }
    return result;
}

} // namespace

bool isRenderMode(GLenum mode) {
    return mode == GL_RENDER || mode == GL_SELECT || mode == GL_FEEDBACK;
}

bool isFeedbackType(GLenum type) {
    return findLayout(type) != nullptr;
}

bool feedbackHasTexCoords(GLenum type) {
    const FeedbackLayout* layout = findLayout(type);
    return layout && layout->texture;
}

GLint switchRenderMode(Context& ctx, GLenum mode) {
    RenderModeState& state = ctx.renderMode;
    const GLint result = leaveRenderMode(state);
    if ((mode == GL_SELECT && state.selection.size == 0) || (mode == GL_FEEDBACK && state.feedback.size == 0))
        setError(ctx, GL_INVALID_OPERATION);
    state.mode = mode;
    ctx.dirty |= kDirtyTexture; // feedback may want texture coordinates (pipeline.recordTexCoords)
    return result;
}

void setSelectBuffer(Context& ctx, GLsizei size, GLuint* buffer) {
    SelectionState& selection = ctx.renderMode.selection;
    selection.buffer = buffer;
    selection.size = size;
    selection.written = 0;
    selection.hits = 0;
    selection.hitFlag = false;
    selection.hitMinZ = 1.0f;
    selection.hitMaxZ = 0.0f;
}

void setFeedbackBuffer(Context& ctx, GLsizei size, GLenum type, GLfloat* buffer) {
    FeedbackState& feedback = ctx.renderMode.feedback;
    feedback.buffer = buffer;
    feedback.size = size;
    feedback.type = type;
    feedback.written = 0;
    ctx.dirty |= kDirtyTexture;
}

void initNames(Context& ctx) {
    SelectionState& selection = ctx.renderMode.selection;
    if (ctx.renderMode.mode == GL_SELECT) writePendingHit(selection);
    selection.names.clear();
    selection.hitFlag = false;
    selection.hitMinZ = 1.0f;
    selection.hitMaxZ = 0.0f;
}

void pushName(Context& ctx, GLuint name) {
    if (ctx.renderMode.mode != GL_SELECT) return;
    SelectionState& selection = ctx.renderMode.selection;
    writePendingHit(selection);
    if (selection.names.size() >= kMaxNameStackDepth) return setError(ctx, GL_STACK_OVERFLOW);
    selection.names.push_back(name);
}

void popName(Context& ctx) {
    if (ctx.renderMode.mode != GL_SELECT) return;
    SelectionState& selection = ctx.renderMode.selection;
    writePendingHit(selection);
    if (selection.names.empty()) return setError(ctx, GL_STACK_UNDERFLOW);
    selection.names.pop_back();
}

void loadName(Context& ctx, GLuint name) {
    if (ctx.renderMode.mode != GL_SELECT) return;
    SelectionState& selection = ctx.renderMode.selection;
    if (selection.names.empty()) return setError(ctx, GL_INVALID_OPERATION);
    writePendingHit(selection);
    selection.names.back() = name;
}

void passThrough(Context& ctx, GLfloat token) {
    if (ctx.renderMode.mode != GL_FEEDBACK) return;
    writeFeedbackValue(ctx.renderMode.feedback, GL_PASS_THROUGH_TOKEN);
    writeFeedbackValue(ctx.renderMode.feedback, token);
}

void recordRasterPosHit(Context& ctx) {
    if (ctx.renderMode.mode == GL_SELECT && ctx.rasterPos.valid)
        updateHit(ctx.renderMode.selection, ctx.rasterPos.windowPos.z);
}

bool pixelsAreRendered(Context& ctx, GLenum feedbackToken) {
    if (ctx.renderMode.mode == GL_RENDER) return true;
    const RasterPosState& raster = ctx.rasterPos;
    if (ctx.renderMode.mode == GL_FEEDBACK && raster.valid) {
        FeedbackState& feedback = ctx.renderMode.feedback;
        writeFeedbackValue(feedback, GLfloat(feedbackToken));
        const Vec4 &p = raster.windowPos, &c = raster.color, &t = raster.texCoord;
        writeFeedbackVertex(feedback, {{p.x, p.y, p.z, p.w}, {c.x, c.y, c.z, c.w}, {t.x, t.y, t.z, t.w}});
    }
    return false;
}

void recordBatchForRenderMode(Context& ctx, GLenum mode, geometry::PrimitivePiece& piece) {
    const auto type = static_cast<geometry::PrimitiveType>(mode);
    if (ctx.renderMode.mode == GL_SELECT) {
        SelectionRecorder recorder(ctx.renderMode.selection);
        geometry::recordBatch(type, ctx.batch, ctx.pipeline, ctx.scratch, recorder, piece);
    } else {
        FeedbackRecorder recorder(ctx.renderMode.feedback);
        geometry::recordBatch(type, ctx.batch, ctx.pipeline, ctx.scratch, recorder, piece);
    }
}

} // namespace swgl::context
