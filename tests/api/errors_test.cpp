// GL errors through the exported API (GL 1.5 section 2.5): bad enums and values for the setters,
// calls between glBegin and glEnd, stack limits, the first error sticking, erring calls changing no
// state, no current context, per-thread contexts, and display list compilation errors.

#include "gl_context_fixture.h"
#include "guarded_memory.h"
#include "state_snapshot.h"

#include <GL/glext.h>

#include <functional>
#include <limits>
#include <thread>

namespace swgl::test {
namespace {

using ErrorsTest = GlContextTest;

struct FailingCall {
    const char* name;
    std::function<void()> call;
    GLenum error;
};

const GLdouble kPlane[4] = {1, 0, 0, 0};

const std::vector<FailingCall>& failingCalls() {
    static const std::vector<FailingCall> calls = {
        {"glEnable(bad)", [] { glEnable(0x1234); }, GL_INVALID_ENUM},
        {"glDisable(bad)", [] { glDisable(GL_TEXTURE_ENV); }, GL_INVALID_ENUM},
        {"glIsEnabled(bad)", [] { glIsEnabled(0x1234); }, GL_INVALID_ENUM},
        {"glEnableClientState(bad)", [] { glEnableClientState(GL_DEPTH_TEST); }, GL_INVALID_ENUM},
        {"glMatrixMode(bad)", [] { glMatrixMode(GL_COLOR); }, GL_INVALID_ENUM},
        {"glDepthFunc(bad)", [] { glDepthFunc(GL_ZERO); }, GL_INVALID_ENUM},
        {"glCullFace(bad)", [] { glCullFace(GL_LEFT); }, GL_INVALID_ENUM},
        {"glFrontFace(bad)", [] { glFrontFace(GL_FRONT); }, GL_INVALID_ENUM},
        {"glPolygonMode(bad face)", [] { glPolygonMode(GL_LEFT, GL_LINE); }, GL_INVALID_ENUM},
        {"glPolygonMode(bad mode)", [] { glPolygonMode(GL_FRONT, GL_LINES); }, GL_INVALID_ENUM},
        {"glShadeModel(bad)", [] { glShadeModel(GL_LINE); }, GL_INVALID_ENUM},
        {"glHint(bad target)", [] { glHint(GL_DEPTH_TEST, GL_NICEST); }, GL_INVALID_ENUM},
        {"glHint(bad mode)", [] { glHint(GL_FOG_HINT, GL_LINE); }, GL_INVALID_ENUM},
        {"glClipPlane(bad)", [] { glClipPlane(GL_CLIP_PLANE0 + 6, kPlane); }, GL_INVALID_ENUM},
        {"glBegin(bad)", [] { glBegin(GL_POLYGON + 1); }, GL_INVALID_ENUM},
        {"glNewList(bad mode)", [] { glNewList(1, GL_COMPILE + 7); }, GL_INVALID_ENUM},
        {"glCallLists(bad type)", [] { glCallLists(1, GL_DOUBLE, "a"); }, GL_INVALID_ENUM},
        {"glPixelStorei(bad)", [] { glPixelStorei(GL_PACK_ROW_LENGTH + 100, 1); }, GL_INVALID_ENUM},
        {"glGetIntegerv(bad)",
         [] {
             GLint v;
             glGetIntegerv(0x1234, &v);
         },
         GL_INVALID_ENUM},
        {"glGetString(bad)", [] { glGetString(0x1234); }, GL_INVALID_ENUM},
        {"glReadPixels(bad format)",
         [] {
             GLubyte p[4];
             glReadPixels(0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, p);
         },
         GL_INVALID_ENUM},
        {"glReadPixels(bad type)",
         [] {
             GLubyte p[4];
             glReadPixels(0, 0, 1, 1, GL_RGBA, 0x1234, p);
         },
         GL_INVALID_ENUM},
        {"glViewport(negative)", [] { glViewport(0, 0, -1, 4); }, GL_INVALID_VALUE},
        {"glScissor(negative)", [] { glScissor(0, 0, 4, -1); }, GL_INVALID_VALUE},
        {"glPointSize(0)", [] { glPointSize(0.0f); }, GL_INVALID_VALUE},
        {"glLineWidth(-1)", [] { glLineWidth(-1.0f); }, GL_INVALID_VALUE},
        {"glClear(bad bit)", [] { glClear(0x80000000u); }, GL_INVALID_VALUE},
        {"glFrustum(n <= 0)", [] { glFrustum(-1, 1, -1, 1, 0, 1); }, GL_INVALID_VALUE},
        {"glFrustum(l == r)", [] { glFrustum(1, 1, -1, 1, 1, 2); }, GL_INVALID_VALUE},
        {"glOrtho(n == f)", [] { glOrtho(-1, 1, -1, 1, 1, 1); }, GL_INVALID_VALUE},
        {"glNewList(0)", [] { glNewList(0, GL_COMPILE); }, GL_INVALID_VALUE},
        {"glGenLists(-1)", [] { glGenLists(-1); }, GL_INVALID_VALUE},
        {"glDeleteLists(-1)", [] { glDeleteLists(1, -1); }, GL_INVALID_VALUE},
        {"glCallLists(-1)", [] { glCallLists(-1, GL_UNSIGNED_BYTE, "a"); }, GL_INVALID_VALUE},
        {"glPixelStorei(alignment 3)", [] { glPixelStorei(GL_PACK_ALIGNMENT, 3); }, GL_INVALID_VALUE},
        {"glPixelStorei(alignment 0)", [] { glPixelStorei(GL_UNPACK_ALIGNMENT, 0); }, GL_INVALID_VALUE},
        {"glPixelStorei(negative)", [] { glPixelStorei(GL_PACK_SKIP_ROWS, -1); }, GL_INVALID_VALUE},
        {"glPixelStoref(alignment 2.6)", [] { glPixelStoref(GL_PACK_ALIGNMENT, 2.6f); }, GL_INVALID_VALUE},
        {"glReadPixels(negative)",
         [] {
             GLubyte p[4];
             glReadPixels(0, 0, -1, 1, 0x1234, GL_UNSIGNED_BYTE, p);
         },
         GL_INVALID_VALUE},
        {"glEnd without glBegin", [] { glEnd(); }, GL_INVALID_OPERATION},
        {"glEndList without glNewList", [] { glEndList(); }, GL_INVALID_OPERATION},
        {"glPopMatrix at depth 1", [] { glPopMatrix(); }, GL_STACK_UNDERFLOW},
        {"glReadPixels(color index)",
         [] {
             GLubyte p[4];
             glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, p);
         },
         GL_INVALID_OPERATION},
        {"glReadPixels(RGBA, 5_6_5)",
         [] {
             GLubyte p[4];
             glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, p);
         },
         GL_INVALID_OPERATION},
    };
    return calls;
}

