// glBegin/glEnd and every variant of glVertex, glColor, glNormal, glTexCoord, glMultiTexCoord,
// glEdgeFlag and glRect (GL 1.5 sections 2.6-2.7, 2.10). All are compiled into display lists.

#include "context/attribute_conversion.h"
#include "context/begin_end.h"
#include "context/submit.h"

#include <GL/gl.h>
#include <GL/glext.h>

using namespace swgl;
using namespace swgl::context;

namespace {

bool isPrimitiveMode(GLenum mode) {
    return mode <= GL_POLYGON;
}

void vertex(float x, float y, float z, float w) {
    submit([=](Context& ctx) {
        // A vertex outside glBegin/glEnd has no defined effect; GL raises no error for it.
        if (!ctx.insideBeginEnd) return;
        const CurrentState& current = ctx.current;
        batchForNextVertex(ctx).append({x, y, z, w}, current.color, current.secondaryColor, current.fogCoord,
                                       current.normal, current.texCoord, current.edgeFlag);
    });
}

void color(float r, float g, float b, float a) {
    submit([=](Context& ctx) {
        ctx.current.color = {r, g, b, a};
        trackColorMaterial(ctx);
    });
}

void normal(float x, float y, float z) {
    submit([=](Context& ctx) { ctx.current.normal = {x, y, z}; });
}

void texCoord(float s, float t, float r, float q) {
    submit([=](Context& ctx) { ctx.current.texCoord = {s, t, r, q}; });
}

void multiTexCoord(GLenum target, float s, float t, float r, float q) {
    submit([=](Context& ctx) {
        // One texture unit (GL_MAX_TEXTURE_UNITS = 1 for now): other units' coordinates are not kept.
        if (target < GL_TEXTURE0 || target > GL_TEXTURE31) return setError(ctx, GL_INVALID_ENUM);
        if (target == GL_TEXTURE0) ctx.current.texCoord = {s, t, r, q};
    });
}

void edgeFlag(bool flag) {
    submit([=](Context& ctx) { ctx.current.edgeFlag = flag; });
}

void begin(GLenum mode) {
    submit([=](Context& ctx) {
        if (ctx.insideBeginEnd) return setError(ctx, GL_INVALID_OPERATION);
        if (!isPrimitiveMode(mode)) return setError(ctx, GL_INVALID_ENUM);
        ctx.insideBeginEnd = true;
        beginPrimitive(ctx, mode);
    });
}

void end() {
    submit([](Context& ctx) {
        if (!ctx.insideBeginEnd) return setError(ctx, GL_INVALID_OPERATION);
        ctx.insideBeginEnd = false;
        endPrimitive(ctx);
    });
}

// glRect is four vertices at z = 0 (GL 1.5 section 2.10 says as a GL_POLYGON). Mesa 22 draws them as
// GL_QUADS, split along the 1-3 diagonal where a polygon's fan splits along 0-2: the same pixels, but
// feedback returns the triangles, so ours are Mesa's (measured with glFeedbackBuffer).
void rect(float x1, float y1, float x2, float y2) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        const CurrentState& current = ctx.current;
        ctx.batch.clear();
        const Vec4 corners[4] = {{x1, y1, 0, 1}, {x2, y1, 0, 1}, {x2, y2, 0, 1}, {x1, y2, 0, 1}};
        for (const Vec4& corner : corners)
            ctx.batch.append(corner, current.color, current.secondaryColor, current.fogCoord, current.normal,
                             current.texCoord, current.edgeFlag);
        flushBatch(ctx, GL_QUADS);
    });
}

} // namespace

