// Evaluators through the exported API (GL 1.5 sections 5.1, 6.1.3): the initial maps, glMap / glGetMap
// round trips, the grid and enable state, GL_EVAL_BIT, errors leaving state unchanged, display lists
// keeping the control points given at compile time, and the vertices evaluation generates.
#include "gl_context_fixture.h"

#include <GL/gl.h>

#include <gtest/gtest.h>

#include <vector>

namespace {

using EvaluatorApi = swgl::test::GlContextTest;

std::vector<float> coefficients(GLenum target, int count) {
    std::vector<float> values(count, -99.0f);
    glGetMapfv(target, GL_COEFF, values.data());
    return values;
}

// Draws one point at the evaluated position of u and returns the colour of the pixel it covers.
std::vector<uint8_t> readPixel(int x, int y) {
    std::vector<uint8_t> pixel(4);
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.data());
    return pixel;
}

TEST_F(EvaluatorApi, InitialMapsHoldTheInitialCurrentValues) {
    EXPECT_EQ(coefficients(GL_MAP1_COLOR_4, 4), (std::vector<float>{1, 1, 1, 1}));
    EXPECT_EQ(coefficients(GL_MAP2_NORMAL, 3), (std::vector<float>{0, 0, 1}));
    EXPECT_EQ(coefficients(GL_MAP1_VERTEX_4, 4), (std::vector<float>{0, 0, 0, 1}));
    EXPECT_EQ(coefficients(GL_MAP2_TEXTURE_COORD_4, 4), (std::vector<float>{0, 0, 0, 1}));
    EXPECT_EQ(coefficients(GL_MAP1_INDEX, 1), (std::vector<float>{1}));
    GLint order[2] = {-1, -1};
    glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, order);
    EXPECT_EQ(order[0], 1);
    EXPECT_EQ(order[1], 1);
    GLdouble domain[4] = {};
    glGetMapdv(GL_MAP2_VERTEX_3, GL_DOMAIN, domain);
    EXPECT_EQ(domain[0], 0.0);
    EXPECT_EQ(domain[1], 1.0);
    EXPECT_EQ(domain[2], 0.0);
    EXPECT_EQ(domain[3], 1.0);
    GLint maxOrder = 0;
    glGetIntegerv(GL_MAX_EVAL_ORDER, &maxOrder);
    EXPECT_EQ(maxOrder, 30);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(EvaluatorApi, Map1StoresPackedPointsDomainAndOrder) {
    // Stride 5 with three-component points: the two unused floats of each point are dropped.
    const GLfloat points[] = {1, 2, 3, -1, -1, 4, 5, 6, -1, -1, 7, 8, 9.6f, -1, -1};
    glMap1f(GL_MAP1_VERTEX_3, 2.0f, 5.0f, 5, 3, points);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(coefficients(GL_MAP1_VERTEX_3, 9), (std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8, 9.6f}));
    GLint order = 0;
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
    EXPECT_EQ(order, 3);
    GLfloat domain[2] = {};
    glGetMapfv(GL_MAP1_VERTEX_3, GL_DOMAIN, domain);
    EXPECT_EQ(domain[0], 2.0f);
    EXPECT_EQ(domain[1], 5.0f);
    GLint rounded[9] = {};
    glGetMapiv(GL_MAP1_VERTEX_3, GL_COEFF, rounded);
    EXPECT_EQ(rounded[8], 10); // 9.6 rounds to nearest
}

TEST_F(EvaluatorApi, Map2StoresPointsWithVFastest) {
    // uorder 2, vorder 3, one-component points laid out with ustride 1 and vstride 2 (u fastest).
    const GLdouble points[] = {0, 10, 1, 11, 2, 12};
    glMap2d(GL_MAP2_TEXTURE_COORD_1, 0, 1, 1, 2, -1, 1, 2, 3, points);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(coefficients(GL_MAP2_TEXTURE_COORD_1, 6), (std::vector<float>{0, 1, 2, 10, 11, 12}));
    GLint order[2] = {};
    glGetMapiv(GL_MAP2_TEXTURE_COORD_1, GL_ORDER, order);
    EXPECT_EQ(order[0], 2);
    EXPECT_EQ(order[1], 3);
    GLfloat domain[4] = {};
    glGetMapfv(GL_MAP2_TEXTURE_COORD_1, GL_DOMAIN, domain);
    EXPECT_EQ(domain[2], -1.0f);
    EXPECT_EQ(domain[3], 1.0f);
}

