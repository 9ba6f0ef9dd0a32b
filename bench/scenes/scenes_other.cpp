// Scenes about per-call and per-primitive overhead: display-list gears, tiny triangles, one glBegin/glEnd
// per triangle, and one large glDrawElements.
#include "lights.h"
#include "mesh.h"
#include "scene.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bench {

namespace {

void usePixelProjection(FrameSize size) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, size.width, 0.0, size.height, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

// A gear in the z = +-width/2 slab: a ring from innerRadius to the tooth roots, `teeth` trapezoid teeth
// of height toothDepth, and the inner hole's wall. Faces have flat normals.
struct GearShape {
    float innerRadius, rootRadius, toothDepth, width;
    int teeth;
};

void gearFaces(const GearShape& gear, float side) {
    const float z = side * gear.width * 0.5f;
    const float step = 2.0f * std::numbers::pi_v<float> / float(gear.teeth);
    const float tip = gear.rootRadius + gear.toothDepth;
    glNormal3f(0.0f, 0.0f, side);
    glBegin(GL_TRIANGLE_STRIP);
    for (int tooth = 0; tooth <= gear.teeth; ++tooth) {
        const float angle = float(tooth) * step;
        glVertex3f(gear.innerRadius * std::cos(angle), gear.innerRadius * std::sin(angle), z);
        glVertex3f(gear.rootRadius * std::cos(angle), gear.rootRadius * std::sin(angle), z);
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    for (int tooth = 0; tooth < gear.teeth; ++tooth) {
        const float a = float(tooth) * step, quarter = step / 4.0f;
        // Root left, tip left, tip right, root right: two triangles.
        const float points[4][2] = {
            {gear.rootRadius * std::cos(a), gear.rootRadius * std::sin(a)},
            {tip * std::cos(a + quarter), tip * std::sin(a + quarter)},
            {tip * std::cos(a + 2 * quarter), tip * std::sin(a + 2 * quarter)},
            {gear.rootRadius * std::cos(a + 3 * quarter), gear.rootRadius * std::sin(a + 3 * quarter)}};
        for (int corner : {0, 1, 2, 0, 2, 3})
            glVertex3f(points[corner][0], points[corner][1], z);
    }
    glEnd();
}

// The outline of the teeth, walked as quads between the two faces, each with its outward normal.
void gearOutline(const GearShape& gear) {
    const float step = 2.0f * std::numbers::pi_v<float> / float(gear.teeth);
    const float tip = gear.rootRadius + gear.toothDepth, half = gear.width * 0.5f;
    glBegin(GL_TRIANGLES);
    for (int tooth = 0; tooth < gear.teeth; ++tooth) {
        const float a = float(tooth) * step, quarter = step / 4.0f;
        const float radii[5] = {gear.rootRadius, tip, tip, gear.rootRadius, gear.rootRadius};
        for (int edge = 0; edge < 4; ++edge) {
            const float a0 = a + float(edge) * quarter, a1 = a + float(edge + 1) * quarter;
            const float x0 = radii[edge] * std::cos(a0), y0 = radii[edge] * std::sin(a0);
            const float x1 = radii[edge + 1] * std::cos(a1), y1 = radii[edge + 1] * std::sin(a1);
            const float length = std::hypot(y1 - y0, x0 - x1);
            glNormal3f((y1 - y0) / length, (x0 - x1) / length, 0.0f);
            glVertex3f(x0, y0, -half);
            glVertex3f(x1, y1, -half);
            glVertex3f(x1, y1, half);
            glVertex3f(x0, y0, -half);
            glVertex3f(x1, y1, half);
            glVertex3f(x0, y0, half);
        }
    }
    glEnd();
}

void gearHole(const GearShape& gear) {
    const float step = 2.0f * std::numbers::pi_v<float> / float(gear.teeth);
    const float half = gear.width * 0.5f;
    glBegin(GL_TRIANGLE_STRIP);
    for (int tooth = 0; tooth <= gear.teeth; ++tooth) {
        const float c = std::cos(float(tooth) * step), s = std::sin(float(tooth) * step);
        glNormal3f(-c, -s, 0.0f);
        glVertex3f(gear.innerRadius * c, gear.innerRadius * s, half);
        glVertex3f(gear.innerRadius * c, gear.innerRadius * s, -half);
    }
    glEnd();
}

long gearTriangles(const GearShape& gear) {
    return long(gear.teeth) * (2 * 2 + 2 * 2 + 4 * 2 + 2);
}

class Gears : public Scene {
  public:
    SceneFacts setUp(FrameSize) override {
        usePerspective();
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        setLight(GL_LIGHT0, GL_POSITION, 5.0f, 5.0f, 10.0f, 0.0f);
        const GearShape shapes[3] = {
            {1.0f, 4.0f, 1.0f, 1.0f, 20}, {0.5f, 2.0f, 1.0f, 2.0f, 10}, {1.3f, 2.0f, 0.5f, 0.5f, 10}};
        const float colours[3][3] = {{0.8f, 0.1f, 0.0f}, {0.0f, 0.8f, 0.2f}, {0.2f, 0.2f, 1.0f}};
        long triangles = 0;
        for (int index = 0; index < 3; ++index) {
            lists_[index] = glGenLists(1);
            glNewList(lists_[index], GL_COMPILE);
            setMaterial(GL_AMBIENT_AND_DIFFUSE, colours[index][0], colours[index][1], colours[index][2],
                        1.0f);
            gearFaces(shapes[index], 1.0f);
            gearFaces(shapes[index], -1.0f);
            gearOutline(shapes[index]);
            gearHole(shapes[index]);
            glEndList();
            triangles += gearTriangles(shapes[index]);
        }
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        return {kCopies * triangles, 1, "display lists"};
    }

    void draw() override {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        // Several gear trios across the frame, so the lists are replayed many times per frame.
        for (int copy = 0; copy < kCopies; ++copy) {
            glPushMatrix();
            glTranslatef(float(copy % 4) * 9.0f - 13.5f, float(copy / 4) * 9.0f - 13.5f, -40.0f);
            glRotatef(20.0f + 7.0f * float(copy), 1.0f, 0.0f, 0.0f);
            glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
            placeGear(0, -3.0f, -2.0f, 15.0f);
            placeGear(1, 3.1f, -2.0f, -2.0f * 15.0f - 9.0f);
            placeGear(2, -3.1f, 4.2f, -2.0f * 15.0f - 25.0f);
            glPopMatrix();
        }
    }

  private:
    static constexpr int kCopies = 16;
    void placeGear(int index, float x, float y, float angle) {
        glPushMatrix();
        glTranslatef(x, y, 0.0f);
        glRotatef(angle, 0.0f, 0.0f, 1.0f);
        glCallList(lists_[index]);
        glPopMatrix();
    }
    GLuint lists_[3] = {};
};

// Triangles of 1 to 4 pixels' area scattered over the frame, one glDrawArrays.
class TinyTriangles : public Scene {
  public:
    explicit TinyTriangles(long count) : count_(count) {}

    SceneFacts setUp(FrameSize size) override {
        usePixelProjection(size);
        glEnable(GL_DEPTH_TEST);
        glShadeModel(GL_SMOOTH);
        Lcg random(7);
        for (long index = 0; index < count_; ++index) {
            const float x = random.next() * float(size.width), y = random.next() * float(size.height);
            const float z = random.next() * 1.8f - 0.9f;
            const float edge = 1.5f + 1.5f * random.next(); // area edge^2/2: 1.1 .. 4.5 pixels
            const float corners[3][2] = {{x, y}, {x + edge, y}, {x, y + edge}};
            for (const auto& corner : corners) {
                positions_.insert(positions_.end(), {corner[0], corner[1], z});
                colours_.insert(colours_.end(), {random.next(), random.next(), random.next(), 1.0f});
            }
        }
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, positions_.data());
        glColorPointer(4, GL_FLOAT, 0, colours_.data());
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        return {count_, 0, "unlit, glDrawArrays"};
    }

    void draw() override {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(3 * count_));
    }

