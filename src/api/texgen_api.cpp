// Texture coordinate generation (GL 1.5 section 2.11.4): glTexGen{i,f,d}[v] and glGetTexGen{i,f,d}v.
// The generation itself runs in the vertex stage (geometry/texgen.h).

#include "api/enum_parameter.h"
#include "context/submit.h"

#include <GL/gl.h>
#include <GL/glext.h>

using namespace swgl;
using namespace swgl::context;

namespace {

// GL_S .. GL_Q are consecutive (0x2000 .. 0x2003); -1 for anything else.
int coordIndex(GLenum coord) {
    return coord >= GL_S && coord <= GL_Q ? int(coord - GL_S) : -1;
}

int texGenValueCount(GLenum pname) {
    switch (pname) {
    case GL_TEXTURE_GEN_MODE:
        return 1;
    case GL_OBJECT_PLANE:
    case GL_EYE_PLANE:
        return 4;
    default:
        return 0;
    }
}

// Sphere maps generate S and T only; the cube-map modes (GL 1.3) S, T and R; the linear modes all four.
bool modeAllowed(GLenum mode, int coord) {
    switch (mode) {
    case GL_OBJECT_LINEAR:
    case GL_EYE_LINEAR:
        return true;
    case GL_SPHERE_MAP:
        return coord <= 1;
    case GL_REFLECTION_MAP:
    case GL_NORMAL_MAP:
        return coord <= 2;
    default:
        return false;
    }
}

struct TexGenValues {
    double v[4] = {0, 0, 0, 0};
    Vec4 plane() const { return {float(v[0]), float(v[1]), float(v[2]), float(v[3])}; }
};

// The eye plane is stored times the inverse of the modelview current now, as glClipPlane does.
Vec4 toEyePlane(const Context& ctx, const Vec4& plane) {
    Mat4 inverseModelview = Mat4::identity();
    ctx.modelview.top().inverse(&inverseModelview);
    return inverseModelview.transformRow(plane);
}

void setTexGen(Context& ctx, GLenum coord, GLenum pname, const TexGenValues& values) {
    if (rejectInsideBeginEnd(ctx)) return;
    const int index = coordIndex(coord);
    if (index < 0) return setError(ctx, GL_INVALID_ENUM);
    TexGenCoordState& state = ctx.texture.texGen[index];
    switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
        const GLenum mode = api::enumParameter(values.v[0]);
        if (!modeAllowed(mode, index)) return setError(ctx, GL_INVALID_ENUM);
        state.mode = mode;
        break;
    }
    case GL_OBJECT_PLANE:
        state.objectPlane = values.plane();
        break;
    case GL_EYE_PLANE:
        state.eyePlane = toEyePlane(ctx, values.plane());
        break;
    default:
        return setError(ctx, GL_INVALID_ENUM);
    }
    ctx.dirty |= kDirtyTexture;
}

void submitTexGen(GLenum coord, GLenum pname, const TexGenValues& values) {
    submit([=](Context& ctx) { setTexGen(ctx, coord, pname, values); });
}

// The scalar forms take (param, 0, 0, 0) for a plane without an error, as Mesa 22 does (measured:
// glTexGenf(GL_S, GL_OBJECT_PLANE, 2) sets the plane (2, 0, 0, 0)).
void texGenScalar(GLenum coord, GLenum pname, double param) {
    submitTexGen(coord, pname, TexGenValues{{param}});
}

template <class T> void texGenVector(GLenum coord, GLenum pname, const T* params) {
    if (!params) return;
    TexGenValues values;
    for (int i = 0; i < texGenValueCount(pname); ++i)
        values.v[i] = double(params[i]);
    submitTexGen(coord, pname, values);
}

// Reads one coordinate's parameter; false (with the error recorded) when coord or pname is bad.
bool readTexGen(Context& ctx, GLenum coord, GLenum pname, TexGenValues& out) {
    if (rejectInsideBeginEnd(ctx)) return false;
    const int index = coordIndex(coord);
    if (index < 0) {
        setError(ctx, GL_INVALID_ENUM);
        return false;
    }
    const TexGenCoordState& state = ctx.texture.texGen[index];
    const Vec4* plane = nullptr;
    switch (pname) {
    case GL_TEXTURE_GEN_MODE:
        out.v[0] = state.mode;
        return true;
    case GL_OBJECT_PLANE:
        plane = &state.objectPlane;
        break;
    case GL_EYE_PLANE:
        plane = &state.eyePlane;
        break;
    default:
        setError(ctx, GL_INVALID_ENUM);
        return false;
    }
    for (int i = 0; i < 4; ++i)
        out.v[i] = (*plane)[i];
    return true;
}

// Integer queries truncate the planes toward zero (Mesa 22: 1.6 -> 1, -1.6 -> -1, measured).
template <class T> void getTexGen(GLenum coord, GLenum pname, T* params) {
    if (!params) return;
    runNowVoid([&](Context& ctx) {
        TexGenValues values;
        if (!readTexGen(ctx, coord, pname, values)) return;
        for (int i = 0; i < texGenValueCount(pname); ++i)
            params[i] = static_cast<T>(values.v[i]);
    });
}

} // namespace

extern "C" {

void glTexGeni(GLenum coord, GLenum pname, GLint param) {
    texGenScalar(coord, pname, param);
}
void glTexGenf(GLenum coord, GLenum pname, GLfloat param) {
    texGenScalar(coord, pname, param);
}
void glTexGend(GLenum coord, GLenum pname, GLdouble param) {
    texGenScalar(coord, pname, param);
}
void glTexGeniv(GLenum coord, GLenum pname, const GLint* params) {
    texGenVector(coord, pname, params);
}
void glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
    texGenVector(coord, pname, params);
}
void glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
    texGenVector(coord, pname, params);
}

void glGetTexGeniv(GLenum coord, GLenum pname, GLint* params) {
    getTexGen(coord, pname, params);
}
void glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) {
    getTexGen(coord, pname, params);
}
void glGetTexGendv(GLenum coord, GLenum pname, GLdouble* params) {
    getTexGen(coord, pname, params);
}

} // extern "C"
