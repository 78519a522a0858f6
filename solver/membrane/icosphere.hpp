#pragma once
// A sphere triangulated by recursive subdivision of the icosahedron: every level splits each
// triangle into four at its edge midpoints, and the new vertices are projected onto the
// sphere. Level k has 10*4^k + 2 vertices, 30*4^k edges and 20*4^k triangles; the triangles
// are oriented counter-clockwise seen from outside (outward normals).
#include "membrane/triangle_mesh.hpp"

namespace biofsi::membrane {

// Throws std::invalid_argument for level outside [0, 8] or radius <= 0.
TriangleMesh icosphere(int level, double radius, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

constexpr int icosphere_vertex_count(int level) { return 10 * (1 << (2 * level)) + 2; }

}  // namespace biofsi::membrane
