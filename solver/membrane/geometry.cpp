#include "membrane/geometry.hpp"

#include <stdexcept>
#include <string>

namespace biofsi::membrane {

namespace {
void require_closed(const TriangleMesh& mesh) {
  if (!mesh.is_closed())
    throw std::invalid_argument("enclosed volume: the mesh is not closed (" +
                                std::to_string(mesh.edges().size() - mesh.dihedrals().size()) + " boundary edges)");
}
}  // namespace

double triangle_area(const Eigen::Matrix3Xd& x, const Triangle& t) {
  return 0.5 * area_vector(x.col(t[0]), x.col(t[1]), x.col(t[2])).norm();
}

std::array<Eigen::Vector3d, 3> triangle_area_gradient(const Eigen::Matrix3Xd& x, const Triangle& t) {
  const Eigen::Vector3d a = x.col(t[0]), b = x.col(t[1]), c = x.col(t[2]);
  const Eigen::Vector3d n = area_vector(a, b, c).normalized();
  return {0.5 * n.cross(c - b), 0.5 * n.cross(a - c), 0.5 * n.cross(b - a)};
}

double surface_area(const Eigen::Matrix3Xd& x, const TriangleMesh& mesh) {
  double area = 0.0;
  for (const Triangle& t : mesh.triangles()) area += triangle_area(x, t);
  return area;
}

double enclosed_volume(const Eigen::Matrix3Xd& x, const TriangleMesh& mesh) {
  require_closed(mesh);
  double six_volume = 0.0;
  for (const auto& [a, b, c] : mesh.triangles()) six_volume += x.col(a).dot(x.col(b).cross(x.col(c)));
  return six_volume / 6.0;
}

void add_volume_gradient(const Eigen::Matrix3Xd& x, const TriangleMesh& mesh, double scale,
                         Eigen::Matrix3Xd& gradient) {
  require_closed(mesh);
  const double s = scale / 6.0;
  for (const auto& [a, b, c] : mesh.triangles()) {
    gradient.col(a) += s * x.col(b).cross(x.col(c));
    gradient.col(b) += s * x.col(c).cross(x.col(a));
    gradient.col(c) += s * x.col(a).cross(x.col(b));
  }
}

void check_columns(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& forces, int vertex_count, const char* who) {
  if (x.cols() != vertex_count || forces.cols() != vertex_count)
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(x.cols()) + " positions and " +
                                std::to_string(forces.cols()) + " forces given, the mesh has " +
                                std::to_string(vertex_count) + " vertices");
}

}  // namespace biofsi::membrane
