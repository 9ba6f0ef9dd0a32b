// Lights, materials, the light model and colour material (GL 1.5 sections 2.14.2-2.14.3, 6.1.3):
// glLight*, glMaterial*, glLightModel*, glColorMaterial, glGetLight*, glGetMaterial*.

#include "context/attribute_conversion.h"
#include "context/submit.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <cstring>
#include <optional>

using namespace swgl;
using namespace swgl::context;
using lighting::ColorMaterialProperty;

namespace {

// Integer colours convert with colorFromInt (attribute_conversion.h); other integer parameters
// (positions, exponents, cutoffs) convert directly.
bool isColorParameter(GLenum pname) {
    return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR || pname == GL_EMISSION ||
           pname == GL_AMBIENT_AND_DIFFUSE || pname == GL_LIGHT_MODEL_AMBIENT;
}

// How many values a parameter takes, or 0 when the name is not a parameter of that command.
int lightValueCount(GLenum pname) {
    switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
        return 4;
    case GL_SPOT_DIRECTION:
        return 3;
    case GL_SPOT_EXPONENT:
    case GL_SPOT_CUTOFF:
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
        return 1;
    default:
        return 0;
    }
}

int materialValueCount(GLenum pname) {
    switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
        return 4;
    case GL_COLOR_INDEXES:
        return 3;
    case GL_SHININESS:
        return 1;
    default:
        return 0;
    }
}

int lightModelValueCount(GLenum pname) {
    switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
        return 4;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
    case GL_LIGHT_MODEL_TWO_SIDE:
    case GL_LIGHT_MODEL_COLOR_CONTROL:
    case GL_LIGHT_MODEL_SPECULAR_MODEL_SWGL:
        return 1;
    default:
        return 0;
    }
}

struct Values {
    float v[4] = {0, 0, 0, 0};
};

Values fromFloats(const GLfloat* params, int count) {
    Values values;
    for (int i = 0; i < count; ++i)
        values.v[i] = params[i];
    return values;
}

Values fromInts(GLenum pname, const GLint* params, int count) {
    Values values;
    for (int i = 0; i < count; ++i)
        values.v[i] = isColorParameter(pname) ? colorFromInt(params[i]) : static_cast<float>(params[i]);
    return values;
}

Vec4 vec4Of(const Values& values) {
    return {values.v[0], values.v[1], values.v[2], values.v[3]};
}

// ---------------------------------------------------------------- glLight

void setLight(Context& ctx, GLenum lightName, GLenum pname, const Values& values) {
    if (rejectInsideBeginEnd(ctx)) return;
    const unsigned index = lightName - GL_LIGHT0;
    if (index >= static_cast<unsigned>(kMaxLights) || lightValueCount(pname) == 0)
        return setError(ctx, GL_INVALID_ENUM);
    lighting::Light& light = ctx.lighting.lights[index];
    const float value = values.v[0];
    switch (pname) {
    case GL_AMBIENT:
        light.ambient = vec4Of(values);
        break;
    case GL_DIFFUSE:
        light.diffuse = vec4Of(values);
        break;
    case GL_SPECULAR:
        light.specular = vec4Of(values);
        break;
    case GL_POSITION:
        light.eyePosition = ctx.modelview.top().transform(vec4Of(values));
        break;
    case GL_SPOT_DIRECTION: {
        // Directions transform by the modelview's upper 3x3 (w = 0).
        const Vec4 direction = ctx.modelview.top().transform({values.v[0], values.v[1], values.v[2], 0});
        light.eyeSpotDirection = {direction.x, direction.y, direction.z};
        break;
    }
    case GL_SPOT_EXPONENT:
        if (!(value >= 0.0f && value <= 128.0f)) return setError(ctx, GL_INVALID_VALUE);
        light.spotExponent = value;
        break;
    case GL_SPOT_CUTOFF:
        if (!((value >= 0.0f && value <= 90.0f) || value == 180.0f)) return setError(ctx, GL_INVALID_VALUE);
        light.spotCutoff = value;
        break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
        if (!(value >= 0.0f)) return setError(ctx, GL_INVALID_VALUE);
        (pname == GL_CONSTANT_ATTENUATION ? light.constantAttenuation
         : pname == GL_LINEAR_ATTENUATION ? light.linearAttenuation
                                          : light.quadraticAttenuation) = value;
        break;
    }
    ctx.dirty |= kDirtyLighting;
}

