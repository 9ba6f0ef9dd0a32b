#include "context/texture_objects.h"

#include <algorithm>

namespace swgl::context {

bool usesMipmaps(GLenum minFilter) {
    return minFilter != GL_NEAREST && minFilter != GL_LINEAR;
}

int lastLevelRead(const TextureObject& texture) {
    const int base = texture.baseLevel;
    if (!usesMipmaps(texture.minFilter) || base >= kMaxTextureLevels) return base;
    const TextureImage& image = texture.levels[base];
    int last = base;
    for (int size = std::max(image.width, image.height); size > 1; size /= 2)
        ++last;
    return std::min(last, texture.maxLevel);
}

// GL 1.5 section 3.8.10 with GL 1.2's level range: the base level defined, and with a mipmapping min
// filter every level from it to lastLevelRead halving in size, in the base level's internal format.
bool isComplete(const TextureObject& texture) {
    const int base = texture.baseLevel;
    if (base >= kMaxTextureLevels || !texture.levels[base].defined()) return false;
    if (!usesMipmaps(texture.minFilter)) return true;
    if (base > texture.maxLevel) return false;
    const TextureImage& baseImage = texture.levels[base];
    const int last = lastLevelRead(texture);
    if (last >= kMaxTextureLevels) return false;
    int width = baseImage.width, height = baseImage.height;
    for (int level = base + 1; level <= last; ++level) {
        width = std::max(width / 2, 1);
        height = std::max(height / 2, 1);
        const TextureImage& image = texture.levels[level];
        if (image.width != width || image.height != height ||
            image.internalFormat != baseImage.internalFormat)
            return false;
    }
    return true;
}

TextureObjects::TextureObjects() {
    objects_[0];
}

TextureObject* TextureObjects::find(GLuint name) {
    auto it = objects_.find(name);
    return it == objects_.end() ? nullptr : &it->second;
}

const TextureObject* TextureObjects::find(GLuint name) const {
    auto it = objects_.find(name);
    return it == objects_.end() ? nullptr : &it->second;
}

TextureObject& TextureObjects::bind(GLuint name) {
    reservedNames_.erase(name);
    TextureObject& texture = objects_[name];
    return texture;
}

void TextureObjects::generate(int count, GLuint* names) {
    for (int i = 0; i < count; ++i) {
        while (objects_.count(nextName_) || reservedNames_.count(nextName_) || nextName_ == 0)
            ++nextName_;
        reservedNames_.insert(nextName_);
        names[i] = nextName_++;
    }
}

void TextureObjects::erase(GLuint name) {
    if (name == 0) return;
    objects_.erase(name);
    reservedNames_.erase(name);
}

bool TextureObjects::isTexture(GLuint name) const {
    const TextureObject* texture = find(name);
    return name != 0 && texture != nullptr; // objects exist only once bound (GL 1.5 3.8.12)
}

} // namespace swgl::context
