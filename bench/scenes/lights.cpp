#include "lights.h"

#include <cmath>

namespace bench {

void setLight(GLenum light, GLenum name, float a, float b, float c, float d) {
    const GLfloat values[4] = {a, b, c, d};
    glLightfv(light, name, values);
}

void setMaterial(GLenum name, float a, float b, float c, float d) {
    const GLfloat values[4] = {a, b, c, d};
    glMaterialfv(GL_FRONT_AND_BACK, name, values);
}

void useThreeLights() {
    glEnable(GL_LIGHTING);
    setLight(GL_LIGHT0, GL_POSITION, 0.3f, 0.5f, 1.0f, 0.0f);
    setLight(GL_LIGHT0, GL_DIFFUSE, 0.55f, 0.55f, 0.5f, 1.0f);
    setLight(GL_LIGHT0, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glEnable(GL_LIGHT0);

    setLight(GL_LIGHT1, GL_POSITION, -4.0f, 3.0f, -10.0f, 1.0f);
    setLight(GL_LIGHT1, GL_DIFFUSE, 0.9f, 0.5f, 0.2f, 1.0f);
    setLight(GL_LIGHT1, GL_SPECULAR, 0.8f, 0.6f, 0.4f, 1.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.05f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.01f);
    glEnable(GL_LIGHT1);

    setLight(GL_LIGHT2, GL_POSITION, 4.0f, -3.0f, -4.0f, 1.0f);
    setLight(GL_LIGHT2, GL_DIFFUSE, 0.2f, 0.4f, 1.0f, 1.0f);
    setLight(GL_LIGHT2, GL_SPECULAR, 0.5f, 0.6f, 1.0f, 1.0f);
    setLight(GL_LIGHT2, GL_SPOT_DIRECTION, -0.25f, 0.2f, -1.0f, 0.0f);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 25.0f);
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 10.0f);
    glEnable(GL_LIGHT2);
}

void useColouredLights(int count) {
    glEnable(GL_LIGHTING);
    // Hues spread around the colour wheel, positions on a ring in front of the grid.
    for (int index = 0; index < 8; ++index) {
        const GLenum light = GLenum(GL_LIGHT0 + index);
        if (index >= count) {
            glDisable(light);
            continue;
        }
        const float angle = 6.2831853f * float(index) / 8.0f;
        const float red = 0.5f + 0.5f * std::cos(angle);
        const float green = 0.5f + 0.5f * std::cos(angle - 2.0944f);
        const float blue = 0.5f + 0.5f * std::cos(angle + 2.0944f);
        setLight(light, GL_POSITION, 7.0f * std::cos(angle), 7.0f * std::sin(angle), -9.0f, 1.0f);
        setLight(light, GL_DIFFUSE, 0.4f * red, 0.4f * green, 0.4f * blue, 1.0f);
        setLight(light, GL_SPECULAR, 0.3f * red, 0.3f * green, 0.3f * blue, 1.0f);
        glLightf(light, GL_LINEAR_ATTENUATION, 0.02f);
        glEnable(light);
    }
}

void useShinyMaterial(float red, float green, float blue) {
    setMaterial(GL_AMBIENT, 0.2f * red, 0.2f * green, 0.2f * blue, 1.0f);
    setMaterial(GL_DIFFUSE, red, green, blue, 1.0f);
    setMaterial(GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 32.0f);
}

void usePerspective() {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
}

} // namespace bench
