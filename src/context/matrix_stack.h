#pragma once
// One of GL's matrix stacks (modelview, projection, texture): the top is the current matrix.

#include "math/mat4.h"

#include <vector>

namespace swgl::context {

class MatrixStack {
  public:
    explicit MatrixStack(int maxDepth) : maxDepth_(maxDepth) {
        stack_.reserve(maxDepth);
        stack_.push_back(Mat4::identity());
    }

    const Mat4& top() const { return stack_.back(); }
    void load(const Mat4& matrix) { stack_.back() = matrix; }
    void multiply(const Mat4& matrix) { stack_.back() = stack_.back() * matrix; }
    int depth() const { return static_cast<int>(stack_.size()); }
    int maxDepth() const { return maxDepth_; }

    // Both return false (and change nothing) on GL_STACK_OVERFLOW / GL_STACK_UNDERFLOW.
    bool push() {
        if (depth() >= maxDepth_) return false;
        stack_.push_back(stack_.back());
        return true;
    }
    bool pop() {
        if (depth() <= 1) return false;
        stack_.pop_back();
        return true;
    }

  private:
    int maxDepth_;
    std::vector<Mat4> stack_;
};

} // namespace swgl::context
