#include "context/texture_objects.h"

#include <algorithm>

namespace swgl::context {

bool usesMipmaps(GLenum minFilter) {
    return minFilter != GL_NEAREST && minFilter != GL_LINEAR;
}

bool isComplete(const TextureObject& texture) {
    const TextureImage& base = texture.levels[0];
    if (!base.defined()) return false;
    if (!usesMipmaps(texture.minFilter)) return true;
    int width = base.width, height = base.height;
    for (int level = 1; width > 1 || height > 1; ++level) {
        width = std::max(width / 2, 1);
        height = std::max(height / 2, 1);
        if (level >= kMaxTextureLevels) return false;
        const TextureImage& image = texture.levels[level];
        if (image.width != width || image.height != height || image.internalFormat != base.internalFormat)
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
