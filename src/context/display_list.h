#pragma once
// Display lists. Immediate execution and list compilation share one command form: every compilable
// entry point builds a Command (a callable on the Context) and hands it to submit() (submit.h), which
// runs it, records it, or both. Playing a list runs the same commands again.

#include <GL/gl.h>

#include <functional>
#include <memory>
#include <unordered_map>
#include <vector>

namespace swgl::context {

struct Context;
using Command = std::function<void(Context&)>;

struct DisplayList {
    std::vector<Command> commands;
};

class DisplayListStore {
  public:
    // glGenLists: the first of `count` consecutive unused names, or 0 when none are free.
    GLuint reserveRange(GLsizei count);
    void erase(GLuint first, GLsizei count);
    bool exists(GLuint name) const { return lists_.count(name) != 0; }
    // Shared ownership, so a list that is replaced while it runs stays alive until it returns.
    std::shared_ptr<const DisplayList> find(GLuint name) const;

    // Compilation: begin() starts collecting into a fresh list, which replaces `name` at end().
    void begin(GLuint name, GLenum mode);
    void end();
    bool compiling() const { return compilingName_ != 0; }
    bool executesWhileCompiling() const { return compileMode_ == GL_COMPILE_AND_EXECUTE; }
    GLuint compilingName() const { return compilingName_; }
    GLenum compileMode() const { return compileMode_; }
    void record(Command command) { pending_->commands.push_back(std::move(command)); }

    GLuint listBase = 0;
    int callDepth = 0; // nesting of glCallList during execution, bounded by GL_MAX_LIST_NESTING

  private:
    std::unordered_map<GLuint, std::shared_ptr<const DisplayList>> lists_;
    std::unique_ptr<DisplayList> pending_;
    GLuint compilingName_ = 0;
    GLenum compileMode_ = GL_COMPILE;
};

} // namespace swgl::context