TEST_F(EvaluatorApi, BadArgumentsRaiseErrorsAndChangeNothing) {
    const GLfloat points[8 * 4 * 4] = {};
    struct Case {
        const char* what;
        void (*call)(const GLfloat*);
        GLenum error;
    };
    const Case cases[] = {
        {"u1 == u2", [](const GLfloat* p) { glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, p); }, GL_INVALID_VALUE},
        {"order 0", [](const GLfloat* p) { glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, p); }, GL_INVALID_VALUE},
        {"order 31", [](const GLfloat* p) { glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 31, p); }, GL_INVALID_VALUE},
        {"stride 2", [](const GLfloat* p) { glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, p); }, GL_INVALID_VALUE},
        {"2D target", [](const GLfloat* p) { glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, p); }, GL_INVALID_ENUM},
        {"bad target", [](const GLfloat* p) { glMap1f(GL_TEXTURE_2D, 0, 1, 3, 2, p); }, GL_INVALID_ENUM},
        {"v1 == v2", [](const GLfloat* p) { glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 2, 2, 6, 2, p); },
         GL_INVALID_VALUE},
        {"vstride 2", [](const GLfloat* p) { glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 2, 2, p); },
         GL_INVALID_VALUE},
        {"1D target", [](const GLfloat* p) { glMap2f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, p); },
         GL_INVALID_ENUM},
        {"grid 0", [](const GLfloat*) { glMapGrid1f(0, 0, 1); }, GL_INVALID_VALUE},
        {"grid2 v 0", [](const GLfloat*) { glMapGrid2f(2, 0, 1, 0, 0, 1); }, GL_INVALID_VALUE},
        {"mesh1 fill", [](const GLfloat*) { glEvalMesh1(GL_FILL, 0, 1); }, GL_INVALID_ENUM},
        {"mesh2 mode", [](const GLfloat*) { glEvalMesh2(GL_TRIANGLES, 0, 1, 0, 1); }, GL_INVALID_ENUM},
    };
    for (const Case& c : cases) {
        c.call(points);
        EXPECT_EQ(glGetError(), c.error) << c.what;
        EXPECT_EQ(coefficients(GL_MAP1_VERTEX_3, 3), (std::vector<float>{0, 0, 0})) << c.what;
        EXPECT_EQ(coefficients(GL_MAP2_VERTEX_3, 3), (std::vector<float>{0, 0, 0})) << c.what;
        GLint segments[2] = {};
        glGetIntegerv(GL_MAP2_GRID_SEGMENTS, segments);
        EXPECT_EQ(segments[0], 1) << c.what;
        EXPECT_EQ(segments[1], 1) << c.what;
    }
    GLfloat value = 0;
    glGetMapfv(GL_TEXTURE_2D, GL_COEFF, &value);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glGetMapfv(GL_MAP1_VERTEX_3, GL_TEXTURE_2D, &value);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(EvaluatorApi, MapAndMeshAndGetMapAreRejectedInsideBeginEnd) {
    const GLfloat points[6] = {1, 1, 1, 2, 2, 2};
    glBegin(GL_POINTS);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, points);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(coefficients(GL_MAP1_VERTEX_3, 3), (std::vector<float>{0, 0, 0}));
    for (auto call : {+[] { glEvalMesh1(GL_LINE, 0, 1); }, +[] { glMapGrid1f(4, 0, 1); },
                      +[] {
                          GLfloat v[3];
                          glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, v);
                      }}) {
        glBegin(GL_POINTS);
        call();
        glEnd();
        EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    }
}

TEST_F(EvaluatorApi, GridAndEnablesRoundTripAndEvalBitRestoresThem) {
    glMapGrid1d(7, 0.5, 2.5);
    glMapGrid2f(3, -1, 1, 5, 2, 4);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_AUTO_NORMAL);
    EXPECT_TRUE(glIsEnabled(GL_MAP2_COLOR_4));
    EXPECT_TRUE(glIsEnabled(GL_AUTO_NORMAL));
    EXPECT_FALSE(glIsEnabled(GL_MAP1_COLOR_4));
    GLboolean flag = GL_FALSE;
    glGetBooleanv(GL_AUTO_NORMAL, &flag);
    EXPECT_EQ(flag, GL_TRUE);
    GLfloat domain1[2] = {}, domain2[4] = {};
    GLint segments1 = 0, segments2[2] = {};
    glGetFloatv(GL_MAP1_GRID_DOMAIN, domain1);
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &segments1);
    glGetFloatv(GL_MAP2_GRID_DOMAIN, domain2);
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, segments2);
    EXPECT_EQ(domain1[0], 0.5f);
    EXPECT_EQ(domain1[1], 2.5f);
    EXPECT_EQ(segments1, 7);
    EXPECT_EQ(domain2[0], -1.0f);
    EXPECT_EQ(domain2[3], 4.0f);
    EXPECT_EQ(segments2[0], 3);
    EXPECT_EQ(segments2[1], 5);

    const GLfloat points[6] = {1, 2, 3, 4, 5, 6};
    glPushAttrib(GL_EVAL_BIT);
    glMapGrid1f(2, 0, 1);
    glDisable(GL_MAP2_COLOR_4);
    glEnable(GL_MAP1_VERTEX_4);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, points); // the maps are no attribute state
    glPopAttrib();
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &segments1);
    EXPECT_EQ(segments1, 7);
    EXPECT_TRUE(glIsEnabled(GL_MAP2_COLOR_4));
    EXPECT_FALSE(glIsEnabled(GL_MAP1_VERTEX_4));
    EXPECT_EQ(coefficients(GL_MAP1_VERTEX_3, 6), (std::vector<float>{1, 2, 3, 4, 5, 6}));

    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_AUTO_NORMAL);
    glEnable(GL_MAP1_TEXTURE_COORD_2);
    glMapGrid1f(2, 0, 1); // not enable state: stays
    glPopAttrib();
    EXPECT_TRUE(glIsEnabled(GL_AUTO_NORMAL));
    EXPECT_FALSE(glIsEnabled(GL_MAP1_TEXTURE_COORD_2));
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &segments1);
    EXPECT_EQ(segments1, 2);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(EvaluatorApi, DisplayListKeepsControlPointsOfCompileTime) {
    GLfloat points[6] = {1, 2, 3, 4, 5, 6};
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, points);
    glMapGrid1f(9, 0, 1);
    glEndList();
    points[0] = 100; // changing the array after compilation changes nothing
    EXPECT_EQ(coefficients(GL_MAP1_VERTEX_3, 3), (std::vector<float>{0, 0, 0})); // GL_COMPILE: not run
    glCallList(list);
    EXPECT_EQ(coefficients(GL_MAP1_VERTEX_3, 6), (std::vector<float>{1, 2, 3, 4, 5, 6}));
    GLint segments = 0;
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &segments);
    EXPECT_EQ(segments, 9);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(EvaluatorApi, ErrorsInAListAreRaisedWhenItRuns) {
    const GLfloat points[6] = {};
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 1, 2, points); // stride below 3
    glEndList();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glCallList(list);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
}

