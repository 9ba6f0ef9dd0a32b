#pragma once
// The table behind glEnable, glDisable and glIsEnabled (GL 1.5 table 6.x "enable" entries): one row
// per capability, naming the flag it sets and the derived state that depends on it.

#include <GL/gl.h>

#include <cstdint>

namespace swgl::context {

struct Context;

struct Capability {
    GLenum name;
    bool& (*flag)(Context&);
    uint32_t dirtyBits;
};

// The row for `name`, or nullptr when `name` is not a server-side capability.
const Capability* findCapability(GLenum name);

// The flag of a client-side array (glEnableClientState), or nullptr.
bool* findClientArrayFlag(Context& ctx, GLenum array);

} // namespace swgl::context
