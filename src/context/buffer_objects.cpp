#include "context/buffer_objects.h"

namespace swgl::context {

std::shared_ptr<BufferObject> BufferObjects::find(GLuint name) const {
    auto it = objects_.find(name);
    return it == objects_.end() ? nullptr : it->second;
}

BufferBinding BufferObjects::bind(GLuint name) {
    if (name == 0) return {};
    reservedNames_.erase(name);
    std::shared_ptr<BufferObject>& object = objects_[name];
    if (!object) object = std::make_shared<BufferObject>();
    return {name, object};
}

void BufferObjects::generate(int count, GLuint* names) {
    for (int i = 0; i < count; ++i) {
        while (nextName_ == 0 || objects_.count(nextName_) || reservedNames_.count(nextName_))
            ++nextName_;
        reservedNames_.insert(nextName_);
        names[i] = nextName_++;
    }
}

void BufferObjects::erase(GLuint name) {
    if (name == 0) return;
    objects_.erase(name);
    reservedNames_.erase(name);
}

const unsigned char* resolveArrayPointer(const BufferBinding& buffer, const void* pointer) {
    if (!buffer.object) return static_cast<const unsigned char*>(pointer);
    const std::vector<unsigned char>& data = buffer.object->data;
    const auto offset = reinterpret_cast<uintptr_t>(pointer);
    return offset < data.size() ? data.data() + offset : nullptr;
}

} // namespace swgl::context
