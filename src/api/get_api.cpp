// glGetBooleanv, glGetIntegerv, glGetFloatv, glGetDoublev (GL 1.5 section 6.1.2). The state comes
// from one table (context/get_table.h) as doubles; each entry point converts to its own type.

#include "context/get_table.h"
#include "context/submit.h"

#include <GL/gl.h>

#include <cmath>
#include <limits>

using namespace swgl::context;

namespace {

constexpr double kIntMax = std::numeric_limits<GLint>::max();
constexpr double kIntMin = std::numeric_limits<GLint>::min();

GLint saturateToInt(double value) {
    if (std::isnan(value)) return 0;
    if (value >= kIntMax) return std::numeric_limits<GLint>::max();
    if (value <= kIntMin) return std::numeric_limits<GLint>::min();
    return static_cast<GLint>(value);
}

// GL 1.5 section 6.1.2: floats round to the nearest integer; colours, normals, the depth range and
// the depth clear value map [-1, 1] linearly onto [-2^31+1, 2^31-1]. Mesa truncates that product
// (measured: 0.5 reads as 1073741823); out-of-range values saturate here (Mesa's overflow is
// undefined behaviour).
GLint toInteger(GetKind kind, double value) {
    switch (kind) {
    case GetKind::Normalized:
        return saturateToInt(std::trunc(value * kIntMax));
    case GetKind::Float:
    case GetKind::Matrix:
        return saturateToInt(std::round(value));
    default:
        return saturateToInt(value);
    }
}

// Reads `pname` for a glGet entry point; false (with the error set) when the call is illegal.
bool readForGet(Context& ctx, GLenum pname, GetValues& values) {
    if (rejectInsideBeginEnd(ctx)) return false;
    if (readState(ctx, pname, values)) return true;
    setError(ctx, GL_INVALID_ENUM);
    return false;
}

template <class Convert> void get(GLenum pname, Convert&& store) {
    runNowVoid([&](Context& ctx) {
        GetValues values;
        if (!readForGet(ctx, pname, values)) return;
        for (int i = 0; i < values.count; ++i)
            store(i, values.kind, values.values[i]);
    });
}

} // namespace

extern "C" {

void glGetBooleanv(GLenum pname, GLboolean* params) {
    get(pname, [=](int i, GetKind, double value) {
        if (params) params[i] = value != 0.0 ? GL_TRUE : GL_FALSE;
    });
}

void glGetIntegerv(GLenum pname, GLint* params) {
    get(pname, [=](int i, GetKind kind, double value) {
        if (params) params[i] = toInteger(kind, value);
    });
}

void glGetFloatv(GLenum pname, GLfloat* params) {
    get(pname, [=](int i, GetKind, double value) {
        if (params) params[i] = static_cast<GLfloat>(value);
    });
}

void glGetDoublev(GLenum pname, GLdouble* params) {
    get(pname, [=](int i, GetKind, double value) {
        if (params) params[i] = value;
    });
}

} // extern "C"
