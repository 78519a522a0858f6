#include "membrane/triangle_mesh.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

namespace biofsi::membrane {

namespace {

// For each directed edge (from, to) of a triangle: the vertex opposite to it.
using DirectedEdges = std::map<std::pair<int, int>, int>;

std::string describe(const Triangle& t) {
  return "(" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]) + ")";
}

void check_triangle(const Triangle& t, int vertex_count) {
  for (int v : t)
    if (v < 0 || v >= vertex_count)
      throw std::invalid_argument("TriangleMesh: triangle " + describe(t) + " has vertex index " + std::to_string(v) +
                                  " outside [0, " + std::to_string(vertex_count) + ")");
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    throw std::invalid_argument("TriangleMesh: triangle " + describe(t) + " repeats a vertex (degenerate)");
}

DirectedEdges directed_edges(const std::vector<Triangle>& triangles) {
  DirectedEdges opposite;
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const auto key = std::make_pair(t[k], t[(k + 1) % 3]);
      // The same directed edge twice: either three triangles meet at an edge or two
      // neighbours disagree about which side is outside.
      if (!opposite.emplace(key, t[(k + 2) % 3]).second)
        throw std::invalid_argument("TriangleMesh: edge " + std::to_string(key.first) + "->" +
                                    std::to_string(key.second) +
                                    " occurs twice with the same direction (inconsistent orientation or an edge shared "
                                    "by more than two triangles)");
    }
  return opposite;
}

}  // namespace

TriangleMesh::TriangleMesh(Eigen::Matrix3Xd vertices, std::vector<Triangle> triangles)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  if (triangles_.empty()) throw std::invalid_argument("TriangleMesh: no triangles");
  for (const Triangle& t : triangles_) check_triangle(t, vertex_count());
  build_connectivity();
}

void TriangleMesh::build_connectivity() {
  const DirectedEdges opposite = directed_edges(triangles_);
  for (const auto& [key, a] : opposite) {
    const auto [b, c] = key;
    const auto reverse = opposite.find({c, b});
    if (b < c || reverse == opposite.end()) edges_.push_back({std::min(b, c), std::max(b, c)});
    // Each interior edge once: from the directed copy with b < c, whose neighbour (d, c, b)
    // holds the reverse direction.
    if (b < c && reverse != opposite.end()) dihedrals_.push_back({a, b, c, reverse->second});
  }
}

Eigen::Matrix3Xi TriangleMesh::triangle_matrix() const {
  Eigen::Matrix3Xi t(3, static_cast<Eigen::Index>(triangles_.size()));
  for (std::size_t k = 0; k < triangles_.size(); ++k)
    for (int c = 0; c < 3; ++c) t(c, static_cast<Eigen::Index>(k)) = triangles_[k][c];
  return t;
}

int TriangleMesh::euler_characteristic() const {
  return vertex_count() - static_cast<int>(edges_.size()) + static_cast<int>(triangles_.size());
}

TriangleMesh TriangleMesh::with_vertices(Eigen::Matrix3Xd vertices) const {
  if (vertices.cols() != vertices_.cols())
    throw std::invalid_argument("TriangleMesh::with_vertices: " + std::to_string(vertices.cols()) +
                                " vertices given, the mesh has " + std::to_string(vertices_.cols()));
  TriangleMesh copy = *this;
  copy.vertices_ = std::move(vertices);
  return copy;
}

}  // namespace biofsi::membrane