  private:
    long count_;
    std::vector<float> positions_, colours_;
};

// One glBegin/glEnd pair per small triangle: what the immediate-mode entry points cost per call.
class ImmediateTriangles : public Scene {
  public:
    explicit ImmediateTriangles(long count) : count_(count) {}

    SceneFacts setUp(FrameSize size) override {
        usePixelProjection(size);
        glShadeModel(GL_SMOOTH);
        Lcg random(11);
        for (long index = 0; index < count_; ++index) {
            const float x = random.next() * float(size.width - 8), y = random.next() * float(size.height - 8);
            triangles_.insert(triangles_.end(), {x, y, x + 8.0f, y + 1.0f, x + 2.0f, y + 7.0f});
        }
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        return {count_, 0, "unlit, glColor3f + glVertex2f"};
    }

    void draw() override {
        glClear(GL_COLOR_BUFFER_BIT);
        for (long index = 0; index < count_; ++index) {
            const float* corner = &triangles_[std::size_t(index) * 6];
            glBegin(GL_TRIANGLES);
            glColor3f(1.0f, 0.2f, 0.2f);
            glVertex2f(corner[0], corner[1]);
            glColor3f(0.2f, 1.0f, 0.2f);
            glVertex2f(corner[2], corner[3]);
            glColor3f(0.2f, 0.2f, 1.0f);
            glVertex2f(corner[4], corner[5]);
            glEnd();
        }
    }

  private:
    long count_;
    std::vector<float> triangles_;
};

// One glDrawElements of a screen-filling height field with a colour and a normal per vertex, lit by one
// directional light (shared vertices: what a vertex cache or per-vertex reuse buys).
class ElementsField : public Scene {
  public:
    explicit ElementsField(long triangles) : triangles_(triangles) {}

    SceneFacts setUp(FrameSize) override {
        const int cells = std::max(1, int(std::lround(std::sqrt(double(triangles_) / 2.0))));
        mesh_ = makeHeightField(cells, cells);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glEnable(GL_DEPTH_TEST);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_COLOR_MATERIAL);
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        setLight(GL_LIGHT0, GL_POSITION, 0.2f, 0.3f, 1.0f, 0.0f);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, mesh_.positions.data());
        glNormalPointer(GL_FLOAT, 0, mesh_.normals.data());
        glColorPointer(4, GL_FLOAT, 0, mesh_.colours.data());
        return {mesh_.triangles(), 1, "one glDrawElements, GL_UNSIGNED_INT"};
    }

    void draw() override {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, GLsizei(mesh_.indices.size()), GL_UNSIGNED_INT, mesh_.indices.data());
    }

  private:
    long triangles_;
    IndexedMesh mesh_;
};

} // namespace

Scene* makeGears(long) {
    return new Gears();
}
Scene* makeTiny(long count) {
    return new TinyTriangles(count);
}
Scene* makeImmediate(long count) {
    return new ImmediateTriangles(count);
}
Scene* makeElements(long triangles) {
    return new ElementsField(triangles);
}

} // namespace bench
