#include "mesh.h"

#include <cmath>
#include <cstdlib>
#include <numbers>

namespace bench {

namespace {

void pushVertex(IndexedMesh& mesh, float radius, float theta, float phi) {
    const float x = std::sin(theta) * std::cos(phi);
    const float y = std::cos(theta);
    const float z = std::sin(theta) * std::sin(phi);
    mesh.normals.insert(mesh.normals.end(), {x, y, z});
    mesh.positions.insert(mesh.positions.end(), {radius * x, radius * y, radius * z});
}

void pushTriangle(IndexedMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

long sphereTriangles(int stacks) {
    return 2L * (2 * stacks) * (stacks - 1);
}

} // namespace

IndexedMesh makeSphere(float radius, int stacks) {
    const int slices = 2 * stacks;
    const float pi = std::numbers::pi_v<float>;
    IndexedMesh mesh;
    pushVertex(mesh, radius, 0.0f, 0.0f);
    // Rings 1 .. stacks-1 between the poles, `slices` vertices each (the seam is shared by index).
    for (int ring = 1; ring < stacks; ++ring)
        for (int slice = 0; slice < slices; ++slice)
            pushVertex(mesh, radius, pi * float(ring) / float(stacks),
                       2.0f * pi * float(slice) / float(slices));
    pushVertex(mesh, radius, pi, 0.0f);
    const auto ringVertex = [&](int ring, int slice) {
        return std::uint32_t(1 + (ring - 1) * slices + slice % slices);
    };
    const auto southPole = std::uint32_t(1 + (stacks - 1) * slices);
    for (int slice = 0; slice < slices; ++slice) {
        pushTriangle(mesh, 0, ringVertex(1, slice + 1), ringVertex(1, slice));
        pushTriangle(mesh, southPole, ringVertex(stacks - 1, slice), ringVertex(stacks - 1, slice + 1));
    }
    for (int ring = 1; ring + 1 < stacks; ++ring)
        for (int slice = 0; slice < slices; ++slice) {
            const auto a = ringVertex(ring, slice), b = ringVertex(ring, slice + 1);
            const auto c = ringVertex(ring + 1, slice), d = ringVertex(ring + 1, slice + 1);
            pushTriangle(mesh, a, b, c);
            pushTriangle(mesh, b, d, c);
        }
    return mesh;
}

int stacksForTriangles(long triangles) {
    int best = 2;
    for (int stacks = 2; stacks < 4096; ++stacks)
        if (std::labs(sphereTriangles(stacks) - triangles) < std::labs(sphereTriangles(best) - triangles))
            best = stacks;
    return best;
}

IndexedMesh makeHeightField(int cellsX, int cellsY) {
    IndexedMesh mesh;
    for (int row = 0; row <= cellsY; ++row)
        for (int column = 0; column <= cellsX; ++column) {
            const float u = float(column) / float(cellsX), v = float(row) / float(cellsY);
            const float x = 2.0f * u - 1.0f, y = 2.0f * v - 1.0f;
            const float z = 0.05f * std::sin(9.0f * x) * std::cos(7.0f * y);
            mesh.positions.insert(mesh.positions.end(), {x, y, z});
            mesh.normals.insert(mesh.normals.end(), {0.0f, 0.0f, 1.0f});
            mesh.colours.insert(mesh.colours.end(), {u, v, 0.5f + 0.5f * std::sin(6.0f * (u + v)), 1.0f});
        }
    const auto vertex = [&](int column, int row) { return std::uint32_t(row * (cellsX + 1) + column); };
    for (int row = 0; row < cellsY; ++row)
        for (int column = 0; column < cellsX; ++column) {
            pushTriangle(mesh, vertex(column, row), vertex(column + 1, row), vertex(column, row + 1));
            pushTriangle(mesh, vertex(column + 1, row), vertex(column + 1, row + 1), vertex(column, row + 1));
        }
    return mesh;
}

} // namespace bench
