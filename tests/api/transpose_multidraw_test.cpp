// GL 1.3's transposed matrices (section 2.11.2) and GL 1.4's multi-draws (section 2.8), under their
// core and extension names, in display lists and through glGet. Expected values were read from Mesa
// 22's OSMesa (llvmpipe) with the same calls.
#include "gl_context_fixture.h"

#include <GL/glext.h>

#include <array>
#include <string>

namespace {

using TransposeTest = swgl::test::SquareGlContextTest<8>;
using Matrix = std::array<float, 16>;

// Row-major: translation (5, 6, 7) in the last column, a scale of 2 in x.
constexpr Matrix kRowMajor = {2, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1};
constexpr Matrix kColumnMajor = {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1};

Matrix matrix(GLenum pname) {
    Matrix value{};
    glGetFloatv(pname, value.data());
    return value;
}

TEST_F(TransposeTest, LoadTransposeStoresTheTransposeAndReadsBackBothWays) {
    glLoadTransposeMatrixf(kRowMajor.data());
    EXPECT_EQ(matrix(GL_MODELVIEW_MATRIX), kColumnMajor);
    EXPECT_EQ(matrix(GL_TRANSPOSE_MODELVIEW_MATRIX), kRowMajor);
    glMatrixMode(GL_PROJECTION);
    const std::array<double, 16> rowMajor = {2, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1};
    glLoadTransposeMatrixd(rowMajor.data());
    EXPECT_EQ(matrix(GL_TRANSPOSE_PROJECTION_MATRIX), kRowMajor);
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(kColumnMajor.data());
    EXPECT_EQ(matrix(GL_TRANSPOSE_TEXTURE_MATRIX), kRowMajor);
}

TEST_F(TransposeTest, MultTransposeMultipliesByTheTranspose) {
    glTranslatef(1, 0, 0);
    glMultTransposeMatrixf(kRowMajor.data());
    const Matrix expected = {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 6, 6, 7, 1};
    EXPECT_EQ(matrix(GL_MODELVIEW_MATRIX), expected);
    const std::array<double, 16> rowMajor = {2, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1};
    glLoadIdentity();
    glMultTransposeMatrixd(rowMajor.data());
    EXPECT_EQ(matrix(GL_MODELVIEW_MATRIX), kColumnMajor);
}

TEST_F(TransposeTest, ArbNamesResolveAndTranspose) {
    using MatrixFn = void (*)(const GLfloat*);
    auto load = reinterpret_cast<MatrixFn>(OSMesaGetProcAddress("glLoadTransposeMatrixfARB"));
    auto mult = reinterpret_cast<MatrixFn>(OSMesaGetProcAddress("glMultTransposeMatrixfARB"));
    ASSERT_TRUE(load && mult);
    ASSERT_TRUE(OSMesaGetProcAddress("glLoadTransposeMatrixdARB") &&
                OSMesaGetProcAddress("glMultTransposeMatrixdARB"));
    load(kRowMajor.data());
    EXPECT_EQ(matrix(GL_MODELVIEW_MATRIX), kColumnMajor);
    glLoadIdentity();
    mult(kRowMajor.data());
    EXPECT_EQ(matrix(GL_MODELVIEW_MATRIX), kColumnMajor);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(TransposeTest, DisplayListsRecordTheTransposedMatrix) {
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glLoadTransposeMatrixf(kRowMajor.data());
    glEndList();
    EXPECT_EQ(matrix(GL_MODELVIEW_MATRIX)[12], 0.0f);
    glCallList(list);
    EXPECT_EQ(matrix(GL_MODELVIEW_MATRIX), kColumnMajor);
}

TEST_F(TransposeTest, ExtensionStringNamesTransposeAndMultiDraw) {
    const std::string extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    EXPECT_NE(extensions.find("GL_ARB_transpose_matrix "), std::string::npos);
    EXPECT_NE(extensions.find("GL_EXT_multi_draw_arrays "), std::string::npos);
}

// Two triangles covering the left and the right half of the 8x8 buffer, in pixel coordinates.
struct MultiDrawTest : TransposeTest {
    void SetUp() override {
        TransposeTest::SetUp();
        glMatrixMode(GL_PROJECTION);
        glOrtho(0, kSize, 0, kSize, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(2, GL_FLOAT, 0, vertices.data());
    }
    uint8_t redAt(int x, int y) {
        const std::vector<uint8_t> image = readImage();
        return image[(size_t(y) * kSize + x) * 4];
    }
    // Left half: vertices 0-2 and 3-5; right half: 6-8 and 9-11.
    std::array<float, 24> vertices = {0, 0, 4, 0, 4, 8, 0, 0, 4, 8, 0, 8, 4, 0, 8, 0, 8, 8, 4, 0, 8, 8, 4, 8};
};

TEST_F(MultiDrawTest, ExtNamesDrawEachRange) {
    using MultiArraysFn = void (*)(GLenum, const GLint*, const GLsizei*, GLsizei);
    using MultiElementsFn = void (*)(GLenum, const GLsizei*, GLenum, const void* const*, GLsizei);
    auto arrays = reinterpret_cast<MultiArraysFn>(OSMesaGetProcAddress("glMultiDrawArraysEXT"));
    auto elements = reinterpret_cast<MultiElementsFn>(OSMesaGetProcAddress("glMultiDrawElementsEXT"));
    ASSERT_TRUE(arrays && elements);
    glColor3f(1, 0, 0);
    const GLint firsts[] = {0, 3};
    const GLsizei counts[] = {3, 3};
    arrays(GL_TRIANGLES, firsts, counts, 2);
    EXPECT_EQ(redAt(1, 6), 255);
    EXPECT_EQ(redAt(6, 1), 0);
    const GLubyte right[] = {6, 7, 8, 9, 10, 11};
    const void* indices[] = {right, right + 3};
    glColor3f(0.5f, 0, 0);
    elements(GL_TRIANGLES, counts, GL_UNSIGNED_BYTE, indices, 2);
    EXPECT_EQ(redAt(6, 1), 128);
    EXPECT_EQ(redAt(6, 6), 128);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// A multi-draw compiled into a list keeps the vertices as they were when it was compiled (GL 1.5
// section 5.4: the client's arrays are read at compile time).
TEST_F(MultiDrawTest, CompiledMultiDrawKeepsTheVerticesOfCompileTime) {
    const GLint firsts[] = {6, 9};
    const GLsizei counts[] = {3, 3};
    const GLuint list = glGenLists(1);
    glColor3f(1, 0, 0);
    glNewList(list, GL_COMPILE);
    glMultiDrawArrays(GL_TRIANGLES, firsts, counts, 2);
    glEndList();
    EXPECT_EQ(redAt(6, 6), 0); // compiled only
    for (int i = 12; i < 24; i += 2)
        vertices[i] -= 4; // the right-hand triangles moved onto the left half
    glCallList(list);
    EXPECT_EQ(redAt(6, 6), 255);
    EXPECT_EQ(redAt(6, 1), 255);
    EXPECT_EQ(redAt(1, 6), 0);
}

} // namespace
