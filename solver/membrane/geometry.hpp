#pragma once
// Areas and enclosed volume of a triangulated surface and their gradients with respect to
// the vertex positions (needed by the constraints of eq. 87-88).
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross

#include "membrane/triangle_mesh.hpp"

namespace biofsi::membrane {

// Unnormalised normal (b - a) x (c - a): twice the area times the unit normal.
inline Eigen::Vector3d area_vector(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return (b - a).cross(c - a);
}

double triangle_area(const Eigen::Matrix3Xd& x, const Triangle& t);

// dA/dx of one triangle: for vertex a it is (1/2) n x (c - b) with n the unit normal, and
// cyclic for b and c. Returns the three gradients in the order of t.
std::array<Eigen::Vector3d, 3> triangle_area_gradient(const Eigen::Matrix3Xd& x, const Triangle& t);

double surface_area(const Eigen::Matrix3Xd& x, const TriangleMesh& mesh);

// Signed volume (1/6) sum a . (b x c): positive for outward triangles of a closed mesh,
// independent of the origin. Throws std::invalid_argument when the mesh is not closed.
double enclosed_volume(const Eigen::Matrix3Xd& x, const TriangleMesh& mesh);

// Adds scale * dV/dx to gradient (dV/da = (b x c)/6, cyclic).
void add_volume_gradient(const Eigen::Matrix3Xd& x, const TriangleMesh& mesh, double scale, Eigen::Matrix3Xd& gradient);

// Throws std::invalid_argument unless positions and forces have one column per vertex.
void check_columns(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& forces, int vertex_count, const char* who);

}  // namespace biofsi::membrane
