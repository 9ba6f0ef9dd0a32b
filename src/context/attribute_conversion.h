#pragma once
// Conversion of integer vertex attributes to float (GL 1.5 section 2.7, table 2.9): unsigned types map
// [0, max] to [0, 1]; signed types map [min, max] to [-1, 1] with (2c + 1) / (2^b - 1).

#include <GL/gl.h>

#include <cstdint>
#include <limits>
#include <type_traits>

namespace swgl::context {

template <class T> float asFloat(T value) {
    return static_cast<float>(value);
}

template <class T> float normalized(T value) {
    if constexpr (std::is_floating_point_v<T>) {
        return static_cast<float>(value);
    } else if constexpr (std::is_unsigned_v<T>) {
        return static_cast<float>(static_cast<double>(value) / std::numeric_limits<T>::max());
    } else {
        using Unsigned = std::make_unsigned_t<T>;
        return static_cast<float>((2.0 * value + 1.0) / std::numeric_limits<Unsigned>::max());
    }
}

// Integer colour parameters of glLight, glMaterial, glLightModel and glFog map [-2^31, 2^31 - 1]
// linearly to [-1, 1] (GL 1.5 section 2.14.2).
inline float colorFromInt(GLint value) {
    return static_cast<float>((2.0 * value + 1.0) / 4294967295.0);
}

} // namespace swgl::context
