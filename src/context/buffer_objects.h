#pragma once
// Buffer objects (GL 1.5 section 2.9): a table from name to BufferObject. Name 0 is no buffer: with it
// bound, array pointers and indices are client memory. An object exists from its first glBindBuffer on
// (a name glGenBuffers returned but nobody bound is reserved, not yet a buffer: glIsBuffer is false).
//
// Objects are held by shared_ptr: an array binding, a pushed client attribute set or another context
// keeps a deleted object's data alive instead of reading freed memory.

#include <GL/gl.h>

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace swgl::context {

struct BufferObject {
    std::vector<unsigned char> data; // its size is BUFFER_SIZE
    GLenum usage = GL_STATIC_DRAW;   // GL 1.5 table 2.6 defaults
    GLenum access = GL_READ_WRITE;
    bool mapped = false;
};

// A binding point (GL_ARRAY_BUFFER, an array's buffer, ...): the name as glGet reports it, and the object.
struct BufferBinding {
    GLuint name = 0;
    std::shared_ptr<BufferObject> object;
};

class BufferObjects {
  public:
    // The object named `name`, or null when there is none (always for 0).
    std::shared_ptr<BufferObject> find(GLuint name) const;
    // glBindBuffer: the binding for `name`, creating its object on the first bind; 0 binds nothing.
    BufferBinding bind(GLuint name);
    // glGenBuffers: `count` names not in use, reserved until deleted.
    void generate(int count, GLuint* names);
    // glDeleteBuffers: frees the name; 0 and unused names are ignored.
    void erase(GLuint name);
    bool isBuffer(GLuint name) const { return name != 0 && objects_.count(name) != 0; }

  private:
    std::unordered_map<GLuint, std::shared_ptr<BufferObject>> objects_;
    std::unordered_set<GLuint> reservedNames_; // generated but not yet bound
    GLuint nextName_ = 1;
};

// Where array data starts: `pointer` itself in client memory, or `pointer` as a byte offset into the
// buffer. Null when the buffer holds nothing at that offset.
const unsigned char* resolveArrayPointer(const BufferBinding& buffer, const void* pointer);

} // namespace swgl::context
