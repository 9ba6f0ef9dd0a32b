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

    void makeContext(GLenum format, int depthBits, int stencilBits, int accumBits = 0) {
        releaseContext();
        context_ = OSMesaCreateContextExt(format, depthBits, stencilBits, accumBits, nullptr);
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

// A current RGBA context (depth 24, stencil 8) on a Size x Size buffer, one per test, with the buffer's
// pixels read back through glReadPixels.
template <int Size> class SquareGlContextTest : public ::testing::Test {
  protected:
    static constexpr int kSize = Size;

    void SetUp() override {
        context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
        ASSERT_NE(context_, nullptr);
        ASSERT_TRUE(OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize));
    }
    void TearDown() override {
        if (!context_) return;
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(context_);
    }

    std::vector<uint8_t> readImage() {
        std::vector<uint8_t> pixels(size_t(kSize) * kSize * 4);
        glReadPixels(0, 0, kSize, kSize, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
        return pixels;
    }

    OSMesaContext context_ = nullptr;
    std::vector<uint8_t> buffer_ = std::vector<uint8_t>(size_t(kSize) * kSize * 4);
};

} // namespace swgl::test
