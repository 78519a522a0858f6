#pragma once
// A triangulated surface (thesis section 2.7: "a set of triangular meshes whose nodes are
// connected through springs"): vertex positions, triangles with a consistent orientation,
// and the two connectivity lists the energies need: the edges (springs, eq. 85) and the
// dihedrals, i.e. pairs of triangles sharing an edge (bending, eq. 86).
#include <array>
#include <vector>

#include <Eigen/Core>

namespace biofsi::membrane {

using Triangle = std::array<int, 3>;  // vertex indices, counter-clockwise seen from outside
using Edge = std::array<int, 2>;      // vertex indices, first < second

// Two triangles sharing the edge b-c: (a, b, c) and (d, c, b), both as stored (outward)
// orientation, so a and d are the vertices opposite the shared edge.
struct Dihedral {
  int a, b, c, d;
};

class TriangleMesh {
public:
  // Throws std::invalid_argument for an index out of range, a degenerate triangle, an edge
  // shared by more than two triangles, or two neighbours with opposite orientations.
  TriangleMesh(Eigen::Matrix3Xd vertices, std::vector<Triangle> triangles);

  const Eigen::Matrix3Xd& vertices() const { return vertices_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  // The triangles as a 3 x T index matrix (adhesion::receptor_sites, vertex_areas).
  Eigen::Matrix3Xi triangle_matrix() const;
  const std::vector<Edge>& edges() const { return edges_; }
  // One per interior edge (an edge with two triangles).
  const std::vector<Dihedral>& dihedrals() const { return dihedrals_; }

  int vertex_count() const { return static_cast<int>(vertices_.cols()); }
  // Every edge has two triangles: a closed surface that encloses a volume.
  bool is_closed() const { return dihedrals_.size() == edges_.size(); }
  // V - E + F: 2 for a closed surface of genus 0 (a sphere).
  int euler_characteristic() const;

  // The same connectivity with other vertex positions (e.g. a sphere mapped to a red cell).
  TriangleMesh with_vertices(Eigen::Matrix3Xd vertices) const;

private:
  void build_connectivity();

  Eigen::Matrix3Xd vertices_;
  std::vector<Triangle> triangles_;
  std::vector<Edge> edges_;
  std::vector<Dihedral> dihedrals_;
};

}  // namespace biofsi::membrane