TEST_F(ErrorsTest, EachBadCallRaisesItsError) {
    for (const FailingCall& failing : failingCalls()) {
        failing.call();
        EXPECT_EQ(glGetError(), failing.error) << failing.name;
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << failing.name;
    }
}

TEST_F(ErrorsTest, ACallThatErrsChangesNoState) {
    for (const FailingCall& failing : failingCalls()) {
        const std::vector<GetValues> before = snapshotState();
        failing.call();
        glGetError();
        const std::vector<GetValues> after = snapshotState();
        for (size_t i = 0; i < before.size(); ++i)
            EXPECT_EQ(before[i], after[i])
                << failing.name << " changed pname 0x" << std::hex << allGetPnames()[i];
    }
}

TEST_F(ErrorsTest, TheFirstErrorSticksUntilRead) {
    glDepthFunc(GL_ZERO);
    glViewport(0, 0, -1, -1);
    glPopMatrix();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(ErrorsTest, MostCallsAreIllegalBetweenBeginAndEnd) {
    const std::vector<std::pair<const char*, std::function<void()>>> calls = {
        {"glEnable", [] { glEnable(GL_DEPTH_TEST); }},
        {"glDepthFunc", [] { glDepthFunc(GL_ALWAYS); }},
        {"glMatrixMode", [] { glMatrixMode(GL_PROJECTION); }},
        {"glLoadIdentity", [] { glLoadIdentity(); }},
        {"glPushMatrix", [] { glPushMatrix(); }},
        {"glViewport", [] { glViewport(0, 0, 1, 1); }},
        {"glClear", [] { glClear(GL_COLOR_BUFFER_BIT); }},
        {"glClearColor", [] { glClearColor(1, 1, 1, 1); }},
        {"glPointSize", [] { glPointSize(4); }},
        {"glPixelStorei", [] { glPixelStorei(GL_PACK_ALIGNMENT, 1); }},
        {"glReadPixels",
         [] {
             GLubyte p[4];
             glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
         }},
        {"glGetFloatv",
         [] {
             GLfloat f[4];
             glGetFloatv(GL_VIEWPORT, f);
         }},
        {"glIsEnabled", [] { glIsEnabled(GL_DEPTH_TEST); }},
        {"glNewList", [] { glNewList(3, GL_COMPILE); }},
        {"glGenLists", [] { glGenLists(1); }},
        {"glBegin", [] { glBegin(GL_POINTS); }},
        {"glFlush", [] { glFlush(); }},
    };
    for (const auto& [name, call] : calls) {
        glBegin(GL_TRIANGLES);
        call();
        glEnd();
        EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION)) << name;
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << name;
        EXPECT_EQ(readDoubles(GL_MODELVIEW_STACK_DEPTH)[0], 1.0) << name;
        EXPECT_EQ(readDoubles(GL_MATRIX_MODE)[0], double(GL_MODELVIEW)) << name;
        EXPECT_EQ(readDoubles(GL_PACK_ALIGNMENT)[0], 4.0) << name;
        EXPECT_EQ(readDoubles(GL_POINT_SIZE)[0], 1.0) << name;
        EXPECT_EQ(readDoubles(GL_DEPTH_TEST)[0], 0.0) << name;
    }
}

