// GL 1.4 point parameters (GL 1.5 section 3.3): glPointParameterf/fv/i/iv and the ARB and EXT names
// Mesa 22 exports for them. The parameters are rows of context/point_parameters.cpp's table.

#include "context/point_parameters.h"
#include "context/submit.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>

using namespace swgl;
using namespace swgl::context;

namespace {

using Values = std::array<float, 3>;

// `given` is how many values the call passed: the scalar forms pass one. Mesa 22 takes a scalar
// call on GL_POINT_DISTANCE_ATTENUATION without an error (it reads past the one value); here it sets
// the constant coefficient alone.
void setPointParameter(Context& ctx, GLenum pname, const Values& values, int given) {
    if (rejectInsideBeginEnd(ctx)) return;
    const PointParameter* parameter = findPointParameter(pname);
    if (!parameter) return setError(ctx, GL_INVALID_ENUM);
    const int count = std::min(parameter->count, given);
    if (parameter->nonNegative &&
        std::any_of(values.begin(), values.begin() + count, [](float v) { return v < 0; }))
        return setError(ctx, GL_INVALID_VALUE);
    std::copy_n(values.begin(), count, parameter->values(ctx.pointLine));
    ctx.dirty |= kDirtyRaster;
}

// The values a vector call passes: as many as the pname holds (none for an unknown one).
template <class T> Values readValues(GLenum pname, const T* params) {
    Values values{};
    const PointParameter* parameter = findPointParameter(pname);
    if (!parameter || !params) return values;
    for (int i = 0; i < parameter->count; ++i)
        values[i] = static_cast<float>(params[i]);
    return values;
}

void pointParameterScalar(GLenum pname, float param) {
    submit([=](Context& ctx) { setPointParameter(ctx, pname, Values{param, 0, 0}, 1); });
}

template <class T> void pointParameterVector(GLenum pname, const T* params) {
    const Values values = readValues(pname, params);
    submit([=](Context& ctx) { setPointParameter(ctx, pname, values, 3); });
}

} // namespace

extern "C" {

void glPointParameterf(GLenum pname, GLfloat param) {
    pointParameterScalar(pname, param);
}
void glPointParameterfv(GLenum pname, const GLfloat* params) {
    pointParameterVector(pname, params);
}
void glPointParameteri(GLenum pname, GLint param) {
    pointParameterScalar(pname, static_cast<float>(param));
}
void glPointParameteriv(GLenum pname, const GLint* params) {
    pointParameterVector(pname, params);
}
void glPointParameterfARB(GLenum pname, GLfloat param) {
    pointParameterScalar(pname, param);
}
void glPointParameterfvARB(GLenum pname, const GLfloat* params) {
    pointParameterVector(pname, params);
}
void glPointParameterfEXT(GLenum pname, GLfloat param) {
    pointParameterScalar(pname, param);
}
void glPointParameterfvEXT(GLenum pname, const GLfloat* params) {
    pointParameterVector(pname, params);
}

} // extern "C"
