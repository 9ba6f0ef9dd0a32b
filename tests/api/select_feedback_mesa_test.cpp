// Selection and feedback (GL 1.5 sections 5.2-5.3) against Mesa in the same run: each scenario runs
// through our libOSMesa.so.8 and through Mesa 22's (llvmpipe), both loaded into this process with
// dlopen, and the feedback buffers, hit records, glRenderMode results and errors must be the same,
// value for value (floats bit for bit).
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace {

// The entry points the scenarios call, resolved in one library.
struct Gl {
    void* library = nullptr;
    template <class Fn> void bind(Fn*& fn, const char* name) {
        fn = reinterpret_cast<Fn*>(dlsym(library, name));
        if (!fn) missing += std::string(name) + " ";
    }
    std::string missing;
    decltype(&OSMesaCreateContextExt) createContext;
    decltype(&OSMesaMakeCurrent) makeCurrent;
    decltype(&OSMesaDestroyContext) destroyContext;
    decltype(&glFeedbackBuffer) FeedbackBuffer;
    decltype(&glSelectBuffer) SelectBuffer;
    decltype(&glRenderMode) RenderMode;
    decltype(&glInitNames) InitNames;
    decltype(&glPushName) PushName;
    decltype(&glPopName) PopName;
    decltype(&glLoadName) LoadName;
    decltype(&glPassThrough) PassThrough;
    decltype(&glBegin) Begin;
    decltype(&glEnd) End;
    decltype(&glVertex3f) Vertex3f;
    decltype(&glVertex4f) Vertex4f;
    decltype(&glColor4f) Color4f;
    decltype(&glTexCoord4f) TexCoord4f;
    decltype(&glNormal3f) Normal3f;
    decltype(&glMatrixMode) MatrixMode;
    decltype(&glLoadIdentity) LoadIdentity;
    decltype(&glOrtho) Ortho;
    decltype(&glFrustum) Frustum;
    decltype(&glTranslatef) Translatef;
    decltype(&glScalef) Scalef;
    decltype(&glRotatef) Rotatef;
    decltype(&glDepthRange) DepthRange;
    decltype(&glPolygonMode) PolygonMode;
    decltype(&glCullFace) CullFace;
    decltype(&glEnable) Enable;
    decltype(&glDisable) Disable;
    decltype(&glLightModeli) LightModeli;
    decltype(&glRasterPos3f) RasterPos3f;
    decltype(&glWindowPos3f) WindowPos3f;
    decltype(&glBitmap) Bitmap;
    decltype(&glDrawPixels) DrawPixels;
    decltype(&glCopyPixels) CopyPixels;
    decltype(&glGetError) GetError;
    decltype(&glGetIntegerv) GetIntegerv;
    decltype(&glClearColor) ClearColor;
    decltype(&glClear) Clear;
    decltype(&glReadPixels) ReadPixels;
    decltype(&glGenLists) GenLists;
    decltype(&glNewList) NewList;
    decltype(&glEndList) EndList;
    decltype(&glCallList) CallList;
    decltype(&glGetPointerv) GetPointerv;
    decltype(&glMap2f) Map2f;
    decltype(&glMapGrid2f) MapGrid2f;
    decltype(&glEvalMesh2) EvalMesh2;
    decltype(&glVertexPointer) VertexPointer;
    decltype(&glEnableClientState) EnableClientState;
    decltype(&glDrawArrays) DrawArrays;
    decltype(&glDrawElements) DrawElements;
    decltype(&glRectf) Rectf;
    decltype(&glPolygonOffset) PolygonOffset;
    decltype(&glTexGeni) TexGeni;
    decltype(&glLineStipple) LineStipple;
    decltype(&glTexImage2D) TexImage2D;

    explicit Gl(const std::string& path) {
        library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
        if (!library) return;
        bind(createContext, "OSMesaCreateContextExt"), bind(makeCurrent, "OSMesaMakeCurrent");
        bind(destroyContext, "OSMesaDestroyContext"), bind(FeedbackBuffer, "glFeedbackBuffer");
        bind(SelectBuffer, "glSelectBuffer"), bind(RenderMode, "glRenderMode"),
            bind(InitNames, "glInitNames");
        bind(PushName, "glPushName"), bind(PopName, "glPopName"), bind(LoadName, "glLoadName");
        bind(PassThrough, "glPassThrough"), bind(Begin, "glBegin"), bind(End, "glEnd");
        bind(Vertex3f, "glVertex3f"), bind(Vertex4f, "glVertex4f"), bind(Color4f, "glColor4f");
        bind(TexCoord4f, "glTexCoord4f"), bind(Normal3f, "glNormal3f"), bind(MatrixMode, "glMatrixMode");
        bind(LoadIdentity, "glLoadIdentity"), bind(Ortho, "glOrtho"), bind(Frustum, "glFrustum");
        bind(Translatef, "glTranslatef"), bind(Scalef, "glScalef"), bind(Rotatef, "glRotatef");
        bind(DepthRange, "glDepthRange"), bind(PolygonMode, "glPolygonMode"), bind(CullFace, "glCullFace");
        bind(Enable, "glEnable"), bind(Disable, "glDisable"), bind(LightModeli, "glLightModeli");
        bind(RasterPos3f, "glRasterPos3f"), bind(WindowPos3f, "glWindowPos3f"), bind(Bitmap, "glBitmap");
        bind(DrawPixels, "glDrawPixels"), bind(CopyPixels, "glCopyPixels"), bind(GetError, "glGetError");
        bind(GetIntegerv, "glGetIntegerv"), bind(ClearColor, "glClearColor"), bind(Clear, "glClear");
        bind(ReadPixels, "glReadPixels"), bind(GenLists, "glGenLists"), bind(NewList, "glNewList");
        bind(EndList, "glEndList"), bind(CallList, "glCallList"), bind(GetPointerv, "glGetPointerv");
        bind(Map2f, "glMap2f"), bind(MapGrid2f, "glMapGrid2f"), bind(EvalMesh2, "glEvalMesh2");
        bind(VertexPointer, "glVertexPointer"), bind(EnableClientState, "glEnableClientState");
        bind(DrawArrays, "glDrawArrays"), bind(DrawElements, "glDrawElements"), bind(Rectf, "glRectf");
        bind(PolygonOffset, "glPolygonOffset"), bind(TexGeni, "glTexGeni"),
            bind(LineStipple, "glLineStipple");
        bind(TexImage2D, "glTexImage2D");
    }
};

// What a scenario leaves behind: the values it logged (buffer contents, results, errors), as floats.
using Log = std::vector<float>;
using Scenario = std::function<void(const Gl&, Log&)>;

constexpr int kWidth = 100, kHeight = 80;

Log run(const Gl& gl, const Scenario& scenario, int depthBits) {
    std::vector<unsigned char> pixels(kWidth * kHeight * 4);
    OSMesaContext context = gl.createContext(OSMESA_RGBA, depthBits, 8, 0, nullptr);
    gl.makeCurrent(context, pixels.data(), GL_UNSIGNED_BYTE, kWidth, kHeight);
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadIdentity();
    gl.Ortho(0, kWidth, 0, kHeight, -1, 1);
    gl.MatrixMode(GL_MODELVIEW);
    Log log;
    scenario(gl, log);
    log.push_back(float(gl.GetError()));
    gl.makeCurrent(nullptr, nullptr, 0, 0, 0);
    gl.destroyContext(context);
    return log;
}

// Feedback of `draw` into a buffer of `size` values of `type`: glRenderMode's result, then the buffer.
void logFeedback(const Gl& gl, Log& log, GLenum type, const std::function<void()>& draw, int size = 2048) {
    std::vector<GLfloat> buffer(size, -7.0f);
    gl.FeedbackBuffer(size, type, buffer.data());
    gl.RenderMode(GL_FEEDBACK);
    draw();
    const GLint count = gl.RenderMode(GL_RENDER);
    log.push_back(float(count));
    log.insert(log.end(), buffer.begin(), buffer.begin() + (count < 0 ? size : count));
    log.push_back(float(gl.GetError()));
}

// Selection of `draw` into a buffer of `size` words: glRenderMode's result, then the words.
void logSelection(const Gl& gl, Log& log, const std::function<void()>& draw, int size = 256) {
    std::vector<GLuint> buffer(size, 0xDEADu);
    gl.SelectBuffer(size, buffer.data());
    gl.RenderMode(GL_SELECT);
    gl.InitNames();
    draw();
    const GLint hits = gl.RenderMode(GL_RENDER);
    log.push_back(float(hits));
    for (GLuint word : buffer)
        log.push_back(float(word >> 16)), log.push_back(float(word & 0xFFFFu)); // exact as floats
    log.push_back(float(gl.GetError()));
}

void triangle(const Gl& gl, float z0, float z1, float z2) {
    gl.Begin(GL_TRIANGLES);
    gl.Color4f(1, 0.5f, 0.25f, 1);
    gl.TexCoord4f(1, 2, 3, 2);
    gl.Vertex3f(10, 10, z0);
    gl.Color4f(0, 1, 0, 0.5f);
    gl.TexCoord4f(0.5f, 0.25f, 0, 1);
    gl.Vertex3f(50, 10, z1);
    gl.Color4f(2, -1, 0, 1); // clamped
    gl.Vertex3f(30, 40, z2);
    gl.End();
}

// Every primitive type once, partly outside the window on the left, so some are clipped.
void everyPrimitive(const Gl& gl) {
    const GLenum modes[] = {GL_POINTS,         GL_LINES,        GL_LINE_STRIP, GL_LINE_LOOP,  GL_TRIANGLES,
                            GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,      GL_QUAD_STRIP, GL_POLYGON};
    const float xs[] = {-12, 20, 8, 30, 15, 40, 5, 60}, ys[] = {10, 12, 30, 35, 50, 22, 60, 70};
    for (GLenum mode : modes) {
        gl.Begin(mode);
        for (int i = 0; i < 8; ++i) {
            gl.Color4f(0.1f * i, 1 - 0.1f * i, 0.5f, 1);
            gl.Vertex3f(xs[i] + float(mode), ys[i], 0.1f * float(i) - 0.35f);
        }
        gl.End();
    }
}

class AgainstMesa : public testing::Test {
  protected:
    static void SetUpTestSuite() {
        ours = new Gl(std::string(SWGL_LIB_DIR) + "/libOSMesa.so.8");
        mesa = new Gl(SWGL_MESA_OSMESA);
    }
    void SetUp() override {
        ASSERT_NE(ours->library, nullptr) << dlerror();
        ASSERT_NE(mesa->library, nullptr) << dlerror();
        ASSERT_EQ(ours->missing + mesa->missing, "");
    }
    void expectSame(const Scenario& scenario, int depthBits = 24) {
        const Log expected = run(*mesa, scenario, depthBits), actual = run(*ours, scenario, depthBits);
        ASSERT_EQ(actual.size(), expected.size());
        for (size_t i = 0; i < expected.size(); ++i)
            EXPECT_EQ(std::memcmp(&actual[i], &expected[i], sizeof(float)), 0)
                << "value " << i << ": ours " << actual[i] << ", Mesa " << expected[i];
    }
    static Gl* ours;
    static Gl* mesa;
};
Gl* AgainstMesa::ours = nullptr;
Gl* AgainstMesa::mesa = nullptr;

TEST_F(AgainstMesa, FeedbackOfEveryTypeGivesMesasValues) {
    expectSame([](const Gl& gl, Log& log) {
        for (GLenum type : {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE})
            logFeedback(gl, log, type, [&] { triangle(gl, 0.5f, 0, -0.5f); });
    });
}

TEST_F(AgainstMesa, FeedbackOfEveryPrimitiveTypeClippedAndNot) {
    expectSame(
        [](const Gl& gl, Log& log) { logFeedback(gl, log, GL_3D_COLOR, [&] { everyPrimitive(gl); }); });
}

TEST_F(AgainstMesa, FeedbackOfOutlinesAndDotsFollowsPolygonMode) {
    expectSame([](const Gl& gl, Log& log) {
        gl.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        logFeedback(gl, log, GL_2D, [&] { everyPrimitive(gl); });
        gl.PolygonMode(GL_FRONT, GL_POINT);
        logFeedback(gl, log, GL_3D, [&] { everyPrimitive(gl); });
    });
}

TEST_F(AgainstMesa, FeedbackAfterCullingKeepsDegenerateTriangles) {
    expectSame([](const Gl& gl, Log& log) {
        const auto triangles = [&] {
            gl.Begin(GL_TRIANGLES);
            for (float v : {10.f, 10.f, 20.f, 20.f, 20.f, 10.f, 10.f, 10.f, 20.f, 10.f, 20.f, 20.f, 10.f,
                            10.f, 20.f, 20.f, 30.f, 30.f})
                gl.Vertex3f(v, v, 0); // only pairs matter: x = y makes some degenerate
            gl.End();
        };
        logFeedback(gl, log, GL_3D, triangles);
        gl.Enable(GL_CULL_FACE);
        logFeedback(gl, log, GL_3D, triangles);
        gl.CullFace(GL_FRONT);
        logFeedback(gl, log, GL_3D, [&] { everyPrimitive(gl); });
    });
}

TEST_F(AgainstMesa, FeedbackInPerspectiveClippedAtNearAndFar) {
    expectSame([](const Gl& gl, Log& log) {
        gl.MatrixMode(GL_PROJECTION);
        gl.LoadIdentity();
        gl.Frustum(-1, 1, -1, 1, 1, 10);
        gl.MatrixMode(GL_MODELVIEW);
        gl.DepthRange(0.2, 0.9);
        logFeedback(gl, log, GL_4D_COLOR_TEXTURE, [&] {
            gl.Begin(GL_TRIANGLES);
            gl.Color4f(1, 0, 0, 1), gl.TexCoord4f(0.5f, 0.25f, 0, 1), gl.Vertex3f(-1, -1, -2);
            gl.Color4f(0, 1, 0, 1), gl.TexCoord4f(1, 0.25f, 0, 2), gl.Vertex3f(1, -1, -3);
            gl.Color4f(0, 0, 1, 1), gl.TexCoord4f(0, 1, 0, 1), gl.Vertex3f(0, 1, -0.5f);
            gl.Color4f(1, 1, 0, 1), gl.Vertex3f(-1, -1, -2), gl.Vertex3f(1, 1, -14), gl.Vertex3f(0, 1, -3);
            gl.End();
            gl.Begin(GL_LINES);
            gl.Vertex4f(0, 0, -0.5f, 1), gl.Vertex4f(0.5f, 0.2f, -20, 1);
            gl.End();
        });
    });
}

TEST_F(AgainstMesa, FeedbackOfLitTwoSidedPolygonsGivesTheLitColours) {
    expectSame([](const Gl& gl, Log& log) {
        gl.Enable(GL_LIGHTING);
        gl.Enable(GL_LIGHT0);
        gl.LightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
        gl.Normal3f(0.3f, 0.4f, 0.866f);
        logFeedback(gl, log, GL_3D_COLOR, [&] {
            triangle(gl, 0, 0, 0);
            gl.Begin(GL_TRIANGLES); // back-facing: the back material's colour
            gl.Vertex3f(10, 10, 0), gl.Vertex3f(30, 40, 0), gl.Vertex3f(50, 10, 0);
            gl.End();
        });
    });
}

TEST_F(AgainstMesa, FeedbackTokensOfPixelRectanglesAndPassThrough) {
    expectSame([](const Gl& gl, Log& log) {
        logFeedback(gl, log, GL_3D_COLOR_TEXTURE, [&] {
            const GLubyte pixels[16] = {};
            gl.Color4f(0.2f, 0.4f, 0.6f, 0.8f);
            gl.TexCoord4f(1, 2, 3, 4);
            gl.RasterPos3f(5, 6, 0.25f);
            gl.Bitmap(0, 0, 0, 0, 1.5f, 1, nullptr);
            gl.Bitmap(0, 0, 0, 0, 0, 0, nullptr); // moved by the first
            gl.DrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
            gl.CopyPixels(0, 0, 2, 2, GL_COLOR);
            gl.PassThrough(7.5f);
            gl.RasterPos3f(500, 8, 0); // invalid: no tokens
            gl.Bitmap(0, 0, 0, 0, 1, 1, nullptr);
            gl.DrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
            gl.WindowPos3f(7, 9, 0.5f);
            gl.CopyPixels(0, 0, 2, 2, GL_COLOR);
        });
    });
}

TEST_F(AgainstMesa, FeedbackOverflowReturnsMinusOneAndFillsTheBuffer) {
    expectSame([](const Gl& gl, Log& log) {
        logFeedback(
            gl, log, GL_3D, [&] { triangle(gl, 0.5f, 0, -0.5f); }, 5);
        logFeedback(
            gl, log, GL_2D, [&] { gl.PassThrough(1); }, 2); // exactly full
    });
}

TEST_F(AgainstMesa, SelectionHitRecordsOfEveryPrimitiveType) {
    expectSame([](const Gl& gl, Log& log) {
        logSelection(gl, log, [&] {
            gl.PushName(1);
            everyPrimitive(gl);
            gl.LoadName(2);
            triangle(gl, 0.123f, 0.77f, -0.31f);
            gl.PushName(3);
            triangle(gl, 1, 1, -1); // depths 0 and 1: Mesa's record wraps 1.0 to 0
            gl.PopName();
            gl.LoadName(4);
            triangle(gl, 0, 0, 0); // the same name again writes another record
            gl.LoadName(4);
            triangle(gl, 0.5f, 0.5f, 0.5f);
        });
    });
}

TEST_F(AgainstMesa, SelectionHitsOfClippedCulledAndOutlinedPrimitives) {
    expectSame([](const Gl& gl, Log& log) {
        gl.Enable(GL_CULL_FACE);
        gl.PolygonMode(GL_BACK, GL_LINE);
        gl.DepthRange(0.25, 0.75);
        logSelection(gl, log, [&] {
            gl.PushName(7);
            gl.Begin(GL_LINES);
            gl.Vertex3f(-50, 5, 0.9f), gl.Vertex3f(50, 5, -0.9f);
            gl.End();
            gl.LoadName(8);
            gl.Begin(GL_TRIANGLES); // clockwise: culled
            gl.Vertex3f(10, 10, 0.5f), gl.Vertex3f(20, 20, 0.2f), gl.Vertex3f(20, 10, 0.3f);
            gl.End();
            gl.LoadName(9);
            gl.Begin(GL_TRIANGLES);
            gl.Vertex3f(-50, 5, 0.9f), gl.Vertex3f(50, 5, -0.9f), gl.Vertex3f(50, 150, -0.4f);
            gl.End();
            gl.LoadName(10);
            gl.Begin(GL_POINTS);
            gl.Vertex3f(200, 5, 0), gl.Vertex3f(5, 5, 0.3f);
            gl.End();
        });
    });
}

TEST_F(AgainstMesa, SelectionHitsOfRasterPositionsNotOfPixelRectangles) {
    expectSame([](const Gl& gl, Log& log) {
        logSelection(gl, log, [&] {
            const GLubyte pixels[16] = {};
            gl.PushName(1);
            gl.RasterPos3f(5, 5, 0.1f);
            gl.LoadName(2);
            gl.RasterPos3f(500, 5, 0.5f); // invalid: no hit
            gl.LoadName(3);
            gl.DrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
            gl.CopyPixels(0, 0, 2, 2, GL_COLOR);
            gl.Bitmap(0, 0, 0, 0, 1, 1, nullptr);
            gl.LoadName(4);
            gl.WindowPos3f(5, 5, 0.25f);
        });
    });
}

TEST_F(AgainstMesa, NameStackRulesAndErrors) {
    expectSame([](const Gl& gl, Log& log) {
        GLint value = -1;
        logSelection(gl, log, [&] {
            gl.PopName(); // underflow
            log.push_back(float(gl.GetError()));
            gl.LoadName(3); // empty stack
            log.push_back(float(gl.GetError()));
            for (GLuint i = 0; i < 65; ++i)
                gl.PushName(i); // the 65th overflows
            log.push_back(float(gl.GetError()));
            gl.GetIntegerv(GL_NAME_STACK_DEPTH, &value);
            log.push_back(float(value));
            gl.RasterPos3f(5, 5, 0);
            gl.Begin(GL_POINTS);
            gl.InitNames(); // inside glBegin/glEnd
            gl.End();
            log.push_back(float(gl.GetError()));
        });
        gl.PushName(1); // outside GL_SELECT: ignored
        gl.GetIntegerv(GL_NAME_STACK_DEPTH, &value);
        log.push_back(float(value));
        log.push_back(float(gl.GetError()));
    });
}

TEST_F(AgainstMesa, SelectionOverflowAndModeChanges) {
    expectSame([](const Gl& gl, Log& log) {
        logSelection(
            gl, log,
            [&] {
                gl.PushName(1), gl.PushName(2), gl.PushName(3);
                gl.RasterPos3f(5, 5, 0);
                gl.LoadName(4);
            },
            5);
        GLfloat feedback[8];
        gl.FeedbackBuffer(8, GL_2D, feedback);
        GLuint words[8];
        gl.SelectBuffer(8, words);
        gl.RenderMode(GL_SELECT);
        gl.RasterPos3f(5, 5, 0);
        log.push_back(float(gl.RenderMode(GL_FEEDBACK))); // one hit, no names
        log.push_back(float(words[0])), log.push_back(float(words[1] >> 16));
        gl.PassThrough(2);
        log.push_back(float(gl.RenderMode(GL_SELECT)));
        log.push_back(float(gl.RenderMode(GL_RENDER)));
        log.push_back(float(gl.RenderMode(GL_RENDER)));
        log.push_back(float(gl.GetError()));
    });
}

TEST_F(AgainstMesa, BufferErrorsAndQueries) {
    expectSame([](const Gl& gl, Log& log) {
        GLfloat feedback[4];
        GLuint words[4];
        const auto logErrorAnd = [&](GLenum pname) {
            log.push_back(float(gl.GetError()));
            GLint value = -1;
            gl.GetIntegerv(pname, &value);
            log.push_back(float(value));
        };
        gl.FeedbackBuffer(-1, GL_3D, feedback), logErrorAnd(GL_FEEDBACK_BUFFER_SIZE);
        gl.FeedbackBuffer(4, GL_RGBA, feedback), logErrorAnd(GL_FEEDBACK_BUFFER_TYPE);
        gl.FeedbackBuffer(4, GL_3D, nullptr), logErrorAnd(GL_FEEDBACK_BUFFER_SIZE);
        gl.FeedbackBuffer(4, GL_3D_COLOR, feedback), logErrorAnd(GL_FEEDBACK_BUFFER_TYPE);
        gl.RenderMode(GL_FEEDBACK), logErrorAnd(GL_RENDER_MODE);
        gl.FeedbackBuffer(4, GL_3D, feedback), logErrorAnd(GL_FEEDBACK_BUFFER_TYPE); // in feedback mode
        gl.RenderMode(GL_RENDER);
        gl.SelectBuffer(-1, words), logErrorAnd(GL_SELECTION_BUFFER_SIZE);
        gl.SelectBuffer(4, words), logErrorAnd(GL_SELECTION_BUFFER_SIZE);
        gl.RenderMode(GL_SELECT), logErrorAnd(GL_RENDER_MODE);
        gl.SelectBuffer(2, words), logErrorAnd(GL_SELECTION_BUFFER_SIZE); // in selection mode
        gl.RenderMode(0x1234), logErrorAnd(GL_RENDER_MODE);
        gl.RenderMode(GL_RENDER);
        gl.SelectBuffer(0, nullptr);
        gl.RenderMode(GL_SELECT), logErrorAnd(GL_RENDER_MODE); // no room: an error, yet selecting
        gl.RenderMode(GL_RENDER), logErrorAnd(GL_MAX_NAME_STACK_DEPTH);
        void* pointer = nullptr;
        gl.SelectBuffer(4, words);
        gl.GetPointerv(GL_SELECTION_BUFFER_POINTER, &pointer);
        log.push_back(pointer == words);
        gl.GetPointerv(GL_FEEDBACK_BUFFER_POINTER, &pointer);
        log.push_back(pointer == feedback);
    });
}

// Display lists hold the name stack commands and glPassThrough; glRenderMode and the buffers run at
// once while a list is compiled (GL 1.5 section 5.4).
TEST_F(AgainstMesa, DisplayListsHoldNamesAndPassThroughNotTheMode) {
    expectSame([](const Gl& gl, Log& log) {
        GLuint words[16] = {};
        gl.SelectBuffer(16, words);
        const GLuint list = gl.GenLists(1);
        gl.NewList(list, GL_COMPILE);
        gl.InitNames();
        gl.PushName(7);
        gl.LoadName(8);
        gl.PassThrough(3);
        log.push_back(float(gl.RenderMode(GL_SELECT))); // runs now: GL_SELECT from here
        gl.EndList();
        GLint value = -1;
        gl.GetIntegerv(GL_RENDER_MODE, &value);
        log.push_back(float(value));
        gl.CallList(list);
        gl.RasterPos3f(5, 5, 0.5f);
        log.push_back(float(gl.RenderMode(GL_RENDER)));
        for (GLuint word : {words[0], words[1] >> 16, words[2] >> 16, words[3]})
            log.push_back(float(word));
        logFeedback(gl, log, GL_2D, [&] { gl.CallList(list); });
    });
}

// Nothing reaches the pixels in GL_SELECT or GL_FEEDBACK, glClear included.
TEST_F(AgainstMesa, SelectionAndFeedbackLeaveThePixels) {
    expectSame([](const Gl& gl, Log& log) {
        gl.ClearColor(0.25f, 0.5f, 0.75f, 1);
        gl.Clear(GL_COLOR_BUFFER_BIT);
        gl.ClearColor(1, 0, 0, 1);
        logSelection(gl, log, [&] {
            gl.Clear(GL_COLOR_BUFFER_BIT);
            triangle(gl, 0, 0, 0);
        });
        logFeedback(gl, log, GL_2D, [&] {
            gl.Clear(GL_COLOR_BUFFER_BIT);
            triangle(gl, 0, 0, 0);
            const GLubyte pixels[16] = {255, 255, 255, 255};
            gl.RasterPos3f(20, 20, 0);
            gl.DrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
        });
        GLubyte pixels[4 * 4] = {};
        for (int y : {0, 20, 30}) {
            gl.ReadPixels(20, y, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
            log.insert(log.end(), pixels, pixels + 16);
        }
    });
}

// Without a depth buffer, depth images are GL_INVALID_OPERATION in feedback too, and give no token.
TEST_F(AgainstMesa, PixelRectangleErrorsComeBeforeTheirTokens) {
    expectSame(
        [](const Gl& gl, Log& log) {
            logFeedback(gl, log, GL_2D, [&] {
                const GLfloat depths[4] = {};
                gl.RasterPos3f(5, 5, 0);
                gl.DrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
                log.push_back(float(gl.GetError()));
                gl.CopyPixels(0, 0, 2, 2, GL_DEPTH);
                log.push_back(float(gl.GetError()));
                gl.CopyPixels(0, 0, 2, 2, GL_COLOR);
            });
        },
        0);
}

// Evaluated meshes reach feedback as the primitives Mesa makes of them (GL_FILL: strips; GL_LINE and
// GL_POINT: lines and points of the grid).
TEST_F(AgainstMesa, FeedbackOfEvaluatedMeshes) {
    expectSame([](const Gl& gl, Log& log) {
        const GLfloat controlPoints[2][2][3] = {{{10, 10, 0.5f}, {60, 15, 0}},
                                                {{15, 50, 0}, {70, 60, -0.5f}}};
        gl.Map2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, &controlPoints[0][0][0]);
        gl.Enable(GL_MAP2_VERTEX_3);
        gl.MapGrid2f(3, 0, 1, 2, 0, 1);
        for (GLenum mode : {GL_FILL, GL_LINE, GL_POINT})
            logFeedback(gl, log, GL_3D, [&] { gl.EvalMesh2(mode, 0, 3, 0, 2); });
    });
}

// Vertex arrays and glRect take the same way as glBegin/glEnd.
TEST_F(AgainstMesa, FeedbackAndSelectionOfArraysAndRectangles) {
    expectSame([](const Gl& gl, Log& log) {
        const GLfloat vertices[] = {-10, 5, 0.5f, 40, 8, 0, 20, 60, -0.5f, 70, 30, 0.25f, 90, 70, 0.75f};
        const GLubyte indices[] = {0, 1, 2, 1, 3, 4, 4, 2, 0};
        gl.VertexPointer(3, GL_FLOAT, 0, vertices);
        gl.EnableClientState(GL_VERTEX_ARRAY);
        const auto draw = [&] {
            gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 5);
            gl.DrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_BYTE, indices);
            gl.DrawArrays(GL_LINE_LOOP, 1, 4);
            gl.Rectf(5, 5, 30.5f, 20.25f);
        };
        logFeedback(gl, log, GL_3D, draw);
        logSelection(gl, log, [&] {
            gl.PushName(5);
            draw();
        });
    });
}

