#include "lit_geometry.h"

#include <cmath>
#include <numbers>

namespace conformance {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A point on the unit sphere: stack 0 is the south pole, slice angles run around y.
void sphereDirection(int slice, int slices, int stack, int stacks, float out[3]) {
    const float polar = kPi * float(stack) / float(stacks) - kPi / 2;
    const float azimuth = 2 * kPi * float(slice) / float(slices);
    out[0] = std::cos(polar) * std::sin(azimuth);
    out[1] = std::sin(polar);
    out[2] = std::cos(polar) * std::cos(azimuth);
}

void sphereVertex(float radius, const float direction[3]) {
    glNormal3fv(direction);
    glVertex3f(radius * direction[0], radius * direction[1], radius * direction[2]);
}

} // namespace

void useLitPerspective(const Canvas& canvas) {
    glViewport(0, 0, canvas.width, canvas.height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.6, 0.6, 2, 40);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
}

void drawSphere(float radius, int slices, int stacks) {
    for (int stack = 0; stack < stacks; ++stack) {
        glBegin(GL_QUAD_STRIP);
        for (int slice = 0; slice <= slices; ++slice) {
            float upper[3], lower[3];
            sphereDirection(slice, slices, stack + 1, stacks, upper);
            sphereDirection(slice, slices, stack, stacks, lower);
            sphereVertex(radius, upper);
            sphereVertex(radius, lower);
        }
        glEnd();
    }
}

void drawPlane(float halfWidth, float halfHeight, int divisions) {
    glNormal3f(0, 0, 1);
    const float stepX = 2 * halfWidth / float(divisions), stepY = 2 * halfHeight / float(divisions);
    for (int row = 0; row < divisions; ++row) {
        const float bottom = -halfHeight + stepY * float(row);
        glBegin(GL_TRIANGLE_STRIP);
        for (int column = 0; column <= divisions; ++column) {
            const float x = -halfWidth + stepX * float(column);
            glVertex3f(x, bottom + stepY, 0);
            glVertex3f(x, bottom, 0);
        }
        glEnd();
    }
}

void drawTorus(float ringRadius, float tubeRadius, int rings, int sides) {
    for (int ring = 0; ring < rings; ++ring) {
        glBegin(GL_QUAD_STRIP);
        for (int side = 0; side <= sides; ++side) {
            const float tube = 2 * kPi * float(side) / float(sides);
            for (int step = 1; step >= 0; --step) {
                const float around = 2 * kPi * float(ring + step) / float(rings);
                const float nx = std::cos(tube) * std::cos(around), ny = std::cos(tube) * std::sin(around);
                const float nz = std::sin(tube);
                glNormal3f(nx, ny, nz);
                glVertex3f(ringRadius * std::cos(around) + tubeRadius * nx,
                           ringRadius * std::sin(around) + tubeRadius * ny, tubeRadius * nz);
            }
        }
        glEnd();
    }
}

void drawOpenCylinder(float radius, float halfHeight, int slices, int stacks) {
    for (int stack = 0; stack < stacks; ++stack) {
        const float y0 = -halfHeight + 2 * halfHeight * float(stack) / float(stacks);
        const float y1 = -halfHeight + 2 * halfHeight * float(stack + 1) / float(stacks);
        glBegin(GL_QUAD_STRIP);
        for (int slice = 0; slice <= slices; ++slice) {
            const float azimuth = 2 * kPi * float(slice) / float(slices);
            const float nx = std::sin(azimuth), nz = std::cos(azimuth);
            glNormal3f(nx, 0, nz);
            glVertex3f(radius * nx, y1, radius * nz);
            glVertex3f(radius * nx, y0, radius * nz);
        }
        glEnd();
    }
}

ArraySphere makeArraySphere(float radius, int slices, int stacks) {
    ArraySphere sphere;
    for (int stack = 0; stack <= stacks; ++stack) {
        for (int slice = 0; slice <= slices; ++slice) {
            float direction[3];
            sphereDirection(slice, slices, stack, stacks, direction);
            for (int axis = 0; axis < 3; ++axis) {
                sphere.positions.push_back(radius * direction[axis]);
                sphere.normals.push_back(direction[axis]);
                sphere.colours.push_back(0.55f + 0.45f * direction[axis]);
            }
            sphere.colours.push_back(1.0f);
        }
    }
    const int row = slices + 1;
    for (int stack = 0; stack < stacks; ++stack) {
        for (int slice = 0; slice < slices; ++slice) {
            const auto lower = static_cast<unsigned short>(stack * row + slice);
            const auto upper = static_cast<unsigned short>(lower + row);
            sphere.indices.insert(sphere.indices.end(), {lower, static_cast<unsigned short>(lower + 1), upper,
                                                         upper, static_cast<unsigned short>(lower + 1),
                                                         static_cast<unsigned short>(upper + 1)});
        }
    }
    return sphere;
}

void setLight(GLenum light, GLenum name, float a, float b, float c, float d) {
    const GLfloat values[4] = {a, b, c, d};
    glLightfv(light, name, values);
}

void setMaterial(GLenum face, GLenum name, float a, float b, float c, float d) {
    const GLfloat values[4] = {a, b, c, d};
    glMaterialfv(face, name, values);
}

void blackLight(GLenum light) {
    setLight(light, GL_AMBIENT, 0, 0, 0, 1);
    setLight(light, GL_DIFFUSE, 0, 0, 0, 1);
    setLight(light, GL_SPECULAR, 0, 0, 0, 1);
}

} // namespace conformance
