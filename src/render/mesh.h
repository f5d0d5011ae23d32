#pragma once

#include <array>
#include <vector>

#include "core/vec3.h"

namespace shutter {

// Triangles in Embree's layout (xyz vertices, three indices a triangle), built up by the
// objects before they hand them to a GeometryBuilder. Vertices stay in double precision until
// the builder moves them to the render's origin (SceneGeometry::origin) and Embree's floats.
struct Mesh {
  std::vector<double> vertices;
  std::vector<unsigned> triangles;

  unsigned vertex_count() const { return static_cast<unsigned>(vertices.size() / 3); }

  void vertex(double x, double y, double z) {
    vertices.push_back(x);
    vertices.push_back(y);
    vertices.push_back(z);
  }
  void triangle(unsigned a, unsigned b, unsigned c) {
    triangles.push_back(a);
    triangles.push_back(b);
    triangles.push_back(c);
  }
  // A quad as two triangles; primitive 2i and 2i+1 belong to quad i, so primID / 2 is its index
  // (QuadIndexHits).
  void quad(const std::array<Vec3, 4>& corners) {
    const unsigned base = vertex_count();
    for (const Vec3& p : corners) vertex(p.x, p.y, p.z);
    triangle(base, base + 1, base + 2);
    triangle(base, base + 2, base + 3);
  }
};

}  // namespace shutter
