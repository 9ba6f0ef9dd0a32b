#include "scene_gears.h"

#include "scene_common.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace demos {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kToothDepth = 0.6f;
constexpr float kMeshClearance = 0.1f; // the straight-sided teeth would touch at the exact pitch distance

struct GearShape {
    int teeth;
    float pitchRadius; // teeth / pitchRadius is the same for every gear, so their teeth are the same size
    float boreRadius;
    float width;
    float colour[4];
};

// The driving gear and two driven ones, red, green and blue.
constexpr GearShape kShapes[3] = {
    {24, 3.6f, 1.0f, 1.0f, {0.8f, 0.1f, 0.0f, 1.0f}},
    {12, 1.8f, 0.5f, 2.0f, {0.0f, 0.8f, 0.2f, 1.0f}},
    {16, 2.4f, 0.9f, 0.6f, {0.2f, 0.2f, 1.0f, 1.0f}},
};

// Where each driven gear sits, as the direction from the driving gear's centre.
constexpr float kDrivenDirectionDegrees[3] = {0, 0, 110};
constexpr float kDriverCentre[2] = {-2.0f, -1.2f};

struct Point2 {
    float x, y;
};

Point2 polar(float radius, float angle) {
    return {radius * std::cos(angle), radius * std::sin(angle)};
}

// The outline around one gear: each tooth is a trapezoid (root, tip, tip, root) taking half of its pitch
// step; the other half is the gap. Angles go counter-clockwise; the first tooth starts at angle 0.
struct OutlinePoint {
    Point2 position;
    float angle;
};

std::vector<OutlinePoint> outline(const GearShape& shape) {
    const float quarterStep = 2 * kPi / shape.teeth / 4;
    const float rootRadius = shape.pitchRadius - kToothDepth / 2,
                tipRadius = shape.pitchRadius + kToothDepth / 2;
    std::vector<OutlinePoint> points;
    for (int tooth = 0; tooth <= shape.teeth; ++tooth) { // one extra root point closes the loop
        const float start = tooth * 4 * quarterStep;
        points.push_back({polar(rootRadius, start), start});
        if (tooth == shape.teeth) break;
        points.push_back({polar(tipRadius, start + quarterStep), start + quarterStep});
        points.push_back({polar(tipRadius, start + 2 * quarterStep), start + 2 * quarterStep});
        points.push_back({polar(rootRadius, start + 3 * quarterStep), start + 3 * quarterStep});
    }
    return points;
}

// One flat face (front when side is +1, back when -1): a ring of quads between the bore and the outline.
// Each quad spans two radial edges less than half a turn apart, so it is convex.
void emitFace(const GearShape& shape, const std::vector<OutlinePoint>& points, float side) {
    const float z = side * shape.width / 2;
    glNormal3f(0, 0, side);
    glBegin(GL_QUAD_STRIP);
    for (size_t i = 0; i < points.size(); ++i) {
        // Bore before outline makes the front counter-clockwise seen from +z; walking the outline
        // backwards does the same for the back face seen from -z.
        const OutlinePoint& point = side > 0 ? points[i] : points[points.size() - 1 - i];
        const Point2 bore = polar(shape.boreRadius, point.angle);
        glVertex3f(bore.x, bore.y, z);
        glVertex3f(point.position.x, point.position.y, z);
    }
    glEnd();
}

// The outer wall: one quad per outline edge, with that edge's outward normal (flat shading shows facets).
void emitOuterWall(const GearShape& shape, const std::vector<OutlinePoint>& points) {
    const float front = shape.width / 2, back = -shape.width / 2;
    glBegin(GL_QUADS);
    for (size_t i = 0; i + 1 < points.size(); ++i) {
        const Point2 a = points[i].position, b = points[i + 1].position;
        const float dx = b.x - a.x, dy = b.y - a.y, length = std::hypot(dx, dy);
        glNormal3f(dy / length, -dx / length, 0); // the edge turned a quarter clockwise points outward
        glVertex3f(a.x, a.y, back);
        glVertex3f(b.x, b.y, back);
        glVertex3f(b.x, b.y, front);
        glVertex3f(a.x, a.y, front);
    }
    glEnd();
}

