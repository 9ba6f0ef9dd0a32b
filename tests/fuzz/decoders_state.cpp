// Decoders of the calls that set state or send vertices: scalars straight from the input, parameter
// vectors of exactly the length the spec gives for their pname.

#include "decoder_support.h"
#include "gl_sizes.h"

namespace swgl::fuzz {

namespace {

// glBegin: what the decoders inside need to know is taken first (every query is refused inside).
void decodeBegin(Session& session, Input& in) {
    const GLenum mode = in.get<GLenum>();
    session.enterBegin();
    glBegin(mode);
}

// glClipPlane and glGetClipPlane: four doubles.
void decodeClipPlane(Session& session, Input& in) {
    const GLenum plane = in.get<GLenum>();
    if (const GLdouble* equation = session.allocateValues<GLdouble>(4, in.list<GLdouble>()))
        glClipPlane(plane, equation);
}

void decodeGetClipPlane(Session& session, Input& in) {
    const GLenum plane = in.get<GLenum>();
    if (GLdouble* equation = session.allocateValues<GLdouble>(4)) glGetClipPlane(plane, equation);
}

void decodeMultiTexCoord4fv(Session& session, Input& in) {
    const GLenum unit = in.get<GLenum>();
    if (const GLfloat* coords = session.allocateValues<GLfloat>(4, in.list<GLfloat>()))
        glMultiTexCoord4fv(unit, coords);
}

// glPolygonStipple reads a 32 x 32 bitmap through the unpack modes; glGetPolygonStipple writes one
// through the pack modes (GL 1.5 sections 3.5.2 and 6.1.8).
void decodePolygonStipple(Session& session, Input& in) {
    const std::vector<uint8_t> pattern = in.blob();
    size_t bytes = 0;
    if (!clientImageBytes(session, false, 32, 32, GL_COLOR_INDEX, GL_BITMAP, bytes)) return;
    if (const uint8_t* mask = session.allocate(bytes, pattern)) glPolygonStipple(mask);
}

void decodeGetPolygonStipple(Session& session, Input&) {
    size_t bytes = 0;
    if (!clientImageBytes(session, true, 32, 32, GL_COLOR_INDEX, GL_BITMAP, bytes)) return;
    if (uint8_t* mask = session.allocate(bytes)) glGetPolygonStipple(mask);
}

// glRectfv: two corners of two floats each.
void decodeRectfv(Session& session, Input& in) {
    const std::vector<GLfloat> corners = in.list<GLfloat>();
    const std::vector<GLfloat> second(corners.begin() + std::min<size_t>(2, corners.size()), corners.end());
    const GLfloat* first = session.allocateValues<GLfloat>(2, corners);
    const GLfloat* other = session.allocateValues<GLfloat>(2, second);
    if (first && other) glRectfv(first, other);
}

} // namespace

const Call kStateCalls[] = {
    // Capabilities and hints.
    {"glEnable", "", scalarCall<glEnable>},
    {"glDisable", "", scalarCall<glDisable>},
    {"glIsEnabled", "", scalarCall<glIsEnabled>},
    {"glHint", "", scalarCall<glHint>},
    // Lighting and materials (GL 1.5 section 2.14).
    {"glLightf", "", scalarCall<glLightf>},
    {"glLighti", "", scalarCall<glLighti>},
    {"glLightfv", "uuF", parameterVectorCall<GLfloat, glLightfv, lightValueCount>},
    {"glLightiv", "uuI", parameterVectorCall<GLint, glLightiv, lightValueCount>},
    {"glLightModelf", "", scalarCall<glLightModelf>},
    {"glLightModeli", "", scalarCall<glLightModeli>},
    {"glLightModelfv", "uF", pnameVectorCall<GLfloat, glLightModelfv, lightModelValueCount>},
    {"glMaterialf", "", scalarCall<glMaterialf>},
    {"glMateriali", "", scalarCall<glMateriali>},
    {"glMaterialfv", "uuF", parameterVectorCall<GLfloat, glMaterialfv, materialValueCount>},
    {"glMaterialiv", "uuI", parameterVectorCall<GLint, glMaterialiv, materialValueCount>},
    {"glColorMaterial", "", scalarCall<glColorMaterial>},
    {"glShadeModel", "", scalarCall<glShadeModel>},
    // Fog, texture environment and coordinate generation.
    {"glFogf", "", scalarCall<glFogf>},
    {"glFogi", "", scalarCall<glFogi>},
    {"glFogfv", "uF", pnameVectorCall<GLfloat, glFogfv, fogValueCount>},
    {"glFogiv", "uI", pnameVectorCall<GLint, glFogiv, fogValueCount>},
    {"glTexParameterf", "", scalarCall<glTexParameterf>},
    {"glTexParameteri", "", scalarCall<glTexParameteri>},
    {"glTexParameterfv", "uuF", parameterVectorCall<GLfloat, glTexParameterfv, texParameterValueCount>},
    {"glTexParameteriv", "uuI", parameterVectorCall<GLint, glTexParameteriv, texParameterValueCount>},
    {"glTexEnvf", "", scalarCall<glTexEnvf>},
    {"glTexEnvi", "", scalarCall<glTexEnvi>},
    {"glTexEnvfv", "uuF", parameterVectorCall<GLfloat, glTexEnvfv, texEnvValueCount>},
    {"glTexEnviv", "uuI", parameterVectorCall<GLint, glTexEnviv, texEnvValueCount>},
    {"glTexGeni", "", scalarCall<glTexGeni>},
    {"glTexGenf", "", scalarCall<glTexGenf>},
    {"glTexGenfv", "uuF", parameterVectorCall<GLfloat, glTexGenfv, texGenValueCount>},
    {"glTexGendv", "uuD", parameterVectorCall<GLdouble, glTexGendv, texGenValueCount>},
    {"glPointParameterf", "", scalarCall<glPointParameterf>},
    {"glPointParameterfv", "uF", pnameVectorCall<GLfloat, glPointParameterfv, pointParameterValueCount>},
    // Pixel transfer and storage.
    {"glPixelStorei", "", clientStateCall<glPixelStorei>},
    {"glPixelStoref", "", clientStateCall<glPixelStoref>},
    {"glPixelTransferf", "", scalarCall<glPixelTransferf>},
    {"glPixelTransferi", "", scalarCall<glPixelTransferi>},
    {"glPixelZoom", "", scalarCall<glPixelZoom>},
    // Fragment operations and the framebuffer (GL 1.5 chapter 4).
    {"glBlendFunc", "", scalarCall<glBlendFunc>},
    {"glBlendFuncSeparate", "", scalarCall<glBlendFuncSeparate>},
    {"glBlendEquation", "", scalarCall<glBlendEquation>},
    {"glBlendColor", "", scalarCall<glBlendColor>},
    {"glDepthFunc", "", scalarCall<glDepthFunc>},
    {"glDepthMask", "", scalarCall<glDepthMask>},
    {"glDepthRange", "", scalarCall<glDepthRange>},
    {"glStencilFunc", "", scalarCall<glStencilFunc>},
    {"glStencilOp", "", scalarCall<glStencilOp>},
    {"glStencilMask", "", scalarCall<glStencilMask>},
    {"glAlphaFunc", "", scalarCall<glAlphaFunc>},
    {"glLogicOp", "", scalarCall<glLogicOp>},
    {"glColorMask", "", scalarCall<glColorMask>},
    {"glClearColor", "", scalarCall<glClearColor>},
    {"glClearDepth", "", scalarCall<glClearDepth>},
    {"glClearStencil", "", scalarCall<glClearStencil>},
    {"glClearAccum", "", scalarCall<glClearAccum>},
    {"glClear", "", scalarCall<glClear>},
    {"glAccum", "", scalarCall<glAccum>},
    {"glScissor", "", scalarCall<glScissor>},
    {"glViewport", "", scalarCall<glViewport>},
    {"glDrawBuffer", "", scalarCall<glDrawBuffer>},
    {"glReadBuffer", "", scalarCall<glReadBuffer>},
    // Rasterization (GL 1.5 chapter 3).
    {"glFrontFace", "", scalarCall<glFrontFace>},
    {"glCullFace", "", scalarCall<glCullFace>},
    {"glPolygonMode", "", scalarCall<glPolygonMode>},
    {"glPolygonOffset", "", scalarCall<glPolygonOffset>},
    {"glLineWidth", "", scalarCall<glLineWidth>},
    {"glPointSize", "", scalarCall<glPointSize>},
    {"glLineStipple", "", scalarCall<glLineStipple>},
    {"glPolygonStipple", "B", decodePolygonStipple},
    {"glGetPolygonStipple", "-", decodeGetPolygonStipple},
    {"glClipPlane", "uD", decodeClipPlane},
    {"glGetClipPlane", "u", decodeGetClipPlane},
    // Matrices with any floats.
    {"glMatrixMode", "", scalarCall<glMatrixMode>},
    {"glLoadIdentity", "", scalarCall<glLoadIdentity>},
    {"glLoadMatrixf", "F", fixedVectorCall<GLfloat, 16, glLoadMatrixf>},
    {"glLoadMatrixd", "D", fixedVectorCall<GLdouble, 16, glLoadMatrixd>},
    {"glMultMatrixf", "F", fixedVectorCall<GLfloat, 16, glMultMatrixf>},
    {"glLoadTransposeMatrixf", "F", fixedVectorCall<GLfloat, 16, glLoadTransposeMatrixf>},
    {"glMultTransposeMatrixd", "D", fixedVectorCall<GLdouble, 16, glMultTransposeMatrixd>},
    {"glTranslatef", "", scalarCall<glTranslatef>},
    {"glRotatef", "", scalarCall<glRotatef>},
    {"glScalef", "", scalarCall<glScalef>},
    {"glFrustum", "", scalarCall<glFrustum>},
    {"glOrtho", "", scalarCall<glOrtho>},
    {"glPushMatrix", "", scalarCall<glPushMatrix>},
    {"glPopMatrix", "", scalarCall<glPopMatrix>},
    {"glActiveTexture", "", scalarCall<glActiveTexture>},
    {"glClientActiveTexture", "", clientStateCall<glClientActiveTexture>},
    // Vertices and their attributes, inside glBegin/glEnd or not.
    {"glBegin", "u", decodeBegin},
    {"glEnd", "", scalarCall<glEnd>},
    {"glVertex2f", "", scalarCall<glVertex2f>},
    {"glVertex3f", "", scalarCall<glVertex3f>},
    {"glVertex4f", "", scalarCall<glVertex4f>},
    {"glVertex4d", "", scalarCall<glVertex4d>},
    {"glVertex2i", "", scalarCall<glVertex2i>},
    {"glVertex3fv", "F", fixedVectorCall<GLfloat, 3, glVertex3fv>},
    {"glVertex4sv", "S", fixedVectorCall<GLshort, 4, glVertex4sv>},
    {"glColor3f", "", scalarCall<glColor3f>},
    {"glColor4f", "", scalarCall<glColor4f>},
    {"glColor4ub", "", scalarCall<glColor4ub>},
    {"glColor3us", "", scalarCall<glColor3us>},
    {"glColor4iv", "I", fixedVectorCall<GLint, 4, glColor4iv>},
    {"glColor4fv", "F", fixedVectorCall<GLfloat, 4, glColor4fv>},
    {"glNormal3f", "", scalarCall<glNormal3f>},
    {"glNormal3b", "", scalarCall<glNormal3b>},
    {"glNormal3fv", "F", fixedVectorCall<GLfloat, 3, glNormal3fv>},
    {"glTexCoord1f", "", scalarCall<glTexCoord1f>},
    {"glTexCoord2f", "", scalarCall<glTexCoord2f>},
    {"glTexCoord3f", "", scalarCall<glTexCoord3f>},
    {"glTexCoord4f", "", scalarCall<glTexCoord4f>},
    {"glTexCoord2fv", "F", fixedVectorCall<GLfloat, 2, glTexCoord2fv>},
    {"glMultiTexCoord4fv", "uF", decodeMultiTexCoord4fv},
    {"glSecondaryColor3f", "", scalarCall<glSecondaryColor3f>},
    {"glSecondaryColor3ubv", "C", fixedVectorCall<GLubyte, 3, glSecondaryColor3ubv>},
    {"glFogCoordf", "", scalarCall<glFogCoordf>},
    {"glEdgeFlag", "", scalarCall<glEdgeFlag>},
    {"glIndexf", "", scalarCall<glIndexf>},
    {"glRectf", "", scalarCall<glRectf>},
    {"glRectfv", "F", decodeRectfv},
    {"glRasterPos4f", "", scalarCall<glRasterPos4f>},
    {"glRasterPos2i", "", scalarCall<glRasterPos2i>},
    {"glRasterPos3fv", "F", fixedVectorCall<GLfloat, 3, glRasterPos3fv>},
    {"glWindowPos3f", "", scalarCall<glWindowPos3f>},
    {"glWindowPos2i", "", scalarCall<glWindowPos2i>},
    // Attribute stacks.
    {"glPushAttrib", "", scalarCall<glPushAttrib>},
    {"glPopAttrib", "", scalarCall<glPopAttrib>},
    {"glPushClientAttrib", "", scalarCall<glPushClientAttrib>},
    {"glPopClientAttrib", "", clientStateCall<glPopClientAttrib>},
    {"glFlush", "", scalarCall<glFlush>},
    {"glFinish", "", scalarCall<glFinish>},
};
const size_t kStateCallCount = std::size(kStateCalls);

} // namespace swgl::fuzz