// A pixel-centred orthographic view, so an evaluated point at (x + 0.5, y + 0.5) covers pixel (x, y).
void usePixelView() {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 16, 0, 16, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
}

TEST_F(EvaluatorApi, EvalCoordDrawsTheCurvePointAndKeepsCurrentValues) {
    usePixelView();
    // A quadratic Bezier from (0.5, 0.5) over control (8.5, 16.5) to (12.5, 0.5): at u = 0.5 it is
    // 0.25 P0 + 0.5 P1 + 0.25 P2 = (7.5, 8.5).
    const GLfloat positions[] = {0.5f, 0.5f, 0, 8.5f, 16.5f, 0, 12.5f, 0.5f, 0};
    const GLfloat colours[] = {1, 0, 0, 1, 0, 0, 1, 1};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 3, positions);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, colours);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glColor4f(0, 1, 0, 1);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEnd();
    EXPECT_EQ(readPixel(7, 8), (std::vector<uint8_t>{128, 0, 128, 255}));
    GLfloat current[4] = {};
    glGetFloatv(GL_CURRENT_COLOR, current);
    EXPECT_EQ(current[0], 0.0f);
    EXPECT_EQ(current[1], 1.0f); // the evaluated colour did not become current

    // Without a vertex map no vertex is generated.
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_MAP1_VERTEX_3);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEnd();
    EXPECT_EQ(readPixel(7, 8), (std::vector<uint8_t>{0, 0, 0, 0}));
}

TEST_F(EvaluatorApi, EvalMesh2FillCoversTheMappedSquare) {
    usePixelView();
    // A bilinear patch over pixels 4..12 in x and y, coloured by a one-point colour map.
    const GLfloat corners[] = {4, 4, 0, 4, 12, 0, 12, 4, 0, 12, 12, 0};
    const GLfloat blue[] = {0, 0, 1, 1};
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, corners);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 1, 0, 1, 4, 1, blue);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2f(4, 0, 1, 4, 0, 1);
    glEvalMesh2(GL_FILL, 0, 4, 0, 4);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(readPixel(4, 4), (std::vector<uint8_t>{0, 0, 255, 255}));
    EXPECT_EQ(readPixel(11, 11), (std::vector<uint8_t>{0, 0, 255, 255}));
    EXPECT_EQ(readPixel(12, 8), (std::vector<uint8_t>{0, 0, 0, 0}));
    EXPECT_EQ(readPixel(3, 8), (std::vector<uint8_t>{0, 0, 0, 0}));

    // Only the lower half of the grid rows: j from 0 to 2.
    glClear(GL_COLOR_BUFFER_BIT);
    glEvalMesh2(GL_FILL, 0, 4, 0, 2);
    EXPECT_EQ(readPixel(8, 7), (std::vector<uint8_t>{0, 0, 255, 255}));
    EXPECT_EQ(readPixel(8, 8), (std::vector<uint8_t>{0, 0, 0, 0}));
}

TEST_F(EvaluatorApi, EvalPointUsesTheGridAndCompilesIntoLists) {
    usePixelView();
    const GLfloat line[] = {0, 0, 0, 16, 16, 0};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, line);
    glEnable(GL_MAP1_VERTEX_3);
    glMapGrid1f(32, 0, 1); // grid point i sits at (i / 2, i / 2)
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBegin(GL_POINTS);
    glEvalPoint1(11); // (5.5, 5.5): pixel (5, 5)
    glEnd();
    glEndList();
    EXPECT_EQ(readPixel(5, 5), (std::vector<uint8_t>{0, 0, 0, 0}));
    glCallList(list);
    EXPECT_EQ(readPixel(5, 5), (std::vector<uint8_t>{255, 255, 255, 255}));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

} // namespace
