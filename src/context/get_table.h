#pragma once
// The table behind glGetBooleanv, glGetIntegerv, glGetFloatv and glGetDoublev (GL 1.5 section 6.1.2,
// tables 6.5-6.30): one row per pname says what kind of value it is, how many there are, and how to
// read them from the Context. Values are read as doubles; the entry points convert them to the type
// asked for, with rules that depend on the kind.

#include <GL/gl.h>

namespace swgl::context {

struct Context;

// How a value converts when asked for as another type (GL 1.5 section 6.1.2).
enum class GetKind {
    Boolean,    // to integer 0/1, to float 0.0/1.0
    Integer,    // to boolean: non-zero; to float: exact
    Enum,       // an integer that names an enum
    Float,      // to integer: rounded to nearest
    Normalized, // colour, normal, depth range, depth clear: [-1, 1] maps to the full integer range
    Matrix,     // 16 floats, column-major; converts as Float
};

constexpr int kMaxGetValues = 16;

struct GetValues {
    GetKind kind = GetKind::Integer;
    int count = 0;
    double values[kMaxGetValues] = {};
};

// Fills `out` with the state `pname` names and returns true, or returns false for an unknown pname.
// Enables (glEnable capabilities and client arrays) are read as booleans, as GL 1.5 section 6.1.1 says.
bool readState(Context& ctx, GLenum pname, GetValues& out);

} // namespace swgl::context