// The scalar forms of glLight, glMaterial, glLightModel (and glFog) take a vector parameter too, as
// (param, 0, 0, 0), without an error: that is what Mesa does (measured), where the GL 1.5 text lists
// only single-valued parameters for them.
void submitLight(GLenum light, GLenum pname, const Values& values) {
    submit([=](Context& ctx) { setLight(ctx, light, pname, values); });
}

// ---------------------------------------------------------------- glMaterial

// With GL_COLOR_MATERIAL on, glMaterial leaves the tracked properties alone: they follow the current
// colour (Mesa drops those updates; piglit's dlist-color-material checks it).
bool tracked(const LightingState& state, bool backFace, GLenum pname) {
    const lighting::ColorMaterial& tracking = state.colorMaterialTracking;
    if (!state.colorMaterial || !(backFace ? tracking.back : tracking.front)) return false;
    using Property = ColorMaterialProperty;
    switch (tracking.property) {
    case Property::Ambient:
        return pname == GL_AMBIENT;
    case Property::Diffuse:
        return pname == GL_DIFFUSE;
    case Property::Specular:
        return pname == GL_SPECULAR;
    case Property::Emission:
        return pname == GL_EMISSION;
    case Property::AmbientAndDiffuse:
        return pname == GL_AMBIENT || pname == GL_DIFFUSE;
    }
    return false;
}

void assignMaterial(lighting::Material& material, GLenum pname, const Values& values) {
    switch (pname) {
    case GL_AMBIENT:
        material.ambient = vec4Of(values);
        break;
    case GL_DIFFUSE:
        material.diffuse = vec4Of(values);
        break;
    case GL_SPECULAR:
        material.specular = vec4Of(values);
        break;
    case GL_EMISSION:
        material.emission = vec4Of(values);
        break;
    case GL_AMBIENT_AND_DIFFUSE:
        material.ambient = material.diffuse = vec4Of(values);
        break;
    case GL_SHININESS:
        material.shininess = values.v[0];
        break;
    case GL_COLOR_INDEXES:
        std::memcpy(material.colorIndexes, values.v, sizeof material.colorIndexes);
        break;
    }
}

void setMaterial(Context& ctx, GLenum face, GLenum pname, const Values& values) {
    // glMaterial is legal between glBegin and glEnd: it changes the material of the vertices after it.
    if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
        return setError(ctx, GL_INVALID_ENUM);
    if (materialValueCount(pname) == 0) return setError(ctx, GL_INVALID_ENUM);
    if (pname == GL_SHININESS && !(values.v[0] >= 0.0f && values.v[0] <= 128.0f))
        return setError(ctx, GL_INVALID_VALUE);
    lighting::Material* materials = ctx.lighting.material;
    if (ctx.insideBeginEnd && ctx.batch.materialChanges.empty())
        ctx.batch.materialChanges.push_back({0, materials[0], materials[1]});
    for (int side = 0; side < 2; ++side) {
        if (face == (side == 0 ? GL_BACK : GL_FRONT)) continue;
        if (pname == GL_AMBIENT_AND_DIFFUSE) {
            // Each half of GL_AMBIENT_AND_DIFFUSE is tracked, or not, on its own.
            if (!tracked(ctx.lighting, side == 1, GL_AMBIENT))
                assignMaterial(materials[side], GL_AMBIENT, values);
            if (!tracked(ctx.lighting, side == 1, GL_DIFFUSE))
                assignMaterial(materials[side], GL_DIFFUSE, values);
        } else if (!tracked(ctx.lighting, side == 1, pname)) {
            assignMaterial(materials[side], pname, values);
        }
    }
    if (ctx.insideBeginEnd)
        ctx.batch.materialChanges.push_back({ctx.batch.size(), materials[0], materials[1]});
    ctx.dirty |= kDirtyLighting;
}

void submitMaterial(GLenum face, GLenum pname, const Values& values) {
    submit([=](Context& ctx) { setMaterial(ctx, face, pname, values); });
}

// ---------------------------------------------------------------- glLightModel

