#pragma once
// Selection and feedback (GL 1.5 sections 5.2 and 5.3): the render mode, the name stack and its hit
// records, the feedback buffer and its tokens, as Mesa 22 behaves (measured on its libOSMesa.so.8).
// The geometry stage hands each draw's primitives, clipped and in window coordinates, to a recorder
// made here (geometry::recordBatch); pixel rectangles and raster positions report here directly.

#include "geometry/pipeline.h"

#include <GL/gl.h>

#include <vector>

namespace swgl::context {

struct Context;

constexpr int kMaxNameStackDepth = 64; // GL_MAX_NAME_STACK_DEPTH, as Mesa 22 reports it

struct SelectionState {
    GLuint* buffer = nullptr;
    GLsizei size = 0;
    GLsizei written = 0; // words, counting those past the end (then glRenderMode returns -1)
    GLint hits = 0;
    bool hitFlag = false;
    float hitMinZ = 1.0f, hitMaxZ = 0.0f; // window depths of the primitives since the last record
    std::vector<GLuint> names;            // the name stack, bottom first
};

struct FeedbackState {
    GLfloat* buffer = nullptr;
    GLsizei size = 0;
    GLsizei written = 0; // values, counting those past the end (then glRenderMode returns -1)
    GLenum type = GL_2D;
};

struct RenderModeState {
    GLenum mode = GL_RENDER;
    SelectionState selection;
    FeedbackState feedback;
};

bool isRenderMode(GLenum mode);
bool isFeedbackType(GLenum type);
// Whether feedback of `type` returns texture coordinates (GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE).
bool feedbackHasTexCoords(GLenum type);

// glRenderMode after its enum check: leaves the current mode (writing the last hit record) and
// returns what glRenderMode returns: hits, feedback values, 0 from GL_RENDER, -1 after an overflow.
// Entering GL_SELECT or GL_FEEDBACK without a buffer is GL_INVALID_OPERATION; the mode still changes,
// as in Mesa.
GLint switchRenderMode(Context& ctx, GLenum mode);
void setSelectBuffer(Context& ctx, GLsizei size, GLuint* buffer);
void setFeedbackBuffer(Context& ctx, GLsizei size, GLenum type, GLfloat* buffer);

// The name stack. Outside GL_SELECT push, pop and load do nothing (init still empties the stack);
// each first writes the pending hit record. Errors: overflow, underflow, load with an empty stack.
void initNames(Context& ctx);
void pushName(Context& ctx, GLuint name);
void popName(Context& ctx);
void loadName(Context& ctx, GLuint name);
void passThrough(Context& ctx, GLfloat token);

// A valid raster position (glRasterPos, glWindowPos) in GL_SELECT is a hit at its depth (section 5.2).
void recordRasterPosHit(Context& ctx);
// glBitmap, glDrawPixels and glCopyPixels outside GL_RENDER: in GL_FEEDBACK their token and the raster
// position, when valid; in GL_SELECT nothing. Returns true in GL_RENDER, where they draw.
bool pixelsAreRendered(Context& ctx, GLenum feedbackToken);

// ctx.batch's primitives, `piece` of a `mode` primitive, into the selection hits or the feedback
// buffer (validated state); leaves in `piece` where the next piece starts, as drawBatchPiece does.
void recordBatchForRenderMode(Context& ctx, GLenum mode, geometry::PrimitivePiece& piece);

} // namespace swgl::context
