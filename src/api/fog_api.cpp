// Fog (GL 1.5 section 3.10): glFogf, glFogi, glFogfv, glFogiv.

#include "api/enum_parameter.h"
#include "context/attribute_conversion.h"
#include "context/submit.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>

using namespace swgl;
using namespace swgl::context;

namespace {

int fogValueCount(GLenum pname) {
    switch (pname) {
    case GL_FOG_COLOR:
        return 4;
    case GL_FOG_MODE:
    case GL_FOG_DENSITY:
    case GL_FOG_START:
    case GL_FOG_END:
    case GL_FOG_INDEX:
    case GL_FOG_COORDINATE_SOURCE:
        return 1;
    default:
        return 0;
    }
}

struct FogValues {
    float v[4] = {0, 0, 0, 0};
};

void setFog(Context& ctx, GLenum pname, const FogValues& values) {
    if (rejectInsideBeginEnd(ctx)) return;
    FogState& fog = ctx.fog;
    const float value = values.v[0];
    switch (pname) {
    case GL_FOG_MODE: {
        const GLenum mode = api::enumParameter(value);
        if (mode != GL_LINEAR && mode != GL_EXP && mode != GL_EXP2) return setError(ctx, GL_INVALID_ENUM);
        fog.mode = mode;
        break;
    }
    case GL_FOG_DENSITY:
        if (!(value >= 0.0f)) return setError(ctx, GL_INVALID_VALUE);
        fog.density = value;
        break;
    case GL_FOG_START:
        fog.start = value;
        break;
    case GL_FOG_END:
        fog.end = value;
        break;
    case GL_FOG_INDEX:
        fog.index = value;
        break;
    case GL_FOG_COLOR:
        // The fog colour is clamped to [0, 1] when specified (GL 1.5 section 3.10).
        fog.color = {std::clamp(values.v[0], 0.0f, 1.0f), std::clamp(values.v[1], 0.0f, 1.0f),
                     std::clamp(values.v[2], 0.0f, 1.0f), std::clamp(values.v[3], 0.0f, 1.0f)};
        break;
    case GL_FOG_COORDINATE_SOURCE: {
        const GLenum source = api::enumParameter(value);
        if (source != GL_FOG_COORDINATE && source != GL_FRAGMENT_DEPTH) return setError(ctx, GL_INVALID_ENUM);
        fog.coordinateSource = source;
        break;
    }
    default:
        return setError(ctx, GL_INVALID_ENUM);
    }
    ctx.dirty |= kDirtyFog;
}

// glFogf/glFogi with GL_FOG_COLOR set (param, 0, 0, 0) without an error, as in Mesa (measured).
void submitFog(GLenum pname, const FogValues& values) {
    submit([=](Context& ctx) { setFog(ctx, pname, values); });
}

} // namespace

extern "C" {

void glFogf(GLenum pname, GLfloat param) {
    submitFog(pname, FogValues{{param}});
}
void glFogi(GLenum pname, GLint param) {
    submitFog(pname, FogValues{{pname == GL_FOG_COLOR ? colorFromInt(param) : static_cast<float>(param)}});
}

void glFogfv(GLenum pname, const GLfloat* params) {
    if (!params) return;
    FogValues values;
    for (int i = 0; i < fogValueCount(pname); ++i)
        values.v[i] = params[i];
    submitFog(pname, values);
}

void glFogiv(GLenum pname, const GLint* params) {
    if (!params) return;
    FogValues values;
    for (int i = 0; i < fogValueCount(pname); ++i)
        values.v[i] = pname == GL_FOG_COLOR ? colorFromInt(params[i]) : static_cast<float>(params[i]);
    submitFog(pname, values);
}

} // extern "C"
