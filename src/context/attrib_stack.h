#pragma once
// glPushAttrib / glPopAttrib and glPushClientAttrib / glPopClientAttrib (GL 1.5 section 6.1.14).
// The state groups of state.h are already cut along the attribute bits, so a push copies the groups
// and a pop copies back those its mask names; a small table says which groups each bit covers where
// a bit spans several (GL_ENABLE_BIT: flags of many groups; GL_POINT_BIT and GL_LINE_BIT: halves of
// PointLineState).

#include "context/client_arrays.h"
#include "context/state.h"
#include "context/texture_objects.h"

#include <GL/gl.h>

#include <optional>
#include <vector>

namespace swgl::context {

struct Context;

// Mesa 22's MAX_ATTRIB_STACK_DEPTH and MAX_CLIENT_ATTRIB_STACK_DEPTH (measured: 16 and 16).
constexpr int kAttribStackLimit = 16;
constexpr int kClientAttribStackLimit = 16;

// The capabilities GL_ENABLE_BIT saves (GL 1.5 table 6.x "enable" column), with their values.
constexpr int kEnableBitCapabilityCount = 61;

// Everything one glPushAttrib saved; `mask` says what a pop restores.
struct ServerAttribs : AttribGroups {
    GLbitfield mask = 0;
    GLuint listBase = 0;
    bool enables[kEnableBitCapabilityCount] = {};
    // The parameters of the textures bound to GL_TEXTURE_1D and GL_TEXTURE_2D (GL_TEXTURE_BIT).
    std::optional<TextureParameters> boundTextures[2];
};

struct ClientAttribs {
    GLbitfield mask = 0;
    PixelStoreState pixelStore;
    ClientArrayState arrays;
};

class AttribStack {
  public:
    // Each returns false, changing nothing, when the stack is full (push) or empty (pop).
    bool push(Context& ctx, GLbitfield mask); // non-const: the capability table hands out flags
    bool pop(Context& ctx);
    bool pushClient(const Context& ctx, GLbitfield mask);
    bool popClient(Context& ctx);

    int depth() const { return int(server_.size()); }
    int clientDepth() const { return int(client_.size()); }

  private:
    std::vector<ServerAttribs> server_;
    std::vector<ClientAttribs> client_;
};

} // namespace swgl::context
