// glPixelMap{fv,uiv,usv} and glGetPixelMap{fv,uiv,usv} (GL 1.5 sections 3.6.3, 6.1.3). glPixelMap is
// compiled into display lists with its values copied when it is issued; the queries are not.
//
// Stored as Mesa 22 stores them (measured on libOSMesa.so.8): colour maps clamped to [0, 1], I_TO_I
// as given, S_TO_S rounded to integers. Integer values convert as table 2.9 says for the colour maps
// (u / (2^32 - 1), u / 65535) and keep their value for I_TO_I and S_TO_S. The queries convert back the
// same way, truncating; for I_TO_I and S_TO_S glGetPixelMapuiv returns the integer values (Mesa
// returns float bit patterns there, which no program can use).

#include "context/submit.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

using namespace swgl::context;

namespace {

using MapValues = std::shared_ptr<const std::vector<float>>;

bool isPixelMap(GLenum map) {
    return map >= GL_PIXEL_MAP_I_TO_I && map <= GL_PIXEL_MAP_A_TO_A;
}

bool isIndexMap(GLenum map) {
    return map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S;
}

// Maps from indices (I_TO_*, S_TO_S) are looked up by masking, so their sizes must be powers of two.
bool isIndexedBySize(GLenum map) {
    return map >= GL_PIXEL_MAP_I_TO_I && map <= GL_PIXEL_MAP_I_TO_A;
}

bool isPowerOfTwo(GLsizei value) {
    return (value & (value - 1)) == 0;
}

// Measured order: a size outside [1, 256] first (even with a bad map), then the map, then the size
// of an indexed map.
GLenum validatePixelMap(GLenum map, GLsizei size) {
    if (size < 1 || size > kMaxPixelMapTable) return GL_INVALID_VALUE;
    if (!isPixelMap(map)) return GL_INVALID_ENUM;
    if (isIndexedBySize(map) && !isPowerOfTwo(size)) return GL_INVALID_VALUE;
    return GL_NO_ERROR;
}

float storedValue(GLenum map, float value) {
    if (map == GL_PIXEL_MAP_S_TO_S) return std::round(value);
    if (map == GL_PIXEL_MAP_I_TO_I) return value;
    return value > 0.0f ? std::min(value, 1.0f) : 0.0f; // NaN -> 0
}

void pixelMap(GLenum map, GLsizei size, MapValues values) {
    submit([=](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (GLenum error = validatePixelMap(map, size); error != GL_NO_ERROR) return setError(ctx, error);
        if (!values) return;
        std::vector<float>& table = ctx.pixelTransfer.maps.of(map);
        table.resize(size_t(size));
        for (size_t i = 0; i < table.size(); ++i)
            table[i] = storedValue(map, (*values)[i]);
    });
}

// The values at call time, as floats: colour maps normalise integers by `maximum`, index maps keep them.
template <class T> MapValues copyValues(GLenum map, GLsizei size, const T* values, double maximum) {
    if (!values || size < 1 || size > kMaxPixelMapTable) return nullptr;
    auto copy = std::make_shared<std::vector<float>>(size_t(size));
    for (size_t i = 0; i < copy->size(); ++i)
        (*copy)[i] = isIndexMap(map) ? float(values[i]) : float(double(values[i]) / maximum);
    return copy;
}

// Runs `write(table)` for a query after the checks; the table is one of the context's maps.
template <class WriteFn> void getPixelMap(GLenum map, WriteFn write) {
    runNowVoid([&](Context& ctx) {
        if (rejectInsideBeginEnd(ctx)) return;
        if (!isPixelMap(map)) return setError(ctx, GL_INVALID_ENUM);
        write(ctx.pixelTransfer.maps.of(map));
    });
}

// A stored float as an unsigned integer of at most `maximum`: colour maps scale by it (table 2.9,
// truncated as Mesa does), index maps keep the integer part; both clamped to the type's range.
template <class T> T queriedValue(GLenum map, float value, double maximum) {
    const double converted =
        isIndexMap(map) ? std::trunc(double(value)) : std::trunc(double(value) * maximum);
    return T(std::clamp(std::isnan(converted) ? 0.0 : converted, 0.0, maximum));
}

} // namespace

extern "C" {

void glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat* values) {
    MapValues copy;
    if (values && mapsize >= 1 && mapsize <= kMaxPixelMapTable)
        copy = std::make_shared<const std::vector<float>>(values, values + mapsize);
    pixelMap(map, mapsize, copy);
}

void glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint* values) {
    pixelMap(map, mapsize, copyValues(map, mapsize, values, 4294967295.0));
}

void glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort* values) {
    pixelMap(map, mapsize, copyValues(map, mapsize, values, 65535.0));
}

void glGetPixelMapfv(GLenum map, GLfloat* values) {
    getPixelMap(map, [&](const std::vector<float>& table) {
        if (values) std::copy(table.begin(), table.end(), values);
    });
}

void glGetPixelMapuiv(GLenum map, GLuint* values) {
    getPixelMap(map, [&](const std::vector<float>& table) {
        for (size_t i = 0; values && i < table.size(); ++i)
            values[i] = queriedValue<GLuint>(map, table[i], 4294967295.0);
    });
}

void glGetPixelMapusv(GLenum map, GLushort* values) {
    getPixelMap(map, [&](const std::vector<float>& table) {
        for (size_t i = 0; values && i < table.size(); ++i)
            values[i] = queriedValue<GLushort>(map, table[i], 65535.0);
    });
}

} // extern "C"
