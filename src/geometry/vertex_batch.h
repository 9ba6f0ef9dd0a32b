#pragma once
// The vertices of one glBegin/glEnd (or one glDrawArrays/glDrawElements), in object space, with the
// attributes current when each vertex was specified. Structure of arrays, so later stages can run over
// one attribute at a time.

#include "lighting/lighting_state.h"
#include "math/vec.h"

#include <cstdint>
#include <vector>

namespace swgl::geometry {

// glMaterial between glBegin and glEnd: vertices from firstVertex on use these materials.
struct MaterialChange {
    int firstVertex;
    lighting::Material front, back;
};

struct VertexBatch {
    std::vector<Vec4> objectPos;
    std::vector<Vec4> color;
    std::vector<Vec4> secondaryColor; // glSecondaryColor (GL 1.4); read only when GL_COLOR_SUM is on
    std::vector<float> fogCoord;      // glFogCoord (GL 1.4); read only with GL_FOG_COORDINATE fog
    std::vector<Vec3> normal;
    std::vector<Vec4> texCoord;
    std::vector<uint8_t> edgeFlag;
    // Empty unless the material changed inside this glBegin/glEnd; then the first entry (vertex 0)
    // holds the materials current at glBegin.
    std::vector<MaterialChange> materialChanges;
    // glDrawElements: the primitives' vertices as indices into the arrays above, so each vertex is
    // transformed and lit once however often the mesh uses it. Empty: vertices in order.
    std::vector<uint32_t> indices;

    int size() const { return static_cast<int>(objectPos.size()); }
    void clear() {
        objectPos.clear();
        color.clear();
        secondaryColor.clear();
        fogCoord.clear();
        normal.clear();
        texCoord.clear();
        edgeFlag.clear();
        materialChanges.clear();
        indices.clear();
        refused = false;
    }
    // Room for `count` vertices in every attribute (appended ones are then written in place). All are
    // reserved before any grows, so a refused allocation leaves them one length (out_of_memory.h).
    void resize(size_t count) {
        reserve(count);
        objectPos.resize(count);
        color.resize(count);
        secondaryColor.resize(count);
        fogCoord.resize(count);
        normal.resize(count);
        texCoord.resize(count);
        edgeFlag.resize(count);
    }

    // Every attribute's room at least `count`. objectPos, whose room append() checks, grows last: when
    // a reserve is refused part way, its room is still short and the next append() tries again.
    void reserve(size_t count) {
        reserveEach(count, color, secondaryColor, fogCoord, normal, texCoord, edgeFlag, objectPos);
    }
    template <class... Attributes> static void reserveEach(size_t count, Attributes&... attributes) {
        ((attributes.capacity() < count ? attributes.reserve(count) : void()), ...);
    }

    // Room for the next vertex. When memory is refused the std::bad_alloc goes on to the command's
    // guard (GL_OUT_OF_MEMORY) and `refused` stays set: the vertices after it, up to the next clear(),
    // are dropped without asking again (a glBegin/glEnd of millions of them would otherwise throw once
    // a vertex), and false says so.
    bool grow() {
        if (refused) return false;
        refused = true;
        reserve(objectPos.size() * 2 + 16);
        refused = false;
        return true;
    }
    bool refused = false;

    // How many vertices the primitives take, counting repeats.
    int elementCount() const { return indices.empty() ? size() : static_cast<int>(indices.size()); }
    // Always inlined into the entry point that appends, so that its arguments stay in registers: built
    // on the stack for an out-of-line call, a 16-byte load of a vector just stored as scalars stalled
    // (store forwarding fails), most of append's time.
    [[gnu::always_inline]] void append(const Vec4& position, const Vec4& vertexColor,
                                       const Vec4& vertexSecondaryColor, float vertexFogCoord,
                                       const Vec3& vertexNormal, const Vec4& vertexTexCoord,
                                       bool vertexEdgeFlag) {
        if (objectPos.size() == objectPos.capacity() && !grow()) return;
        objectPos.push_back(position);
        color.push_back(vertexColor);
        secondaryColor.push_back(vertexSecondaryColor);
        fogCoord.push_back(vertexFogCoord);
        normal.push_back(vertexNormal);
        texCoord.push_back(vertexTexCoord);
        edgeFlag.push_back(vertexEdgeFlag ? 1 : 0);
    }
};

} // namespace swgl::geometry