extern "C" {

void glBegin(GLenum mode) {
    begin(mode);
}
void glEnd() {
    end();
}

void glEdgeFlag(GLboolean flag) {
    edgeFlag(flag != GL_FALSE);
}
void glEdgeFlagv(const GLboolean* flag) {
    if (flag) edgeFlag(*flag != GL_FALSE);
}

void glRectf(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2) {
    rect(x1, y1, x2, y2);
}
void glRectd(GLdouble x1, GLdouble y1, GLdouble x2, GLdouble y2) {
    rect(asFloat(x1), asFloat(y1), asFloat(x2), asFloat(y2));
}
void glRecti(GLint x1, GLint y1, GLint x2, GLint y2) {
    rect(asFloat(x1), asFloat(y1), asFloat(x2), asFloat(y2));
}
void glRects(GLshort x1, GLshort y1, GLshort x2, GLshort y2) {
    rect(asFloat(x1), asFloat(y1), asFloat(x2), asFloat(y2));
}
void glRectfv(const GLfloat* v1, const GLfloat* v2) {
    if (v1 && v2) rect(v1[0], v1[1], v2[0], v2[1]);
}
void glRectdv(const GLdouble* v1, const GLdouble* v2) {
    if (v1 && v2) rect(asFloat(v1[0]), asFloat(v1[1]), asFloat(v2[0]), asFloat(v2[1]));
}
void glRectiv(const GLint* v1, const GLint* v2) {
    if (v1 && v2) rect(asFloat(v1[0]), asFloat(v1[1]), asFloat(v2[0]), asFloat(v2[1]));
}
void glRectsv(const GLshort* v1, const GLshort* v2) {
    if (v1 && v2) rect(asFloat(v1[0]), asFloat(v1[1]), asFloat(v2[0]), asFloat(v2[1]));
}

void glVertex2s(GLshort x, GLshort y) {
    vertex(asFloat(x), asFloat(y), 0.0f, 1.0f);
}
void glVertex2sv(const GLshort* v) {
    if (!v) return;
    vertex(asFloat(v[0]), asFloat(v[1]), 0.0f, 1.0f);
}
void glVertex2i(GLint x, GLint y) {
    vertex(asFloat(x), asFloat(y), 0.0f, 1.0f);
}
void glVertex2iv(const GLint* v) {
    if (!v) return;
    vertex(asFloat(v[0]), asFloat(v[1]), 0.0f, 1.0f);
}
void glVertex2f(GLfloat x, GLfloat y) {
    vertex(asFloat(x), asFloat(y), 0.0f, 1.0f);
}
void glVertex2fv(const GLfloat* v) {
    if (!v) return;
    vertex(asFloat(v[0]), asFloat(v[1]), 0.0f, 1.0f);
}
void glVertex2d(GLdouble x, GLdouble y) {
    vertex(asFloat(x), asFloat(y), 0.0f, 1.0f);
}
void glVertex2dv(const GLdouble* v) {
    if (!v) return;
    vertex(asFloat(v[0]), asFloat(v[1]), 0.0f, 1.0f);
}
void glVertex3s(GLshort x, GLshort y, GLshort z) {
    vertex(asFloat(x), asFloat(y), asFloat(z), 1.0f);
}
void glVertex3sv(const GLshort* v) {
    if (!v) return;
    vertex(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), 1.0f);
}
void glVertex3i(GLint x, GLint y, GLint z) {
    vertex(asFloat(x), asFloat(y), asFloat(z), 1.0f);
}
void glVertex3iv(const GLint* v) {
    if (!v) return;
    vertex(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), 1.0f);
}
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) {
    vertex(asFloat(x), asFloat(y), asFloat(z), 1.0f);
}
void glVertex3fv(const GLfloat* v) {
    if (!v) return;
    vertex(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), 1.0f);
}
void glVertex3d(GLdouble x, GLdouble y, GLdouble z) {
    vertex(asFloat(x), asFloat(y), asFloat(z), 1.0f);
}
void glVertex3dv(const GLdouble* v) {
    if (!v) return;
    vertex(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), 1.0f);
}
void glVertex4s(GLshort x, GLshort y, GLshort z, GLshort w) {
    vertex(asFloat(x), asFloat(y), asFloat(z), asFloat(w));
}
void glVertex4sv(const GLshort* v) {
    if (!v) return;
    vertex(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), asFloat(v[3]));
}
void glVertex4i(GLint x, GLint y, GLint z, GLint w) {
    vertex(asFloat(x), asFloat(y), asFloat(z), asFloat(w));
}
void glVertex4iv(const GLint* v) {
    if (!v) return;
    vertex(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), asFloat(v[3]));
}
void glVertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) {
    vertex(asFloat(x), asFloat(y), asFloat(z), asFloat(w));
}
void glVertex4fv(const GLfloat* v) {
    if (!v) return;
    vertex(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), asFloat(v[3]));
}
void glVertex4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
    vertex(asFloat(x), asFloat(y), asFloat(z), asFloat(w));
}
void glVertex4dv(const GLdouble* v) {
    if (!v) return;
    vertex(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), asFloat(v[3]));
}
void glColor3b(GLbyte r, GLbyte g, GLbyte b) {
    color(normalized(r), normalized(g), normalized(b), 1.0f);
}
void glColor3bv(const GLbyte* v) {
    if (!v) return;
    color(normalized(v[0]), normalized(v[1]), normalized(v[2]), 1.0f);
}
void glColor3s(GLshort r, GLshort g, GLshort b) {
    color(normalized(r), normalized(g), normalized(b), 1.0f);
}
void glColor3sv(const GLshort* v) {
    if (!v) return;
    color(normalized(v[0]), normalized(v[1]), normalized(v[2]), 1.0f);
}
void glColor3i(GLint r, GLint g, GLint b) {
    color(normalized(r), normalized(g), normalized(b), 1.0f);
}
void glColor3iv(const GLint* v) {
    if (!v) return;
    color(normalized(v[0]), normalized(v[1]), normalized(v[2]), 1.0f);
}
void glColor3f(GLfloat r, GLfloat g, GLfloat b) {
    color(asFloat(r), asFloat(g), asFloat(b), 1.0f);
}
void glColor3fv(const GLfloat* v) {
    if (!v) return;
    color(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), 1.0f);
}
void glColor3d(GLdouble r, GLdouble g, GLdouble b) {
    color(asFloat(r), asFloat(g), asFloat(b), 1.0f);
}
void glColor3dv(const GLdouble* v) {
    if (!v) return;
    color(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), 1.0f);
}
void glColor3ub(GLubyte r, GLubyte g, GLubyte b) {
    color(normalized(r), normalized(g), normalized(b), 1.0f);
}
void glColor3ubv(const GLubyte* v) {
    if (!v) return;
    color(normalized(v[0]), normalized(v[1]), normalized(v[2]), 1.0f);
}
void glColor3us(GLushort r, GLushort g, GLushort b) {
    color(normalized(r), normalized(g), normalized(b), 1.0f);
}
void glColor3usv(const GLushort* v) {
    if (!v) return;
    color(normalized(v[0]), normalized(v[1]), normalized(v[2]), 1.0f);
}
void glColor3ui(GLuint r, GLuint g, GLuint b) {
    color(normalized(r), normalized(g), normalized(b), 1.0f);
}
void glColor3uiv(const GLuint* v) {
    if (!v) return;
    color(normalized(v[0]), normalized(v[1]), normalized(v[2]), 1.0f);
}
void glColor4b(GLbyte r, GLbyte g, GLbyte b, GLbyte a) {
    color(normalized(r), normalized(g), normalized(b), normalized(a));
}
void glColor4bv(const GLbyte* v) {
    if (!v) return;
    color(normalized(v[0]), normalized(v[1]), normalized(v[2]), normalized(v[3]));
}
void glColor4s(GLshort r, GLshort g, GLshort b, GLshort a) {
    color(normalized(r), normalized(g), normalized(b), normalized(a));
}
void glColor4sv(const GLshort* v) {
    if (!v) return;
    color(normalized(v[0]), normalized(v[1]), normalized(v[2]), normalized(v[3]));
}
void glColor4i(GLint r, GLint g, GLint b, GLint a) {
    color(normalized(r), normalized(g), normalized(b), normalized(a));
}
void glColor4iv(const GLint* v) {
    if (!v) return;
    color(normalized(v[0]), normalized(v[1]), normalized(v[2]), normalized(v[3]));
}
void glColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
    color(asFloat(r), asFloat(g), asFloat(b), asFloat(a));
}
void glColor4fv(const GLfloat* v) {
    if (!v) return;
    color(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), asFloat(v[3]));
}
void glColor4d(GLdouble r, GLdouble g, GLdouble b, GLdouble a) {
    color(asFloat(r), asFloat(g), asFloat(b), asFloat(a));
}
void glColor4dv(const GLdouble* v) {
    if (!v) return;
    color(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), asFloat(v[3]));
}
void glColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) {
    color(normalized(r), normalized(g), normalized(b), normalized(a));
}
void glColor4ubv(const GLubyte* v) {
    if (!v) return;
    color(normalized(v[0]), normalized(v[1]), normalized(v[2]), normalized(v[3]));
}
void glColor4us(GLushort r, GLushort g, GLushort b, GLushort a) {
    color(normalized(r), normalized(g), normalized(b), normalized(a));
}
void glColor4usv(const GLushort* v) {
    if (!v) return;
    color(normalized(v[0]), normalized(v[1]), normalized(v[2]), normalized(v[3]));
}
void glColor4ui(GLuint r, GLuint g, GLuint b, GLuint a) {
    color(normalized(r), normalized(g), normalized(b), normalized(a));
}
void glColor4uiv(const GLuint* v) {
    if (!v) return;
    color(normalized(v[0]), normalized(v[1]), normalized(v[2]), normalized(v[3]));
}
void glNormal3b(GLbyte nx, GLbyte ny, GLbyte nz) {
    normal(normalized(nx), normalized(ny), normalized(nz));
}
void glNormal3bv(const GLbyte* v) {
    if (!v) return;
    normal(normalized(v[0]), normalized(v[1]), normalized(v[2]));
}
void glNormal3s(GLshort nx, GLshort ny, GLshort nz) {
    normal(normalized(nx), normalized(ny), normalized(nz));
}
void glNormal3sv(const GLshort* v) {
    if (!v) return;
    normal(normalized(v[0]), normalized(v[1]), normalized(v[2]));
}
void glNormal3i(GLint nx, GLint ny, GLint nz) {
    normal(normalized(nx), normalized(ny), normalized(nz));
}
void glNormal3iv(const GLint* v) {
    if (!v) return;
    normal(normalized(v[0]), normalized(v[1]), normalized(v[2]));
}
void glNormal3f(GLfloat nx, GLfloat ny, GLfloat nz) {
    normal(asFloat(nx), asFloat(ny), asFloat(nz));
}
void glNormal3fv(const GLfloat* v) {
    if (!v) return;
    normal(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]));
}
void glNormal3d(GLdouble nx, GLdouble ny, GLdouble nz) {
    normal(asFloat(nx), asFloat(ny), asFloat(nz));
}
void glNormal3dv(const GLdouble* v) {
    if (!v) return;
    normal(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]));
}
void glTexCoord1s(GLshort s) {
    texCoord(asFloat(s), 0.0f, 0.0f, 1.0f);
}
void glTexCoord1sv(const GLshort* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), 0.0f, 0.0f, 1.0f);
}
void glTexCoord1i(GLint s) {
    texCoord(asFloat(s), 0.0f, 0.0f, 1.0f);
}
void glTexCoord1iv(const GLint* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), 0.0f, 0.0f, 1.0f);
}
void glTexCoord1f(GLfloat s) {
    texCoord(asFloat(s), 0.0f, 0.0f, 1.0f);
}
void glTexCoord1fv(const GLfloat* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), 0.0f, 0.0f, 1.0f);
}
void glTexCoord1d(GLdouble s) {
    texCoord(asFloat(s), 0.0f, 0.0f, 1.0f);
}
void glTexCoord1dv(const GLdouble* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), 0.0f, 0.0f, 1.0f);
}
void glTexCoord2s(GLshort s, GLshort t) {
    texCoord(asFloat(s), asFloat(t), 0.0f, 1.0f);
}
void glTexCoord2sv(const GLshort* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), asFloat(v[1]), 0.0f, 1.0f);
}
void glTexCoord2i(GLint s, GLint t) {
    texCoord(asFloat(s), asFloat(t), 0.0f, 1.0f);
}
void glTexCoord2iv(const GLint* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), asFloat(v[1]), 0.0f, 1.0f);
}
void glTexCoord2f(GLfloat s, GLfloat t) {
    texCoord(asFloat(s), asFloat(t), 0.0f, 1.0f);
}
void glTexCoord2fv(const GLfloat* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), asFloat(v[1]), 0.0f, 1.0f);
}
void glTexCoord2d(GLdouble s, GLdouble t) {
    texCoord(asFloat(s), asFloat(t), 0.0f, 1.0f);
}
void glTexCoord2dv(const GLdouble* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), asFloat(v[1]), 0.0f, 1.0f);
}
void glTexCoord3s(GLshort s, GLshort t, GLshort r) {
    texCoord(asFloat(s), asFloat(t), asFloat(r), 1.0f);
}
void glTexCoord3sv(const GLshort* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), 1.0f);
}
void glTexCoord3i(GLint s, GLint t, GLint r) {
    texCoord(asFloat(s), asFloat(t), asFloat(r), 1.0f);
}
void glTexCoord3iv(const GLint* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), 1.0f);
}
void glTexCoord3f(GLfloat s, GLfloat t, GLfloat r) {
    texCoord(asFloat(s), asFloat(t), asFloat(r), 1.0f);
}
void glTexCoord3fv(const GLfloat* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), 1.0f);
}
void glTexCoord3d(GLdouble s, GLdouble t, GLdouble r) {
    texCoord(asFloat(s), asFloat(t), asFloat(r), 1.0f);
}
void glTexCoord3dv(const GLdouble* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), 1.0f);
}
void glTexCoord4s(GLshort s, GLshort t, GLshort r, GLshort q) {
    texCoord(asFloat(s), asFloat(t), asFloat(r), asFloat(q));
}
void glTexCoord4sv(const GLshort* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), asFloat(v[3]));
}
void glTexCoord4i(GLint s, GLint t, GLint r, GLint q) {
    texCoord(asFloat(s), asFloat(t), asFloat(r), asFloat(q));
}
void glTexCoord4iv(const GLint* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), asFloat(v[3]));
}
void glTexCoord4f(GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
    texCoord(asFloat(s), asFloat(t), asFloat(r), asFloat(q));
}
void glTexCoord4fv(const GLfloat* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), asFloat(v[3]));
}
void glTexCoord4d(GLdouble s, GLdouble t, GLdouble r, GLdouble q) {
    texCoord(asFloat(s), asFloat(t), asFloat(r), asFloat(q));
}
void glTexCoord4dv(const GLdouble* v) {
    if (!v) return;
    texCoord(asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), asFloat(v[3]));
}
void glMultiTexCoord1s(GLenum target, GLshort s) {
    multiTexCoord(target, asFloat(s), 0.0f, 0.0f, 1.0f);
}
void glMultiTexCoord1sv(GLenum target, const GLshort* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), 0.0f, 0.0f, 1.0f);
}
void glMultiTexCoord1i(GLenum target, GLint s) {
    multiTexCoord(target, asFloat(s), 0.0f, 0.0f, 1.0f);
}
void glMultiTexCoord1iv(GLenum target, const GLint* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), 0.0f, 0.0f, 1.0f);
}
void glMultiTexCoord1f(GLenum target, GLfloat s) {
    multiTexCoord(target, asFloat(s), 0.0f, 0.0f, 1.0f);
}
void glMultiTexCoord1fv(GLenum target, const GLfloat* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), 0.0f, 0.0f, 1.0f);
}
void glMultiTexCoord1d(GLenum target, GLdouble s) {
    multiTexCoord(target, asFloat(s), 0.0f, 0.0f, 1.0f);
}
void glMultiTexCoord1dv(GLenum target, const GLdouble* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), 0.0f, 0.0f, 1.0f);
}
void glMultiTexCoord2s(GLenum target, GLshort s, GLshort t) {
    multiTexCoord(target, asFloat(s), asFloat(t), 0.0f, 1.0f);
}
void glMultiTexCoord2sv(GLenum target, const GLshort* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), asFloat(v[1]), 0.0f, 1.0f);
}
void glMultiTexCoord2i(GLenum target, GLint s, GLint t) {
    multiTexCoord(target, asFloat(s), asFloat(t), 0.0f, 1.0f);
}
void glMultiTexCoord2iv(GLenum target, const GLint* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), asFloat(v[1]), 0.0f, 1.0f);
}
void glMultiTexCoord2f(GLenum target, GLfloat s, GLfloat t) {
    multiTexCoord(target, asFloat(s), asFloat(t), 0.0f, 1.0f);
}
void glMultiTexCoord2fv(GLenum target, const GLfloat* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), asFloat(v[1]), 0.0f, 1.0f);
}
void glMultiTexCoord2d(GLenum target, GLdouble s, GLdouble t) {
    multiTexCoord(target, asFloat(s), asFloat(t), 0.0f, 1.0f);
}
void glMultiTexCoord2dv(GLenum target, const GLdouble* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), asFloat(v[1]), 0.0f, 1.0f);
}
void glMultiTexCoord3s(GLenum target, GLshort s, GLshort t, GLshort r) {
    multiTexCoord(target, asFloat(s), asFloat(t), asFloat(r), 1.0f);
}
void glMultiTexCoord3sv(GLenum target, const GLshort* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), 1.0f);
}
void glMultiTexCoord3i(GLenum target, GLint s, GLint t, GLint r) {
    multiTexCoord(target, asFloat(s), asFloat(t), asFloat(r), 1.0f);
}
void glMultiTexCoord3iv(GLenum target, const GLint* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), 1.0f);
}
void glMultiTexCoord3f(GLenum target, GLfloat s, GLfloat t, GLfloat r) {
    multiTexCoord(target, asFloat(s), asFloat(t), asFloat(r), 1.0f);
}
void glMultiTexCoord3fv(GLenum target, const GLfloat* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), 1.0f);
}
void glMultiTexCoord3d(GLenum target, GLdouble s, GLdouble t, GLdouble r) {
    multiTexCoord(target, asFloat(s), asFloat(t), asFloat(r), 1.0f);
}
void glMultiTexCoord3dv(GLenum target, const GLdouble* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), 1.0f);
}
void glMultiTexCoord4s(GLenum target, GLshort s, GLshort t, GLshort r, GLshort q) {
    multiTexCoord(target, asFloat(s), asFloat(t), asFloat(r), asFloat(q));
}
void glMultiTexCoord4sv(GLenum target, const GLshort* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), asFloat(v[3]));
}
void glMultiTexCoord4i(GLenum target, GLint s, GLint t, GLint r, GLint q) {
    multiTexCoord(target, asFloat(s), asFloat(t), asFloat(r), asFloat(q));
}
void glMultiTexCoord4iv(GLenum target, const GLint* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), asFloat(v[3]));
}
void glMultiTexCoord4f(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
    multiTexCoord(target, asFloat(s), asFloat(t), asFloat(r), asFloat(q));
}
void glMultiTexCoord4fv(GLenum target, const GLfloat* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), asFloat(v[3]));
}
void glMultiTexCoord4d(GLenum target, GLdouble s, GLdouble t, GLdouble r, GLdouble q) {
    multiTexCoord(target, asFloat(s), asFloat(t), asFloat(r), asFloat(q));
}
void glMultiTexCoord4dv(GLenum target, const GLdouble* v) {
    if (!v) return;
    multiTexCoord(target, asFloat(v[0]), asFloat(v[1]), asFloat(v[2]), asFloat(v[3]));
}

} // extern "C"
