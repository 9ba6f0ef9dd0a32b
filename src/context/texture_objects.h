#pragma once
// Texture objects (GL 1.5 section 3.8.12): a table from name to TextureObject, per context. Name 0 is
// the default texture, which always exists and cannot be deleted. Texels are kept as RGBA8 whatever the
// internal format, with the channels a base format lacks expanded as table 3.15 and the texture
// functions read them (L -> (L, L, L, 1), I -> (I, I, I, I), A -> (0, 0, 0, A), RGB -> (R, G, B, 1)).

#include "raster/texture.h"

#include <GL/gl.h>

#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace swgl::context {

// Largest width or height glTexImage2D accepts, as Mesa 22's llvmpipe reports GL_MAX_TEXTURE_SIZE
// (measured), and the mipmap levels that allows: 0 .. log2(16384). glGet must report the same value.
constexpr int kMaxTextureSize2D = 16384;
constexpr int kMaxTextureLevels = raster::kMaxTextureLevels;
static_assert(kMaxTextureSize2D == 1 << (kMaxTextureLevels - 1));

struct TextureImage {
    int width = 0, height = 0;
    GLenum internalFormat = 1; // as the application gave it, reported by glGetTexLevelParameter
    raster::TextureBaseFormat baseFormat = raster::TextureBaseFormat::Luminance;
    std::vector<uint8_t> texels; // RGBA8, rows bottom-up
    bool defined() const { return width > 0 && height > 0; }
};

// A texture object's parameters, at their GL 1.5 table 6.16 defaults: apart from its images, so that
// GL_TEXTURE_BIT can save and restore them as one (table 6.19).
struct TextureParameters {
    // GL_TEXTURE_WRAP_R (GL 1.2) is every texture's state, whatever its target; only 3D textures read it.
    GLenum wrapS = GL_REPEAT, wrapT = GL_REPEAT, wrapR = GL_REPEAT;
    GLenum minFilter = GL_NEAREST_MIPMAP_LINEAR, magFilter = GL_LINEAR;
    float borderColor[4] = {0, 0, 0, 0};
    float priority = 1.0f;
    // GL 1.2's level range and lambda clamps and GL 1.4's bias.
    int baseLevel = 0, maxLevel = 1000;
    float minLod = -1000.0f, maxLod = 1000.0f, lodBias = 0.0f;
};

struct TextureObject : TextureParameters {
    GLenum target = GL_NONE; // GL_TEXTURE_1D or _2D from its first glBindTexture on
    TextureImage levels[kMaxTextureLevels];
};

// The last level a complete texture's sampling reads (q of GL 1.5 section 3.8.8): the base level
// without mipmaps, else the 1x1 level or maxLevel, whichever comes first.
int lastLevelRead(const TextureObject& texture);

// Whether `minFilter` reads mipmap levels other than the base level.
bool usesMipmaps(GLenum minFilter);

// GL 1.5 section 3.8.10 with GL 1.2's level range: the base level defined, and with a mipmapping min
// filter every level from it to lastLevelRead, each half the size of the one before (rounded down, at
// least 1) with the same internal format.
bool isComplete(const TextureObject& texture);

class TextureObjects {
  public:
    TextureObjects();

    // The object named `name`, or nullptr when the name has no object yet (0 always has one).
    TextureObject* find(GLuint name);
    const TextureObject* find(GLuint name) const;
    // glBindTexture: creates the object on first bind; glIsTexture is true only from then on.
    TextureObject& bind(GLuint name);
    // glGenTextures: `count` names not in use, reserved until deleted.
    void generate(int count, GLuint* names);
    // glDeleteTextures: frees the names and their objects; 0 and unused names are ignored.
    void erase(GLuint name);
    bool isTexture(GLuint name) const;

  private:
    std::unordered_map<GLuint, TextureObject> objects_;
    std::unordered_set<GLuint> reservedNames_; // generated but not yet bound
    GLuint nextName_ = 1;
};

} // namespace swgl::context
