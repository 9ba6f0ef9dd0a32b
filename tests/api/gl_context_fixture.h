#pragma once
// A current OSMesa context for API tests: one per test, on a small RGBA buffer. Tests link libswgl,
// which exports every gl* and OSMesa* symbol.

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace swgl::test {

class GlContextTest : public ::testing::Test {
  protected:
    static constexpr int kWidth = 16, kHeight = 16;

    void SetUp() override { makeContext(OSMESA_RGBA, 24, 8); }
    void TearDown() override { releaseContext(); }

    void makeContext(GLenum format, int depthBits, int stencilBits) {
        releaseContext();
        context_ = OSMesaCreateContextExt(format, depthBits, stencilBits, 0, nullptr);
        ASSERT_NE(context_, nullptr);
        ASSERT_TRUE(OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kWidth, kHeight));
        ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    }

    void releaseContext() {
        if (!context_) return;
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(context_);
        context_ = nullptr;
    }

    OSMesaContext context_ = nullptr;
    std::vector<uint8_t> buffer_ = std::vector<uint8_t>(kWidth * kHeight * 4);
};

} // namespace swgl::test
