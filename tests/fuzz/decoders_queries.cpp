// Decoders of queries (into buffers of exactly the values the spec gives), evaluators, selection and
// feedback, display lists and the OSMesa calls.

#include "decoder_support.h"
#include "gl_sizes.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstring>

namespace swgl::fuzz {

namespace {

constexpr int kMaxEvalOrder = 64;   // past GL_MAX_EVAL_ORDER (30): larger orders get an empty block
constexpr int kMaxEvalStride = 256; // values between control points
constexpr int kMaxMeshPoints = 1 << 14;
constexpr int kMaxClientValues = 1 << 16; // pixel maps, select and feedback buffers, list names

void decodeGetTexLevelParameteriv(Session& session, Input& in) {
    const auto [target, level, pname] = in.args<GLenum, GLint, GLenum>();
    if (GLint* value = session.allocateValues<GLint>(1))
        glGetTexLevelParameteriv(target, level, pname, value);
}

void decodeGetString(Session&, Input& in) {
    if (const GLubyte* text = glGetString(in.get<GLenum>())) {
        volatile size_t length = std::strlen(reinterpret_cast<const char*>(text));
        (void)length;
    }
}

// Values of a glGetMap query (GL 1.5 section 6.1.9): the control points of the map's current order,
// its order (1 or 2 values) or its domain (2 or 4); nothing for an unknown target or query.
int mapQueryCount(GLenum target, GLenum query) {
    const int components = mapComponents(target);
    const bool twoDimensional = target >= GL_MAP2_COLOR_4 && target <= GL_MAP2_VERTEX_4;
    if (components == 0) return 0;
    if (query == GL_ORDER) return twoDimensional ? 2 : 1;
    if (query == GL_DOMAIN) return twoDimensional ? 4 : 2;
    if (query != GL_COEFF) return 0;
    GLint order[2] = {1, 1};
    glGetMapiv(target, GL_ORDER, order);
    return components * std::max(order[0], 0) * (twoDimensional ? std::max(order[1], 0) : 1);
}

template <class T, void (*Function)(GLenum, GLenum, T*)> void getMapCall(Session& session, Input& in) {
    const auto [target, query] = in.args<GLenum, GLenum>();
    if (T* values = session.allocateValues<T>(size_t(mapQueryCount(target, query))))
        Function(target, query, values);
}

// Control points: (order - 1) * stride + components values (GL 1.5 section 5.1); none where the
// arguments are errors. Strides past kMaxEvalStride are valid GL but would need huge blocks: such
// calls are left out (`skip`).
size_t controlValues(GLenum target, GLint stride, GLint order, bool& skip) {
    const int components = mapComponents(target);
    if (components == 0 || order < 1 || order > kMaxEvalOrder || stride < components) return 0;
    skip = skip || stride > kMaxEvalStride;
    return skip ? 0 : size_t(order - 1) * stride + components;
}

template <class T, void (*Function)(GLenum, T, T, GLint, GLint, const T*)>
void map1Call(Session& session, Input& in) {
    const auto [target, u1, u2, stride, order] = in.args<GLenum, T, T, GLint, GLint>();
    const std::vector<T> points = in.template list<T>();
    bool skip = false;
    const size_t values = controlValues(target, stride, order, skip);
    if (skip) return;
    if (const T* exact = session.allocateValues<T>(values, points))
        Function(target, u1, u2, stride, order, exact);
}

template <class T, void (*Function)(GLenum, T, T, GLint, GLint, T, T, GLint, GLint, const T*)>
void map2Call(Session& session, Input& in) {
    const auto [target, u1, u2, uStride, uOrder, v1, v2, vStride, vOrder] =
        in.args<GLenum, T, T, GLint, GLint, T, T, GLint, GLint>();
    const std::vector<T> points = in.template list<T>();
    bool skip = false;
    const size_t uValues = controlValues(target, uStride, uOrder, skip);
    const size_t vValues = controlValues(target, vStride, vOrder, skip);
    if (skip) return;
    const size_t components = size_t(mapComponents(target));
    const size_t values = uValues && vValues ? uValues + vValues - components : 0;
    if (const T* exact = session.allocateValues<T>(values, points))
        Function(target, u1, u2, uStride, uOrder, v1, v2, vStride, vOrder, exact);
}

void decodeEvalMesh1(Session&, Input& in) {
    const auto [mode, i1, i2] = in.args<GLenum, GLint, GLint>();
    if (std::abs(int64_t(i2) - i1) < kMaxMeshPoints) glEvalMesh1(mode, i1, i2);
}

void decodeEvalMesh2(Session&, Input& in) {
    const auto [mode, i1, i2, j1, j2] = in.args<GLenum, GLint, GLint, GLint, GLint>();
    const int64_t uSpan = std::abs(int64_t(i2) - i1) + 1, vSpan = std::abs(int64_t(j2) - j1) + 1;
    // Each span is checked first: their product of two spans near 2^32 overflows int64_t.
    if (uSpan <= kMaxMeshPoints && vSpan <= kMaxMeshPoints && uSpan * vSpan <= kMaxMeshPoints)
        glEvalMesh2(mode, i1, i2, j1, j2);
}

// Pixel maps: exactly mapsize values in, exactly GL_PIXEL_MAP_*_SIZE values out.
template <class T, void (*Function)(GLenum, GLsizei, const T*)>
void pixelMapCall(Session& session, Input& in) {
    const auto [map, size] = in.args<GLenum, GLsizei>();
    const std::vector<T> values = in.template list<T>();
    if (size > kMaxClientValues) return;
    if (const T* exact = session.allocateValues<T>(size_t(std::max(size, 0)), values))
        Function(map, size, exact);
}

template <class T, void (*Function)(GLenum, T*)> void getPixelMapCall(Session& session, Input& in) {
    const GLenum map = in.get<GLenum>();
    GLint size = 0;
    if (map >= GL_PIXEL_MAP_I_TO_I && map <= GL_PIXEL_MAP_A_TO_A)
        glGetIntegerv(map - GL_PIXEL_MAP_I_TO_I + GL_PIXEL_MAP_I_TO_I_SIZE, &size);
    if (T* values = session.allocateValues<T>(size_t(std::max(size, 0)))) Function(map, values);
}

// Selection and feedback (GL 1.5 sections 5.2, 5.3): the buffers stay with GL until the session ends.
void decodeSelectBuffer(Session& session, Input& in) {
    const GLsizei size = in.get<GLsizei>();
    if (size > kMaxClientValues) return;
    if (GLuint* buffer = session.allocateValues<GLuint>(size_t(std::max(size, 0))))
        glSelectBuffer(size, buffer);
}

void decodeFeedbackBuffer(Session& session, Input& in) {
    const auto [size, type] = in.args<GLsizei, GLenum>();
    if (size > kMaxClientValues) return;
    if (GLfloat* buffer = session.allocateValues<GLfloat>(size_t(std::max(size, 0))))
        glFeedbackBuffer(size, type, buffer);
}

// Display lists. A list may hold one list call, and glCallLists in a list one name, so running a
// list costs at most GL_MAX_LIST_NESTING times its commands (fan-out would make it exponential).
bool mayCallLists(Session& session, GLsizei count) {
    if (!session.compiling()) return true;
    return count <= 1 && session.listCallsInCompile++ == 0;
}

void decodeNewList(Session& session, Input& in) {
    const auto [list, mode] = in.args<GLuint, GLenum>();
    session.listCallsInCompile = 0;
    glNewList(list, mode);
}

void decodeCallList(Session& session, Input& in) {
    const GLuint list = in.get<GLuint>();
    if (mayCallLists(session, 1)) glCallList(list);
}

void decodeCallLists(Session& session, Input& in) {
    const auto [count, type] = in.args<GLsizei, GLenum>();
    const std::vector<uint8_t> names = in.blob();
    if (count > kMaxClientValues || !mayCallLists(session, count)) return;
    const size_t bytes = size_t(std::max(count, 0)) * listNameBytes(type);
    if (const uint8_t* exact = session.allocate(bytes, names)) glCallLists(count, type, exact);
}

void decodeDeleteLists(Session&, Input& in) {
    const auto [list, range] = in.args<GLuint, GLsizei>();
    if (range <= kMaxClientValues) glDeleteLists(list, range);
}

// OSMesa: a new context, or the current one on a new buffer (both up to 64 x 64).
void decodeNewContext(Session& session, Input& in) {
    const auto [format, depth, stencil] = in.args<uint8_t, uint8_t, uint8_t>();
    session.newContext(format, depth, stencil);
}

void decodeMakeCurrent(Session& session, Input& in) {
    const auto [type, width, height] = in.args<uint8_t, uint8_t, uint8_t>();
    session.makeCurrent(type, width, height);
}

void decodeOSMesaBuffers(Session&, Input&) {
    GLint width = 0, height = 0, format = 0, bytesPerValue = 0;
    void* buffer = nullptr;
    OSMesaGetColorBuffer(OSMesaGetCurrentContext(), &width, &height, &format, &buffer);
    OSMesaGetDepthBuffer(OSMesaGetCurrentContext(), &width, &height, &bytesPerValue, &buffer);
}

} // namespace

const Call kQueryCalls[] = {
    {"glGetBooleanv", "u", getPnameCall<GLboolean, glGetBooleanv, getValueCount>},
    {"glGetIntegerv", "u", getPnameCall<GLint, glGetIntegerv, getValueCount>},
    {"glGetFloatv", "u", getPnameCall<GLfloat, glGetFloatv, getValueCount>},
    {"glGetDoublev", "u", getPnameCall<GLdouble, glGetDoublev, getValueCount>},
    {"glGetLightfv", "uu", getParameterVectorCall<GLfloat, glGetLightfv, lightValueCount>},
    {"glGetLightiv", "uu", getParameterVectorCall<GLint, glGetLightiv, lightValueCount>},
    {"glGetMaterialfv", "uu", getParameterVectorCall<GLfloat, glGetMaterialfv, materialValueCount>},
    {"glGetMaterialiv", "uu", getParameterVectorCall<GLint, glGetMaterialiv, materialValueCount>},
    {"glGetTexEnvfv", "uu", getParameterVectorCall<GLfloat, glGetTexEnvfv, texEnvValueCount>},
    {"glGetTexEnviv", "uu", getParameterVectorCall<GLint, glGetTexEnviv, texEnvValueCount>},
    {"glGetTexGenfv", "uu", getParameterVectorCall<GLfloat, glGetTexGenfv, texGenValueCount>},
    {"glGetTexGendv", "uu", getParameterVectorCall<GLdouble, glGetTexGendv, texGenValueCount>},
    {"glGetTexParameterfv", "uu",
     getParameterVectorCall<GLfloat, glGetTexParameterfv, texParameterValueCount>},
    {"glGetTexParameteriv", "uu", getParameterVectorCall<GLint, glGetTexParameteriv, texParameterValueCount>},
    {"glGetTexLevelParameteriv", "uiu", decodeGetTexLevelParameteriv},
    {"glGetMapfv", "uu", getMapCall<GLfloat, glGetMapfv>},
    {"glGetMapdv", "uu", getMapCall<GLdouble, glGetMapdv>},
    {"glGetMapiv", "uu", getMapCall<GLint, glGetMapiv>},
    {"glGetPixelMapfv", "u", getPixelMapCall<GLfloat, glGetPixelMapfv>},
    {"glGetPixelMapuiv", "u", getPixelMapCall<GLuint, glGetPixelMapuiv>},
    {"glGetPixelMapusv", "u", getPixelMapCall<GLushort, glGetPixelMapusv>},
    {"glGetString", "u", decodeGetString},
    {"glGetError", "", scalarCall<glGetError>},
    {"glPixelMapfv", "uiF", pixelMapCall<GLfloat, glPixelMapfv>},
    {"glPixelMapuiv", "uiU", pixelMapCall<GLuint, glPixelMapuiv>},
    {"glPixelMapusv", "uiS", pixelMapCall<GLushort, glPixelMapusv>},
    // Evaluators (GL 1.5 section 5.1).
    {"glMap1f", "uffiiF", map1Call<GLfloat, glMap1f>},
    {"glMap1d", "uddiiD", map1Call<GLdouble, glMap1d>},
    {"glMap2f", "uffiiffiiF", map2Call<GLfloat, glMap2f>},
    {"glMap2d", "uddiiddiiD", map2Call<GLdouble, glMap2d>},
    {"glMapGrid1f", "", scalarCall<glMapGrid1f>},
    {"glMapGrid2f", "", scalarCall<glMapGrid2f>},
    {"glEvalMesh1", "uii", decodeEvalMesh1},
    {"glEvalMesh2", "uiiii", decodeEvalMesh2},
    {"glEvalCoord1f", "", scalarCall<glEvalCoord1f>},
    {"glEvalCoord2f", "", scalarCall<glEvalCoord2f>},
    {"glEvalPoint1", "", scalarCall<glEvalPoint1>},
    {"glEvalPoint2", "", scalarCall<glEvalPoint2>},
    // Selection and feedback.
    {"glRenderMode", "", scalarCall<glRenderMode>},
    {"glSelectBuffer", "i", decodeSelectBuffer},
    {"glFeedbackBuffer", "iu", decodeFeedbackBuffer},
    {"glInitNames", "", scalarCall<glInitNames>},
    {"glPushName", "", scalarCall<glPushName>},
    {"glPopName", "", scalarCall<glPopName>},
    {"glLoadName", "", scalarCall<glLoadName>},
    {"glPassThrough", "", scalarCall<glPassThrough>},
    // Display lists (GL 1.5 section 5.4).
    {"glGenLists", "", scalarCall<glGenLists>},
    {"glNewList", "uu", decodeNewList},
    {"glEndList", "", scalarCall<glEndList>},
    {"glCallList", "u", decodeCallList},
    {"glCallLists", "iuB", decodeCallLists},
    {"glDeleteLists", "ui", decodeDeleteLists},
    {"glListBase", "", scalarCall<glListBase>},
    {"glIsList", "", scalarCall<glIsList>},
    // OSMesa.
    {"NewContext", "bbb", decodeNewContext},
    {"MakeCurrent", "bbb", decodeMakeCurrent},
    {"OSMesaPixelStore", "", scalarCall<OSMesaPixelStore>},
    {"OSMesaColorClamp", "", scalarCall<OSMesaColorClamp>},
    {"OSMesaBuffers", "-", decodeOSMesaBuffers},
};
const size_t kQueryCallCount = std::size(kQueryCalls);

} // namespace swgl::fuzz