// The bore: a cylinder whose normals point at the axle.
void emitBore(const GearShape& shape) {
    const int segments = shape.teeth * 2;
    const float front = shape.width / 2, back = -shape.width / 2;
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= segments; ++i) {
        const float angle = 2 * kPi * i / segments;
        const Point2 p = polar(shape.boreRadius, angle);
        glNormal3f(-std::cos(angle), -std::sin(angle), 0);
        glVertex3f(p.x, p.y, back); // back first: counter-clockwise seen from the axle
        glVertex3f(p.x, p.y, front);
    }
    glEnd();
}

GLuint compileGear(const GearShape& shape) {
    const std::vector<OutlinePoint> points = outline(shape);
    const GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, shape.colour);
    emitFace(shape, points, +1);
    emitFace(shape, points, -1);
    emitOuterWall(shape, points);
    emitBore(shape);
    glEndList();
    return list;
}

// ------------------------------------------------------------------ meshing

// Fraction of a tooth step from the centre of the nearest tooth to the direction `direction`, for a gear
// turned by `rotation` (radians). 0: a tooth points there; 0.5: a gap does.
float toothPhase(const GearShape& shape, float rotation, float direction) {
    const float toothCentre = 1.5f / 4; // tooth centre, as a fraction of a step past the step's start
    const float phase = (direction - rotation) * shape.teeth / (2 * kPi) - toothCentre;
    return phase - std::floor(phase);
}

struct GearPlacement {
    float x, y;
    float speed;        // turns per turn of the driving gear (negative: the other way)
    float phaseDegrees; // rotation at which it meshes with the driving gear at rest
};

// A driven gear touching the driving gear in direction directionDegrees, turned so that a gap of its
// faces each tooth of the driver at the contact point (the driver at rotation 0).
GearPlacement placeDriven(const GearShape& driver, const GearShape& driven, float directionDegrees) {
    const float direction = directionDegrees * kPi / 180;
    const float distance = driver.pitchRadius + driven.pitchRadius + kMeshClearance;
    const float driverPhase = toothPhase(driver, 0, direction);
    // The driven gear must show phase (0.5 - driverPhase) looking back at the driver; find its rotation.
    const float wanted = 0.5f - driverPhase, current = toothPhase(driven, 0, direction + kPi);
    const float rotation = (current - wanted) * 2 * kPi / driven.teeth;
    return {kDriverCentre[0] + distance * std::cos(direction),
            kDriverCentre[1] + distance * std::sin(direction), -float(driver.teeth) / driven.teeth,
            rotation * 180 / kPi};
}

GearPlacement placement(int index) {
    if (index == 0) return {kDriverCentre[0], kDriverCentre[1], 1, 0};
    return placeDriven(kShapes[0], kShapes[index], kDrivenDirectionDegrees[index]);
}

void setUpView(int width, int height, float tiltDegrees, float turnDegrees) {
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    setPerspective(22, double(width) / height, 5, 80);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.6f, -1.0f, -42);
    glRotatef(tiltDegrees, 1, 0, 0);
    glRotatef(turnDegrees, 0, 1, 0);
    const float lightDirection[4] = {5, 5, 10, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, lightDirection);
}

} // namespace

GearsScene::GearsScene() {
    for (int i = 0; i < 3; ++i)
        lists_[i] = compileGear(kShapes[i]);
}

GearsScene::~GearsScene() {
    for (GLuint list : lists_)
        glDeleteLists(list, 1);
}

void GearsScene::draw(float angleDegrees, int width, int height, float viewTiltDegrees,
                      float viewTurnDegrees) const {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE); // the gears are closed solids
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_FLAT);
    setUpView(width, height, viewTiltDegrees, viewTurnDegrees);
    for (int i = 0; i < 3; ++i) {
        const GearPlacement where = placement(i);
        glPushMatrix();
        glTranslatef(where.x, where.y, 0);
        glRotatef(where.phaseDegrees + where.speed * angleDegrees, 0, 0, 1);
        glCallList(lists_[i]);
        glPopMatrix();
    }
}

} // namespace demos
