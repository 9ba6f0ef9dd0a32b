// Indexed meshes shared by the scenes: positions, normals and indices ready for glDrawElements.
#pragma once

#include <cstdint>
#include <vector>

namespace bench {

struct IndexedMesh {
    std::vector<float> positions; // xyz
    std::vector<float> normals;   // xyz, unit
    std::vector<float> colours;   // rgba, may be empty
    std::vector<std::uint32_t> indices;
    long triangles() const { return long(indices.size() / 3); }
};

// A UV sphere of `stacks` bands and 2*stacks slices: fans at the poles, so no triangle is degenerate.
IndexedMesh makeSphere(float radius, int stacks);

// The stack count whose sphere comes closest to `triangles` triangles.
int stacksForTriangles(long triangles);

// A height field over [-1,1]^2 (z = small waves), cellsX x cellsY cells, with a colour per vertex.
IndexedMesh makeHeightField(int cellsX, int cellsY);

// Deterministic numbers, so every implementation draws the same scene (std:: distributions are not
// specified bit for bit across library versions).
class Lcg {
  public:
    explicit Lcg(std::uint32_t seed) : state_(seed) {}
    float next() { // [0, 1)
        state_ = state_ * 1664525u + 1013904223u;
        return float(state_ >> 8) * (1.0f / 16777216.0f);
    }

  private:
    std::uint32_t state_;
};

} // namespace bench
