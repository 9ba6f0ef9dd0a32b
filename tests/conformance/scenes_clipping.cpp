// Clipping against the six view-volume planes, at w near zero, and against user clip planes.
#include "scene_helpers.h"

#include <cmath>

namespace conformance {

namespace {

// A viewport smaller than the window makes clipping at the x and y planes visible: nothing may be
// drawn in the grey border.
void useInsetViewport() {
    glClearColor(0.25f, 0.25f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glViewport(30, 20, 100, 80);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

// One gradient triangle reaching far across plane `axis` (0 x, 1 y, 2 z) on side `sign`.
void drawTriangleAcross(int axis, float sign) {
    float far[3] = {0.1f, 0.05f, 0.0f}, a[3] = {-0.7f, -0.6f, 0.2f}, b[3] = {0.5f, 0.8f, -0.3f};
    far[axis] = 3.5f * sign;
    a[axis] = -0.6f * sign;
    b[axis] = -0.2f * sign;
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.1f, 0.1f);
    glVertex3fv(far);
    glColor3f(0.1f, 1, 0.2f);
    glVertex3fv(a);
    glColor3f(0.2f, 0.3f, 1);
    glVertex3fv(b);
    glEnd();
}

template <int Axis, int Sign> void clipAtPlane(const Canvas&) {
    useInsetViewport();
    drawTriangleAcross(Axis, float(Sign));
    // A second, thin triangle crossing the same plane at a shallow angle.
    glPushMatrix();
    glRotatef(30, 0, 0, 1);
    glScalef(0.8f, 0.3f, 0.8f);
    drawTriangleAcross(Axis, float(Sign));
    glPopMatrix();
}

void setPerspective() {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

// Vertices behind the eye have w < 0; only the part in front of the near plane may be drawn.
void clipNearPerspective(const Canvas& canvas) {
    clearAll(0, 0, 0);
    glViewport(0, 0, canvas.width, canvas.height);
    setPerspective();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3f(-0.5f, -0.6f, 3.0f); // behind the eye
    glColor3f(0, 1, 0);
    glVertex3f(2.0f, -0.5f, -6.0f);
    glColor3f(0, 0, 1);
    glVertex3f(-1.5f, 1.5f, -4.0f);
    glColor3f(1, 1, 0);
    glVertex3f(0.2f, 0.1f, -0.5f); // between eye and near plane
    glColor3f(0, 1, 1);
    glVertex3f(3.0f, 1.0f, -8.0f);
    glColor3f(1, 0, 1);
    glVertex3f(1.0f, -2.0f, -3.0f);
    glEnd();
}

// Clip coordinates given directly, with w tiny, negative and zero: the divide must never see w = 0
// for a visible vertex.
void clipWNearZero(const Canvas& canvas) {
    clearAll(0, 0, 0);
    glViewport(0, 0, canvas.width, canvas.height);
    const float tiny = 1e-5f;
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex4f(0.5f * tiny, 0.2f * tiny, 0, tiny);
    glColor3f(0, 1, 0);
    glVertex4f(-0.8f, -0.7f, 0, 1);
    glColor3f(0, 0, 1);
    glVertex4f(0.3f, -0.9f, 0, 1);

    glColor3f(1, 1, 0);
    glVertex4f(0.1f, 0.5f, 0, -tiny);
    glColor3f(0, 1, 1);
    glVertex4f(-0.9f, 0.8f, 0, 1);
    glColor3f(1, 0, 1);
    glVertex4f(-0.2f, 0.1f, 0, 1);

    glColor3f(1, 1, 1);
    glVertex4f(0.6f, 0.7f, 0, 0);
    glColor3f(0.5f, 0.2f, 1);
    glVertex4f(0.9f, -0.3f, 0, 1);
    glColor3f(1, 0.5f, 0.2f);
    glVertex4f(0.4f, 0.2f, 0, 1);
    glEnd();
}

// A fan tilted in perspective that crosses the near plane and all four sides at once.
void clipAllPlanes(const Canvas& canvas) {
    clearAll(0, 0, 0);
    glViewport(0, 0, canvas.width, canvas.height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 1, 6);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3);
    glRotatef(70, 1, 0.2f, 0);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex3f(0, 0, 0);
    for (int i = 0; i <= 12; ++i) {
        const float angle = 6.2831853f * i / 12;
        setPaletteColour(i);
        glVertex3f(std::cos(angle) * 5.5f, std::sin(angle) * 5.5f, 0);
    }
    glEnd();
}

void drawGradientSheet() {
    drawGradientRect(-1, -1, 1, 1);
}

void userClipPlaneSingle(const Canvas& canvas) {
    clearAll(0, 0, 0);
    glViewport(0, 0, canvas.width, canvas.height);
    const GLdouble plane[4] = {1.0, 0.6, 0.0, 0.15}; // keeps x + 0.6 y + 0.15 >= 0
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    drawGradientSheet();
    glDisable(GL_CLIP_PLANE0);
    glBegin(GL_LINES); // unclipped lines show where the plane is not
    glColor3f(1, 1, 1);
    glVertex2f(-0.9f, 0.9f);
    glVertex2f(-0.3f, -0.9f);
    glEnd();
}

void enableHexagonClipPlanes() {
    for (int i = 0; i < 6; ++i) {
        const double angle = 6.283185307 * i / 6 + 0.2;
        const GLdouble plane[4] = {-std::cos(angle), -std::sin(angle), 0.0, 0.7};
        glClipPlane(GL_CLIP_PLANE0 + i, plane);
        glEnable(GL_CLIP_PLANE0 + i);
    }
}

// Six planes cut a hexagon out of a sheet.
void userClipPlanesSix(const Canvas& canvas) {
    clearAll(0, 0, 0);
    glViewport(0, 0, canvas.width, canvas.height);
    enableHexagonClipPlanes();
    drawGradientSheet();
}

// Lines and points are clipped by user planes as well: lines cut at the plane, points kept or dropped.
// Kept apart from the filled scenes because line rasterization differs more between implementations.
void userClipPlanesLinesPoints(const Canvas& canvas) {
    clearAll(0, 0, 0);
    glViewport(0, 0, canvas.width, canvas.height);
    enableHexagonClipPlanes();
    glBegin(GL_LINES);
    for (int i = 0; i < 8; ++i) {
        setPaletteColour(i);
        glVertex2f(-1, -0.95f + i * 0.27f);
        setPaletteColour(i + 3);
        glVertex2f(1, -0.8f + i * 0.2f);
    }
    glEnd();
    glPointSize(3);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1);
    for (int i = 0; i < 20; ++i)
        glVertex2f(-0.95f + i * 0.1f, 0.05f * (i % 5));
    glEnd();
}

// glClipPlane stores the plane in eye space, through the modelview matrix current at the call; later
// modelview changes move the geometry but not the plane.
void userClipPlaneEyeSpace(const Canvas& canvas) {
    clearAll(0, 0, 0);
    glViewport(0, 0, canvas.width, canvas.height);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(35, 0, 0, 1);
    glTranslatef(0.2f, 0, 0);
    const GLdouble plane[4] = {1, 0, 0, 0};
    glClipPlane(GL_CLIP_PLANE3, plane);
    glEnable(GL_CLIP_PLANE3);
    glLoadIdentity();
    glRotatef(-20, 0, 0, 1);
    glScalef(0.9f, 0.9f, 1);
    drawGradientSheet();
}

constexpr Scene kScenes[] = {
    {"clip_left", clipAtPlane<0, -1>},
    {"clip_right", clipAtPlane<0, 1>},
    {"clip_bottom", clipAtPlane<1, -1>},
    {"clip_top", clipAtPlane<1, 1>},
    {"clip_near", clipAtPlane<2, -1>},
    {"clip_far", clipAtPlane<2, 1>},
    {"clip_near_perspective", clipNearPerspective},
    {"clip_w_near_zero", clipWNearZero},
    {"clip_all_planes", clipAllPlanes},
    {"user_clip_plane_single", userClipPlaneSingle},
    {"user_clip_planes_six", userClipPlanesSix},
    {"user_clip_planes_lines_points", userClipPlanesLinesPoints},
    {"user_clip_plane_eye_space", userClipPlaneEyeSpace},
};

} // namespace

std::span<const Scene> clippingScenes() {
    return kScenes;
}

} // namespace conformance