// Found by tests/fuzz: glDrawPixels, glBitmap, glPolygonStipple and glTexImage2D / glTexSubImage2D
// unpacked the application's pixels at call time even between glBegin and glEnd, where GL refuses
// them and reads nothing. Here they get no readable byte at all.
TEST_F(ErrorsTest, PixelCallsRefusedBetweenBeginAndEndReadNoPixels) {
    const GuardedMemory nothing(0);
    glBegin(GL_POINTS);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, nothing.data());
    glBitmap(8, 8, 0, 0, 1, 1, nothing.data());
    glPolygonStipple(nothing.data());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nothing.data());
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, nothing.data());
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nothing.data());
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    // While a list is compiled the calls are recorded (and their pixels copied), as before.
    const GuardedMemory pixels(4 * 4 * 4);
    glNewList(1, GL_COMPILE);
    glBegin(GL_POINTS);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    glEnd();
    glEndList();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// Found by tests/fuzz (UBSan): enum parameters given as floats were converted to GLenum unchecked,
// undefined past its range; on x86 4294969344.0f (2^32 + GL_EXP) was taken as GL_EXP and
// 4294976512.0f (2^32 + GL_EYE_LINEAR) as GL_EYE_LINEAR.
TEST_F(ErrorsTest, FloatEnumParametersPastTheEnumRangeAreInvalid) {
    glFogf(GL_FOG_MODE, 4294969344.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glFogf(GL_FOG_MODE, -1.78e9f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glFogf(GL_FOG_COORDINATE_SOURCE, std::numeric_limits<float>::quiet_NaN());
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glTexGenf(GL_S, GL_TEXTURE_GEN_MODE, 4294976512.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glFogf(GL_FOG_MODE, float(GL_LINEAR));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(ErrorsTest, EachMatrixStackOverflowsAtItsDepthAndUnderflowsAtOne) {
    const std::pair<GLenum, GLenum> stacks[] = {{GL_MODELVIEW, GL_MAX_MODELVIEW_STACK_DEPTH},
                                                {GL_PROJECTION, GL_MAX_PROJECTION_STACK_DEPTH},
                                                {GL_TEXTURE, GL_MAX_TEXTURE_STACK_DEPTH}};
    const GLenum depthPnames[] = {GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH,
                                  GL_TEXTURE_STACK_DEPTH};
    for (int s = 0; s < 3; ++s) {
        glMatrixMode(stacks[s].first);
        GLint maxDepth = 0;
        glGetIntegerv(stacks[s].second, &maxDepth);
        ASSERT_GE(maxDepth, 2);
        glPopMatrix();
        EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
        for (int i = 1; i < maxDepth; ++i)
            glPushMatrix();
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        glTranslatef(1, 0, 0);
        const GetValues topBefore = readDoubles(stacks[s].first == GL_MODELVIEW    ? GL_MODELVIEW_MATRIX
                                                : stacks[s].first == GL_PROJECTION ? GL_PROJECTION_MATRIX
                                                                                   : GL_TEXTURE_MATRIX);
        glPushMatrix();
        EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
        EXPECT_EQ(readDoubles(depthPnames[s])[0], double(maxDepth));
        EXPECT_EQ(topBefore[12], 1.0);
        for (int i = 1; i < maxDepth; ++i)
            glPopMatrix();
        EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
        EXPECT_EQ(readDoubles(depthPnames[s])[0], 1.0);
    }
}

TEST_F(ErrorsTest, NoCurrentContextMeansCallsDoNothing) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    GLint value = 77;
    GLubyte pixels[4] = {9, 9, 9, 9};
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ZERO);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glRotatef(1, 0, 0, 1);
    glPushMatrix();
    glPopMatrix();
    glViewport(0, 0, 1, 1);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3f(0, 0, 0);
    glEnd();
    glNewList(1, GL_COMPILE);
    glEndList();
    glCallList(1);
    glGenLists(2);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glGetIntegerv(GL_VIEWPORT, &value);
    glFlush();
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
    EXPECT_EQ(glGetString(GL_VERSION), nullptr);
    EXPECT_EQ(value, 77);
    EXPECT_EQ(pixels[0], 9);
    // The context kept its own state.
    ASSERT_TRUE(OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kWidth, kHeight));
    EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
    EXPECT_EQ(readDoubles(GL_PACK_ALIGNMENT)[0], 4.0);
}

TEST_F(ErrorsTest, ContextsOnTwoThreadsKeepSeparateState) {
    releaseContext();
    auto worker = [](float pointSize, GLenum depthFunc, GLfloat* readSize, GLint* readFunc, GLenum* error) {
        std::vector<uint8_t> buffer(4 * 4 * 4);
        OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
        OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 4, 4);
        for (int i = 0; i < 200; ++i) {
            glPointSize(pointSize);
            glDepthFunc(depthFunc);
            glViewport(0, 0, -1, -1); // an error on this context only
            std::this_thread::yield();
        }
        glGetFloatv(GL_POINT_SIZE, readSize);
        glGetIntegerv(GL_DEPTH_FUNC, readFunc);
        *error = glGetError();
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(ctx);
    };
    GLfloat sizeA = 0, sizeB = 0;
    GLint funcA = 0, funcB = 0;
    GLenum errorA = 0, errorB = 0;
    std::thread a(worker, 3.0f, GLenum(GL_GREATER), &sizeA, &funcA, &errorA);
    std::thread b(worker, 5.0f, GLenum(GL_EQUAL), &sizeB, &funcB, &errorB);
    a.join();
    b.join();
    EXPECT_EQ(sizeA, 3.0f);
    EXPECT_EQ(sizeB, 5.0f);
    EXPECT_EQ(funcA, GL_GREATER);
    EXPECT_EQ(funcB, GL_EQUAL);
    EXPECT_EQ(errorA, GLenum(GL_INVALID_VALUE));
    EXPECT_EQ(errorB, GLenum(GL_INVALID_VALUE));
}

TEST_F(ErrorsTest, DisplayListCompilationErrors) {
    glNewList(1, GL_COMPILE);
    glNewList(2, GL_COMPILE);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    EXPECT_EQ(readDoubles(GL_LIST_INDEX)[0], 1.0);
    glEndList();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glEndList();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    // Errors of compiled commands are raised when the list runs, not while compiling.
    glNewList(3, GL_COMPILE);
    glDepthFunc(GL_ZERO);
    glEndList();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glCallList(3);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST_F(ErrorsTest, ListNestingStopsAtTheLimit) {
    GLint maxNesting = 0;
    glGetIntegerv(GL_MAX_LIST_NESTING, &maxNesting);
    glNewList(1, GL_COMPILE);
    glTranslatef(1, 0, 0);
    glCallList(1); // calls itself: must stop at the nesting limit
    glEndList();
    glCallList(1);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    const double translations = readDoubles(GL_MODELVIEW_MATRIX)[12];
    EXPECT_GE(translations, 1.0);
    EXPECT_LE(translations, double(maxNesting));
}

} // namespace
} // namespace swgl::test