void setLightModel(Context& ctx, GLenum pname, const Values& values) {
    if (rejectInsideBeginEnd(ctx)) return;
    lighting::LightModel& model = ctx.lighting.model;
    const float value = values.v[0];
    switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
        model.ambient = vec4Of(values);
        break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
        model.localViewer = value != 0.0f;
        break;
    case GL_LIGHT_MODEL_TWO_SIDE:
        model.twoSide = value != 0.0f;
        break;
    case GL_LIGHT_MODEL_COLOR_CONTROL:
        if (value == float(GL_SINGLE_COLOR))
            model.separateSpecular = false;
        else if (value == float(GL_SEPARATE_SPECULAR_COLOR))
            model.separateSpecular = true;
        else
            return setError(ctx, GL_INVALID_ENUM);
        break;
    case GL_LIGHT_MODEL_SPECULAR_MODEL_SWGL:
        if (value == float(GL_HALF_VECTOR_SWGL))
            model.specularModel = lighting::SpecularModel::HalfVector;
        else if (value == float(GL_REFLECTION_VECTOR_SWGL))
            model.specularModel = lighting::SpecularModel::ReflectionVector;
        else
            return setError(ctx, GL_INVALID_ENUM);
        break;
    default:
        return setError(ctx, GL_INVALID_ENUM);
    }
    ctx.dirty |= kDirtyLighting;
}

void submitLightModel(GLenum pname, const Values& values) {
    submit([=](Context& ctx) { setLightModel(ctx, pname, values); });
}

// ---------------------------------------------------------------- glColorMaterial

std::optional<ColorMaterialProperty> colorMaterialProperty(GLenum mode) {
    switch (mode) {
    case GL_AMBIENT:
        return ColorMaterialProperty::Ambient;
    case GL_DIFFUSE:
        return ColorMaterialProperty::Diffuse;
    case GL_SPECULAR:
        return ColorMaterialProperty::Specular;
    case GL_EMISSION:
        return ColorMaterialProperty::Emission;
    case GL_AMBIENT_AND_DIFFUSE:
        return ColorMaterialProperty::AmbientAndDiffuse;
    default:
        return std::nullopt;
    }
}

// ---------------------------------------------------------------- queries

bool readLight(const Context& ctx, GLenum lightName, GLenum pname, Values& out) {
    const unsigned index = lightName - GL_LIGHT0;
    if (index >= static_cast<unsigned>(kMaxLights)) return false;
    const lighting::Light& light = ctx.lighting.lights[index];
    auto put = [&](const Vec4& v) { out = Values{{v.x, v.y, v.z, v.w}}; };
    switch (pname) {
    case GL_AMBIENT:
        put(light.ambient);
        return true;
    case GL_DIFFUSE:
        put(light.diffuse);
        return true;
    case GL_SPECULAR:
        put(light.specular);
        return true;
    case GL_POSITION:
        put(light.eyePosition);
        return true; // eye coordinates (GL 1.5 section 6.1.3)
    case GL_SPOT_DIRECTION:
        put({light.eyeSpotDirection.x, light.eyeSpotDirection.y, light.eyeSpotDirection.z, 0});
        return true;
    case GL_SPOT_EXPONENT:
        out.v[0] = light.spotExponent;
        return true;
    case GL_SPOT_CUTOFF:
        out.v[0] = light.spotCutoff;
        return true;
    case GL_CONSTANT_ATTENUATION:
        out.v[0] = light.constantAttenuation;
        return true;
    case GL_LINEAR_ATTENUATION:
        out.v[0] = light.linearAttenuation;
        return true;
    case GL_QUADRATIC_ATTENUATION:
        out.v[0] = light.quadraticAttenuation;
        return true;
    default:
        return false;
    }
}

bool readMaterial(const Context& ctx, GLenum face, GLenum pname, Values& out) {
    if (face != GL_FRONT && face != GL_BACK) return false;
    const lighting::Material& material = ctx.lighting.material[face == GL_BACK ? 1 : 0];
    auto put = [&](const Vec4& v) { out = Values{{v.x, v.y, v.z, v.w}}; };
    switch (pname) {
    case GL_AMBIENT:
        put(material.ambient);
        return true;
    case GL_DIFFUSE:
        put(material.diffuse);
        return true;
    case GL_SPECULAR:
        put(material.specular);
        return true;
    case GL_EMISSION:
        put(material.emission);
        return true;
    case GL_SHININESS:
        out.v[0] = material.shininess;
        return true;
    case GL_COLOR_INDEXES:
        std::memcpy(out.v, material.colorIndexes, sizeof material.colorIndexes);
        return true;
    default:
        return false;
    }
}