// State that changes what the primitives carry: polygon offset on outlines and dots, generated and
// matrix-transformed texture coordinates with texturing off, line stipple (no reset tokens on lines).
TEST_F(AgainstMesa, FeedbackWithOffsetTexGenAndStipple) {
    expectSame([](const Gl& gl, Log& log) {
        gl.PolygonOffset(2, 8);
        gl.Enable(GL_POLYGON_OFFSET_LINE);
        gl.Enable(GL_POLYGON_OFFSET_POINT);
        gl.Enable(GL_POLYGON_OFFSET_FILL);
        logFeedback(gl, log, GL_3D, [&] { everyPrimitive(gl); });
        gl.PolygonMode(GL_FRONT, GL_LINE);
        gl.PolygonMode(GL_BACK, GL_POINT);
        logFeedback(gl, log, GL_3D, [&] { everyPrimitive(gl); });
        logSelection(gl, log, [&] { everyPrimitive(gl); });
        gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        gl.TexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        gl.Enable(GL_TEXTURE_GEN_S);
        gl.Enable(GL_TEXTURE_GEN_T);
        gl.MatrixMode(GL_TEXTURE);
        gl.Rotatef(30, 0, 0, 1);
        gl.MatrixMode(GL_MODELVIEW);
        gl.Translatef(3, 2, 0);
        logFeedback(gl, log, GL_3D_COLOR_TEXTURE, [&] { triangle(gl, 0.5f, 0, -0.5f); });
        gl.Enable(GL_LINE_STIPPLE);
        gl.LineStipple(3, 0x0F0F);
        logFeedback(gl, log, GL_2D, [&] { everyPrimitive(gl); });
    });
}

// With a complete texture enabled, feedback returns the coordinates texturing uses: generated, then
// through the texture matrix; the colour is the fragment colour before texturing.
TEST_F(AgainstMesa, FeedbackOfTexturedPrimitivesGivesTheTransformedCoordinates) {
    expectSame([](const Gl& gl, Log& log) {
        const GLubyte texel[4] = {255, 128, 0, 255};
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
        gl.Enable(GL_TEXTURE_2D);
        gl.MatrixMode(GL_TEXTURE);
        gl.Rotatef(30, 0, 0, 1);
        gl.Scalef(2, 0.5f, 1);
        gl.MatrixMode(GL_MODELVIEW);
        logFeedback(gl, log, GL_4D_COLOR_TEXTURE, [&] { triangle(gl, 0.5f, 0, -0.5f); });
        gl.TexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
        gl.TexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        gl.Enable(GL_TEXTURE_GEN_S);
        gl.Enable(GL_TEXTURE_GEN_T);
        logFeedback(gl, log, GL_3D_COLOR_TEXTURE, [&] { everyPrimitive(gl); });
    });
}

} // namespace
