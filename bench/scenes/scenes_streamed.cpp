// Immediate-mode scenes, most of them one glBegin/glEnd (or glEvalMesh) of many vertices: what the per-call
// cost of glVertex and friends is, and whether memory stays bounded however long a primitive is
// (run_bench.py records each run's peak memory).
#include "lights.h"
#include "mesh.h"
#include "scene.h"

#include <GL/gl.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace bench {

namespace {

void useUnitSquareProjection() {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

// One glBegin(GL_POINTS) of `count` random points, each with its own colour (glColor3f + glVertex2f).
// The points are made as they are drawn, so that the program's own memory does not grow with them.
class BeginEndPoints : public Scene {
  public:
    explicit BeginEndPoints(long count) : count_(count) {}

    SceneFacts setUp(FrameSize) override {
        useUnitSquareProjection();
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        return {0, 0, "one glBegin(GL_POINTS): glColor3f + glVertex2f per point"};
    }

    void draw() override {
        glClear(GL_COLOR_BUFFER_BIT);
        Lcg random(3);
        glBegin(GL_POINTS);
        for (long index = 0; index < count_; ++index) {
            const float red = random.next(), green = random.next(), blue = random.next();
            glColor3f(red, green, blue);
            const float x = random.next() * 2.0f - 1.0f, y = random.next() * 2.0f - 1.0f;
            glVertex2f(x, y);
        }
        glEnd();
    }

  private:
    long count_;
};

// A plot: one glBegin(GL_LINE_STRIP) of `count` vertices across the frame, a noisy sine.
class BeginEndLineStrip : public Scene {
  public:
    explicit BeginEndLineStrip(long count) : count_(count) {}

    SceneFacts setUp(FrameSize) override {
        useUnitSquareProjection();
        Lcg random(5);
        positions_.resize(std::size_t(count_) * 2);
        for (long index = 0; index < count_; ++index) {
            const float x = float(index) / float(count_) * 2.0f - 1.0f;
            positions_[std::size_t(index) * 2] = x;
            positions_[std::size_t(index) * 2 + 1] =
                0.6f * std::sin(x * 40.0f) + 0.3f * (random.next() - 0.5f);
        }
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glColor3f(0.3f, 1.0f, 0.4f);
        return {0, 0, "one glBegin(GL_LINE_STRIP): glVertex2fv per vertex"};
    }

    void draw() override {
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_LINE_STRIP);
        for (long index = 0; index < count_; ++index)
            glVertex2fv(&positions_[std::size_t(index) * 2]);
        glEnd();
    }

  private:
    long count_;
    std::vector<float> positions_;
};

// glEvalMesh1(GL_LINE) over `segments` segments of a cubic Bezier curve with a colour map.
class EvalMeshCurve : public Scene {
  public:
    explicit EvalMeshCurve(long segments) : segments_(segments) {}

    SceneFacts setUp(FrameSize) override {
        useUnitSquareProjection();
        const GLfloat curve[] = {-0.9f, -0.8f, 0, 0.2f, 1.9f, 0, 0.5f, -2.0f, 0, 0.9f, 0.7f, 0};
        const GLfloat colours[] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 0, 1};
        glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, curve);
        glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 4, colours);
        glEnable(GL_MAP1_VERTEX_3);
        glEnable(GL_MAP1_COLOR_4);
        glMapGrid1f(GLint(segments_), 0.0f, 1.0f);
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        return {0, 0, "glEvalMesh1(GL_LINE), a cubic curve with a colour map"};
    }

    void draw() override {
        glClear(GL_COLOR_BUFFER_BIT);
        glEvalMesh1(GL_LINE, 0, GLint(segments_));
    }

  private:
    long segments_;
};

// The lit_spheres grid (three lights, 16x16 spheres) through glBegin(GL_TRIANGLES) with glNormal3fv +
// glVertex3fv per vertex, no vertex shared.
class BeginEndSpheres : public Scene {
  public:
    explicit BeginEndSpheres(long triangles) : triangles_(triangles) {}

    SceneFacts setUp(FrameSize) override {
        constexpr int kGridSide = 16;
        sphere_ = makeSphere(0.45f, stacksForTriangles(triangles_ / (kGridSide * kGridSide)));
        usePerspective();
        useThreeLights();
        glShadeModel(GL_SMOOTH);
        glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
        return {sphere_.triangles() * kGridSide * kGridSide, 3,
                "glBegin(GL_TRIANGLES), glNormal3fv + glVertex3fv"};
    }

    void draw() override {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        for (int row = 0; row < 16; ++row)
            for (int column = 0; column < 16; ++column) {
                const float x = float(column) - 7.5f, y = float(row) - 7.5f;
                glPushMatrix();
                glTranslatef(x, y * 0.87f, -17.0f - 0.5f * y);
                useShinyMaterial(0.35f + 0.04f * float(column), 0.3f + 0.04f * float(row), 0.6f);
                drawSphere();
                glPopMatrix();
            }
    }

  private:
    void drawSphere() const {
        glBegin(GL_TRIANGLES);
        for (const std::uint32_t index : sphere_.indices) {
            glNormal3fv(&sphere_.normals[std::size_t(index) * 3]);
            glVertex3fv(&sphere_.positions[std::size_t(index) * 3]);
        }
        glEnd();
    }

    long triangles_;
    IndexedMesh sphere_;
};

} // namespace

Scene* makeBeginEndPoints(long count) {
    return new BeginEndPoints(count);
}
Scene* makeBeginEndLineStrip(long count) {
    return new BeginEndLineStrip(count);
}
Scene* makeEvalMeshCurve(long segments) {
    return new EvalMeshCurve(segments);
}
Scene* makeBeginEndSpheres(long triangles) {
    return new BeginEndSpheres(triangles);
}

} // namespace bench
