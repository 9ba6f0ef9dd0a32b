#include "reference/lit_sphere.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swgl::reference {

SphereScene defaultSphereScene() {
    SphereScene scene;
    LightingScene& lighting = scene.lighting;
    lighting.lights[0].eyePosition = {2.5f, 3, 0, 1};
    lighting.lights[0].diffuse = {1, 1, 1, 1};
    lighting.lights[0].specular = {1, 1, 1, 1};
    lighting.lightEnabled[0] = true;
    lighting.lights[1].eyePosition = {-1, -0.3f, 0.4f, 0};
    lighting.lights[1].diffuse = {0.1f, 0.15f, 0.35f, 1};
    lighting.lightEnabled[1] = true;
    lighting.material[0].diffuse = {0.7f, 0.3f, 0.2f, 1};
    lighting.material[0].specular = {1, 1, 1, 1};
    lighting.material[0].shininess = 40;
    lighting.material[1] = lighting.material[0];
    return scene;
}

namespace {

void setLight(GLenum id, const lighting::Light& light) {
    glLightfv(id, GL_AMBIENT, &light.ambient.x);
    glLightfv(id, GL_DIFFUSE, &light.diffuse.x);
    glLightfv(id, GL_SPECULAR, &light.specular.x);
    glLightfv(id, GL_POSITION, &light.eyePosition.x); // identity modelview: eye space as given
    glLightfv(id, GL_SPOT_DIRECTION, &light.eyeSpotDirection.x);
    glLightf(id, GL_SPOT_EXPONENT, light.spotExponent);
    glLightf(id, GL_SPOT_CUTOFF, light.spotCutoff);
    glLightf(id, GL_CONSTANT_ATTENUATION, light.constantAttenuation);
    glLightf(id, GL_LINEAR_ATTENUATION, light.linearAttenuation);
    glLightf(id, GL_QUADRATIC_ATTENUATION, light.quadraticAttenuation);
}

void setLighting(const LightingScene& lighting) {
    for (int i = 0; i < lighting::kMaxLights; ++i) {
        setLight(GL_LIGHT0 + i, lighting.lights[i]);
        (lighting.lightEnabled[i] ? glEnable : glDisable)(GL_LIGHT0 + i);
    }
    const lighting::Material& material = lighting.material[0];
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, &material.ambient.x);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, &material.diffuse.x);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, &material.specular.x);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, &material.emission.x);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, material.shininess);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, &lighting.model.ambient.x);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, lighting.model.localViewer);
    glEnable(GL_LIGHTING);
}

// The unit normal at latitude index `stack`, longitude index `slice`.
DVec3 sphereNormal(const SphereScene& scene, int stack, int slice) {
    const double theta = std::numbers::pi * stack / scene.stacks,
                 phi = 2 * std::numbers::pi * slice / scene.slices;
    return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

void emitVertex(const SphereScene& scene, int stack, int slice) {
    const DVec3 n = sphereNormal(scene, stack, slice);
    const DVec3 p = scene.centre + n * scene.radius;
    glNormal3d(n.x, n.y, n.z);
    glVertex3d(p.x, p.y, p.z);
}

void drawSphere(const SphereScene& scene) {
    glBegin(GL_TRIANGLES);
    for (int stack = 0; stack < scene.stacks; ++stack)
        for (int slice = 0; slice < scene.slices; ++slice) {
            // Two triangles per quad, counter-clockwise seen from outside.
            const int corners[6][2] = {{stack, slice}, {stack + 1, slice + 1}, {stack + 1, slice},
                                       {stack, slice}, {stack, slice + 1},     {stack + 1, slice + 1}};
            for (const auto& corner : corners)
                emitVertex(scene, corner[0], corner[1]);
        }
    glEnd();
}

} // namespace

std::vector<uint8_t> renderSphere(const SphereScene& scene, ShadeMode mode) {
    std::vector<uint8_t> pixels(size_t(scene.width) * scene.height * 4);
    std::vector<uint8_t> target(pixels.size());
    OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!context) return {};
    OSMesaMakeCurrent(context, target.data(), GL_UNSIGNED_BYTE, scene.width, scene.height);
    glViewport(0, 0, scene.width, scene.height);
    glMatrixMode(GL_PROJECTION);
    const double h = scene.frustumHalfSize;
    glFrustum(-h, h, -h, h, scene.zNear, scene.zFar);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    setLighting(scene.lighting);
    glShadeModel(mode == ShadeMode::Flat ? GL_FLAT : mode == ShadeMode::Gouraud ? GL_SMOOTH : GL_PHONG_WIN);
    drawSphere(scene);
    glReadPixels(0, 0, scene.width, scene.height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context);
    return pixels;
}

ReferenceImage referenceSphere(const SphereScene& scene) {
    ReferenceImage image;
    image.rgb.assign(size_t(scene.width) * scene.height * 3, 0.0);
    image.region.assign(size_t(scene.width) * scene.height, 0);
    const double h = scene.frustumHalfSize;
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x) {
            // The eye ray through the pixel centre, on the near plane of the frustum.
            const DVec3 ray{-h + 2 * h * (x + 0.5) / scene.width, -h + 2 * h * (y + 0.5) / scene.height,
                            -scene.zNear};
            const DVec3 direction = ray * (1.0 / length(ray));
            // |t d - c|^2 = r^2, the nearer root.
            const double b = dot(direction, scene.centre);
            const double discriminant = b * b - dot(scene.centre, scene.centre) + scene.radius * scene.radius;
            if (discriminant < 0) continue;
            const DVec3 eyePos = direction * (b - std::sqrt(discriminant));
            const DVec3 normal = (eyePos - scene.centre) * (1.0 / scene.radius);
            const size_t pixel = size_t(y) * scene.width + x;
            image.region[pixel] = -dot(normal, direction) >= 0.5 ? 2 : 1;
            const ReferenceColor lit =
                referenceLighting(scene.lighting, Face::Front, eyePos, normal, {1, 1, 1, 1});
            const double rgb[3] = {lit.primary.x + lit.secondary.x, lit.primary.y + lit.secondary.y,
                                   lit.primary.z + lit.secondary.z};
            for (int c = 0; c < 3; ++c)
                image.rgb[pixel * 3 + c] = std::clamp(rgb[c], 0.0, 1.0);
        }
    return image;
}

ImageError imageError(const std::vector<uint8_t>& rgba, const ReferenceImage& reference, bool interiorOnly) {
    ImageError error;
    double sum = 0;
    for (size_t pixel = 0; pixel < reference.region.size(); ++pixel) {
        const bool inRegion = interiorOnly ? reference.region[pixel] == 2 : reference.region[pixel] != 0;
        if (!inRegion || rgba[pixel * 4 + 3] == 0) continue; // not both on the sphere
        ++error.pixels;
        for (int c = 0; c < 3; ++c) {
            const double difference = std::fabs(rgba[pixel * 4 + c] - 255.0 * reference.rgb[pixel * 3 + c]);
            error.maxError = std::max(error.maxError, difference);
            sum += difference;
        }
    }
    error.meanError = error.pixels ? sum / (3.0 * error.pixels) : 0;
    return error;
}

} // namespace swgl::reference
