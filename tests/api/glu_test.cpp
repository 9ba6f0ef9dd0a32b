// Debian's libGLU links libOpenGL.so.0, not libGL: with our library folder first in LD_LIBRARY_PATH
// the loader must take our libOpenGL.so.0 (which pulls in libswgl.so.0), and GLU's GL calls must
// reach our context.

#include "gl_context_fixture.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <link.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

// A current 32x32 RGBA context per test (gl_context_fixture.h).
constexpr int kSize = 32;
using GluTest = swgl::test::SquareGlContextTest<kSize>;

// The path of the loaded object whose name ends with `soname`, or "".
std::string loadedPath(const std::string& soname) {
    struct Search {
        std::string soname, path;
    } search{soname, ""};
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* data) {
            auto* s = static_cast<Search*>(data);
            const std::string name = info->dlpi_name ? info->dlpi_name : "";
            if (name.size() >= s->soname.size() &&
                name.compare(name.size() - s->soname.size(), s->soname.size(), s->soname) == 0)
                s->path = name;
            return 0;
        },
        &search);
    return search.path;
}

TEST_F(GluTest, GluLoadsOurLibOpenGL) {
    const std::string path = loadedPath("/libOpenGL.so.0");
    EXPECT_EQ(path.rfind(SWGL_LIB_DIR, 0), 0u) << "libOpenGL.so.0 came from " << path;
}

TEST_F(GluTest, MatrixHelpersChangeOurMatrices) {
    glMatrixMode(GL_PROJECTION);
    gluPerspective(90.0, 1.0, 1.0, 3.0);
    GLfloat projection[16];
    glGetFloatv(GL_PROJECTION_MATRIX, projection);
    // gluPerspective(90, 1, n = 1, f = 3): m[0] = m[5] = cot(45) = 1, m[10] = (f + n) / (n - f) = -2.
    EXPECT_NEAR(projection[0], 1.0f, 1e-6f);
    EXPECT_NEAR(projection[10], -2.0f, 1e-6f);
    EXPECT_FLOAT_EQ(projection[11], -1.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(GluTest, QuadricsDrawIntoOurFramebuffer) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 1, 0);
    GLUquadric* quadric = gluNewQuadric();
    ASSERT_NE(quadric, nullptr);
    gluDisk(quadric, 0.0, 0.8, 24, 1); // a disk of radius 0.8 around the centre, in the xy plane
    gluDeleteQuadric(quadric);
    glFinish();
    const unsigned char* centre = &buffer_[(kSize / 2 * kSize + kSize / 2) * 4];
    EXPECT_EQ(centre[1], 255) << "the disk drawn by GLU must be in our buffer";
    EXPECT_EQ(buffer_[1], 0) << "the corner stays clear";
}

TEST_F(GluTest, Build2DMipmapsUploadsThroughOurTexImage) {
    std::vector<unsigned char> texels(8 * 8 * 4, 200);
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, texels.data()), 0);
    GLint width = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
    EXPECT_EQ(width, 8);
    glDeleteTextures(1, &texture);
}

} // namespace