// Integer queries of colours use the inverse of colorFromInt (GL 1.5 section 6.1.2).
GLint colorToInt(float value) {
    const double scaled = (static_cast<double>(value) * 4294967295.0 - 1.0) / 2.0;
    return static_cast<GLint>(std::clamp(std::round(scaled), -2147483648.0, 2147483647.0));
}

template <class Out, class Read> void query(GLenum pname, int count, Out* params, Read read) {
    runNowVoid([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        Values values;
        if (!read(ctx, values)) return setError(ctx, GL_INVALID_ENUM);
        if (!params) return;
        for (int i = 0; i < count; ++i) {
            if constexpr (std::is_same_v<Out, GLfloat>)
                params[i] = values.v[i];
            else
                params[i] = isColorParameter(pname) ? colorToInt(values.v[i])
                                                    : static_cast<GLint>(std::lround(values.v[i]));
        }
    });
}

} // namespace

extern "C" {

void glLightf(GLenum light, GLenum pname, GLfloat param) {
    submitLight(light, pname, fromFloats(&param, 1));
}
void glLighti(GLenum light, GLenum pname, GLint param) {
    submitLight(light, pname, fromInts(pname, &param, 1));
}
void glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
    if (params) submitLight(light, pname, fromFloats(params, lightValueCount(pname)));
}
void glLightiv(GLenum light, GLenum pname, const GLint* params) {
    if (params) submitLight(light, pname, fromInts(pname, params, lightValueCount(pname)));
}

void glMaterialf(GLenum face, GLenum pname, GLfloat param) {
    submitMaterial(face, pname, fromFloats(&param, 1));
}
void glMateriali(GLenum face, GLenum pname, GLint param) {
    submitMaterial(face, pname, fromInts(pname, &param, 1));
}
void glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
    if (params) submitMaterial(face, pname, fromFloats(params, materialValueCount(pname)));
}
void glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
    if (params) submitMaterial(face, pname, fromInts(pname, params, materialValueCount(pname)));
}

void glLightModelf(GLenum pname, GLfloat param) {
    submitLightModel(pname, fromFloats(&param, 1));
}
void glLightModeli(GLenum pname, GLint param) {
    submitLightModel(pname, fromInts(pname, &param, 1));
}
void glLightModelfv(GLenum pname, const GLfloat* params) {
    if (params) submitLightModel(pname, fromFloats(params, lightModelValueCount(pname)));
}
void glLightModeliv(GLenum pname, const GLint* params) {
    if (params) submitLightModel(pname, fromInts(pname, params, lightModelValueCount(pname)));
}
void glColorMaterial(GLenum face, GLenum mode) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        const std::optional<ColorMaterialProperty> property = colorMaterialProperty(mode);
        if ((face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) || !property)
            return setError(ctx, GL_INVALID_ENUM);
        LightingState& state = ctx.lighting;
        state.colorMaterialFace = face;
        state.colorMaterialMode = mode;
        state.colorMaterialTracking = {face != GL_BACK, face != GL_FRONT, *property};
        trackColorMaterial(ctx);
        ctx.dirty |= kDirtyLighting;
    });
}

void glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
    query(pname, lightValueCount(pname), params,
          [=](const Context& ctx, Values& values) { return readLight(ctx, light, pname, values); });
}
void glGetLightiv(GLenum light, GLenum pname, GLint* params) {
    query(pname, lightValueCount(pname), params,
          [=](const Context& ctx, Values& values) { return readLight(ctx, light, pname, values); });
}
void glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
    query(pname, materialValueCount(pname), params,
          [=](const Context& ctx, Values& values) { return readMaterial(ctx, face, pname, values); });
}
void glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
    query(pname, materialValueCount(pname), params,
          [=](const Context& ctx, Values& values) { return readMaterial(ctx, face, pname, values); });
}

} // extern "C"
