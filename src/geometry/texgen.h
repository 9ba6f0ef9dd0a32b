#pragma once
// Texture coordinate generation (GL 1.5 section 2.11.4): per vertex, the enabled coordinates of
// S, T, R, Q are computed from the vertex and replace the current texture coordinate before the
// texture matrix. validate() fills a TexGenStage; with no coordinate enabled the vertex stage never
// calls in here.

#include "math/mat4.h"
#include "math/vec.h"

#include <cstdint>

namespace swgl::geometry {

enum class TexGenMode : uint8_t { ObjectLinear, EyeLinear, SphereMap, ReflectionMap, NormalMap };

struct TexGenStage {
    bool enabled = false;        // at least one coordinate is generated
    bool needsEyePos = false;    // a mode reads the eye-space position
    bool needsEyeNormal = false; // a sphere, reflection or normal map is generated
    uint8_t coordMask = 0;       // bit i: coordinate i (S, T, R, Q) is generated
    TexGenMode mode[4] = {};
    Vec4 objectPlane[4];
    Vec4 eyePlane[4]; // already multiplied by the inverse modelview of glTexGen time
    // The eye-space normal as lighting computes it (section 2.11.3), for the sphere, reflection and
    // normal maps.
    Mat4 normalMatrix = Mat4::identity(); // inverse transpose of the modelview
    bool normalize = false;
    bool rescaleNormal = false;
    float rescaleFactor = 1.0f;
};

// Sets enabled, needsEyePos and needsEyeNormal from coordMask and mode (validate time).
void summarizeTexGen(TexGenStage& stage);

// The texture coordinate of one vertex: `current` with the generated coordinates replaced.
Vec4 generateTexCoord(const TexGenStage& stage, const Vec4& objectPos, const Vec4& eyePos,
                      const Vec3& objectNormal, const Vec4& current);

} // namespace swgl::geometry
