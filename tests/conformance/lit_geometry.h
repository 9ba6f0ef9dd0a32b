// Tessellated shapes with per-vertex normals, and the set-up every lighting, material and fog scene
// shares. Plain GL 1.x calls only.
#pragma once

#include "scene.h"

#include <GL/gl.h>

#include <vector>

namespace conformance {

// A perspective camera at the origin looking down -z (4:3, like the canvas), depth test on.
void useLitPerspective(const Canvas& canvas);

// A sphere of quad strips (one per stack) around the origin with outward unit normals.
void drawSphere(float radius, int slices, int stacks);

// A plane in z = 0 from (-halfWidth, -halfHeight) to (halfWidth, halfHeight), facing +z, split into
// divisions x divisions cells drawn as triangle strips (lit colours are not affine, so no quads).
void drawPlane(float halfWidth, float halfHeight, int divisions);

// A torus around the z axis: the ring has radius ringRadius, the tube tubeRadius.
void drawTorus(float ringRadius, float tubeRadius, int rings, int sides);

// A cylinder around the y axis from y = -halfHeight to halfHeight, no caps, outward normals: its inside
// shows through the open ends, so two-sided lighting can be seen.
void drawOpenCylinder(float radius, float halfHeight, int slices, int stacks);

// A sphere as indexed triangles for the vertex-array scenes: positions, normals and a colour per vertex
// (a smooth function of position), drawn with glDrawElements.
struct ArraySphere {
    std::vector<float> positions; // xyz
    std::vector<float> normals;   // xyz
    std::vector<float> colours;   // rgba
    std::vector<unsigned short> indices;
};
ArraySphere makeArraySphere(float radius, int slices, int stacks);

// Light and material set-up with all four components spelled out.
void setLight(GLenum light, GLenum name, float a, float b, float c, float d);
void setMaterial(GLenum face, GLenum name, float a, float b, float c, float d);

// Resets a light's colours to black so that only what a scene sets shows.
void blackLight(GLenum light);

} // namespace conformance
