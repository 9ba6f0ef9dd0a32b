// GL 1.4's per-vertex secondary colour and fog coordinate (GL 1.5 sections 2.7 and 3.10):
// glSecondaryColor3*, glFogCoord*, and their EXT_secondary_color / EXT_fog_coord names. Like glColor
// they set current values, are compiled into display lists and are legal between glBegin and glEnd.
// The secondary colour is added to unlit fragments with GL_COLOR_SUM on; the fog coordinate replaces
// the eye distance when GL_FOG_COORDINATE_SOURCE is GL_FOG_COORDINATE (validate.cpp).

#include "context/attribute_conversion.h"
#include "context/submit.h"

#include <GL/gl.h>
#include <GL/glext.h>

using namespace swgl;
using namespace swgl::context;

namespace {

// Only RGB is specified; the alpha of the current secondary colour stays 1 (GL 1.5 section 2.7).
void secondaryColor(float r, float g, float b) {
    submit([=](Context& ctx) { ctx.current.secondaryColor = {r, g, b, 1.0f}; });
}

// Integer components are normalised as glColor's (table 2.9).
template <class T> void secondaryColor(T r, T g, T b) {
    secondaryColor(normalized(r), normalized(g), normalized(b));
}

template <class T> void secondaryColorv(const T* v) {
    if (v) secondaryColor(normalized(v[0]), normalized(v[1]), normalized(v[2]));
}

void fogCoord(float coordinate) {
    submit([=](Context& ctx) { ctx.current.fogCoord = coordinate; });
}

} // namespace

extern "C" {

void glSecondaryColor3b(GLbyte r, GLbyte g, GLbyte b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3bv(const GLbyte* v) {
    secondaryColorv(v);
}
void glSecondaryColor3s(GLshort r, GLshort g, GLshort b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3sv(const GLshort* v) {
    secondaryColorv(v);
}
void glSecondaryColor3i(GLint r, GLint g, GLint b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3iv(const GLint* v) {
    secondaryColorv(v);
}
void glSecondaryColor3f(GLfloat r, GLfloat g, GLfloat b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3fv(const GLfloat* v) {
    secondaryColorv(v);
}
void glSecondaryColor3d(GLdouble r, GLdouble g, GLdouble b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3dv(const GLdouble* v) {
    secondaryColorv(v);
}
void glSecondaryColor3ub(GLubyte r, GLubyte g, GLubyte b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3ubv(const GLubyte* v) {
    secondaryColorv(v);
}
void glSecondaryColor3us(GLushort r, GLushort g, GLushort b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3usv(const GLushort* v) {
    secondaryColorv(v);
}
void glSecondaryColor3ui(GLuint r, GLuint g, GLuint b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3uiv(const GLuint* v) {
    secondaryColorv(v);
}

void glSecondaryColor3bEXT(GLbyte r, GLbyte g, GLbyte b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3bvEXT(const GLbyte* v) {
    secondaryColorv(v);
}
void glSecondaryColor3sEXT(GLshort r, GLshort g, GLshort b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3svEXT(const GLshort* v) {
    secondaryColorv(v);
}
void glSecondaryColor3iEXT(GLint r, GLint g, GLint b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3ivEXT(const GLint* v) {
    secondaryColorv(v);
}
void glSecondaryColor3fEXT(GLfloat r, GLfloat g, GLfloat b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3fvEXT(const GLfloat* v) {
    secondaryColorv(v);
}
void glSecondaryColor3dEXT(GLdouble r, GLdouble g, GLdouble b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3dvEXT(const GLdouble* v) {
    secondaryColorv(v);
}
void glSecondaryColor3ubEXT(GLubyte r, GLubyte g, GLubyte b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3ubvEXT(const GLubyte* v) {
    secondaryColorv(v);
}
void glSecondaryColor3usEXT(GLushort r, GLushort g, GLushort b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3usvEXT(const GLushort* v) {
    secondaryColorv(v);
}
void glSecondaryColor3uiEXT(GLuint r, GLuint g, GLuint b) {
    secondaryColor(r, g, b);
}
void glSecondaryColor3uivEXT(const GLuint* v) {
    secondaryColorv(v);
}

void glFogCoordf(GLfloat coord) {
    fogCoord(coord);
}
void glFogCoordfv(const GLfloat* coord) {
    if (coord) fogCoord(*coord);
}
void glFogCoordd(GLdouble coord) {
    fogCoord(asFloat(coord));
}
void glFogCoorddv(const GLdouble* coord) {
    if (coord) fogCoord(asFloat(*coord));
}
void glFogCoordfEXT(GLfloat coord) {
    glFogCoordf(coord);
}
void glFogCoordfvEXT(const GLfloat* coord) {
    glFogCoordfv(coord);
}
void glFogCoorddEXT(GLdouble coord) {
    glFogCoordd(coord);
}
void glFogCoorddvEXT(const GLdouble* coord) {
    glFogCoorddv(coord);
}

} // extern "C"
