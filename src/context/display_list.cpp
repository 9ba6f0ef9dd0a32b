#include "context/display_list.h"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace swgl::context {

GLuint DisplayListStore::reserveRange(GLsizei count) {
    // GL lets glGenLists return 0 when it cannot find the range; a bound keeps a huge request from
    // exhausting memory.
    constexpr GLsizei kMaxReservation = 1 << 20;
    if (count > kMaxReservation) return 0;
    // Names are handed out above the highest one in use; a reserved name exists (as an empty list) so
    // glIsList reports it, as Mesa does.
    GLuint highest = 0;
    for (const auto& entry : lists_)
        highest = std::max(highest, entry.first);
    if (static_cast<uint64_t>(highest) + static_cast<uint64_t>(count) > std::numeric_limits<GLuint>::max())
        return 0;
    GLuint first = highest + 1;
    auto empty = std::make_shared<const DisplayList>();
    for (GLsizei i = 0; i < count; ++i)
        lists_[first + i] = empty;
    return first;
}

void DisplayListStore::erase(GLuint first, GLsizei count) {
    // Walks whichever is smaller, the range or the lists, so glDeleteLists(1, INT_MAX) is quick.
    const uint64_t last = static_cast<uint64_t>(first) + static_cast<uint64_t>(count); // exclusive
    if (static_cast<uint64_t>(count) > lists_.size()) {
        std::erase_if(lists_, [&](const auto& entry) { return entry.first >= first && entry.first < last; });
        return;
    }
    for (uint64_t name = first; name < last; ++name)
        lists_.erase(static_cast<GLuint>(name));
}

std::shared_ptr<const DisplayList> DisplayListStore::find(GLuint name) const {
    auto found = lists_.find(name);
    return found == lists_.end() ? nullptr : found->second;
}

void DisplayListStore::begin(GLuint name, GLenum mode) {
    pending_ = std::make_unique<DisplayList>();
    compilingName_ = name;
    compileMode_ = mode;
}

void DisplayListStore::end() {
    lists_[compilingName_] = std::shared_ptr<const DisplayList>(std::move(pending_));
    compilingName_ = 0;
    compileMode_ = GL_COMPILE;
}

} // namespace swgl::context
