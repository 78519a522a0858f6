#include "membrane/icosphere.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace biofsi::membrane {

namespace {

struct Polyhedron {
  std::vector<Eigen::Vector3d> vertices;  // on the unit sphere
  std::vector<Triangle> triangles;
};

// The 12 vertices (0, +-1, +-phi) and cyclic permutations, and 20 outward faces.
Polyhedron icosahedron() {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  Polyhedron p;
  for (const auto& v : {Eigen::Vector3d(-1, phi, 0), Eigen::Vector3d(1, phi, 0), Eigen::Vector3d(-1, -phi, 0),
                        Eigen::Vector3d(1, -phi, 0), Eigen::Vector3d(0, -1, phi), Eigen::Vector3d(0, 1, phi),
                        Eigen::Vector3d(0, -1, -phi), Eigen::Vector3d(0, 1, -phi), Eigen::Vector3d(phi, 0, -1),
                        Eigen::Vector3d(phi, 0, 1), Eigen::Vector3d(-phi, 0, -1), Eigen::Vector3d(-phi, 0, 1)})
    p.vertices.push_back(v.normalized());
  p.triangles = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  return p;
}

// Splits every triangle into four; an edge's midpoint is created once and shared.
Polyhedron subdivide(const Polyhedron& coarse) {
  Polyhedron fine{coarse.vertices, {}};
  std::map<std::pair<int, int>, int> midpoint;
  auto middle = [&](int i, int j) {
    const std::pair<int, int> key = std::minmax(i, j);
    const auto found = midpoint.find(key);
    if (found != midpoint.end()) return found->second;
    fine.vertices.push_back((coarse.vertices[i] + coarse.vertices[j]).normalized());
    const int index = static_cast<int>(fine.vertices.size()) - 1;
    midpoint.emplace(key, index);
    return index;
  };
  for (const auto& [a, b, c] : coarse.triangles) {
    const int ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
    for (const Triangle& t : {Triangle{a, ab, ca}, Triangle{b, bc, ab}, Triangle{c, ca, bc}, Triangle{ab, bc, ca}})
      fine.triangles.push_back(t);
  }
  return fine;
}

}  // namespace

TriangleMesh icosphere(int level, double radius, const Eigen::Vector3d& centre) {
  if (level < 0 || level > 8)
    throw std::invalid_argument("icosphere: level = " + std::to_string(level) + " outside [0, 8]");
  if (!(radius > 0.0)) throw std::invalid_argument("icosphere: radius = " + std::to_string(radius) + " must be > 0");
  Polyhedron p = icosahedron();
  for (int k = 0; k < level; ++k) p = subdivide(p);
  Eigen::Matrix3Xd vertices(3, static_cast<Eigen::Index>(p.vertices.size()));
  for (std::size_t i = 0; i < p.vertices.size(); ++i)
    vertices.col(static_cast<Eigen::Index>(i)) = centre + radius * p.vertices[i];
  return TriangleMesh(std::move(vertices), std::move(p.triangles));
}

}  // namespace biofsi::membrane
