#include "membrane/area_constraints.hpp"

#include <stdexcept>
#include <string>

#include "membrane/geometry.hpp"

namespace biofsi::membrane {

namespace {
void require_non_negative(double k, const char* name) {
  if (!(k >= 0.0))
    throw std::invalid_argument(std::string("area constraint: ") + name + " = " + std::to_string(k) + " must be >= 0");
}

// Adds -scale * dA_t/dx of triangle t to forces.
void add_area_force(const Eigen::Matrix3Xd& x, const Triangle& t, double scale, Eigen::Matrix3Xd& forces) {
  const auto gradient = triangle_area_gradient(x, t);
  for (int k = 0; k < 3; ++k) forces.col(t[k]) -= scale * gradient[k];
}
}  // namespace

GlobalAreaConstraint::GlobalAreaConstraint(const TriangleMesh& mesh, double K_tot)
    : mesh_(mesh), K_tot_(K_tot), A0_(surface_area(mesh.vertices(), mesh)) {
  require_non_negative(K_tot, "K_tot");
}

double GlobalAreaConstraint::add_forces(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces) const {
  check_columns(x, forces, mesh_.vertex_count(), "GlobalAreaConstraint");
  const double excess = surface_area(x, mesh_) - A0_;
  // dE/dx = K_tot (A - A0)/A0 dA/dx.
  const double scale = K_tot_ * excess / A0_;
  for (const Triangle& t : mesh_.triangles()) add_area_force(x, t, scale, forces);
  return K_tot_ * excess * excess / (2.0 * A0_);
}

LocalAreaConstraint::LocalAreaConstraint(const TriangleMesh& mesh, double K_d) : mesh_(mesh), K_d_(K_d) {
  require_non_negative(K_d, "K_d");
  for (const Triangle& t : mesh.triangles()) A0_.push_back(triangle_area(mesh.vertices(), t));
}

double LocalAreaConstraint::add_forces(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces) const {
  check_columns(x, forces, mesh_.vertex_count(), "LocalAreaConstraint");
  double energy = 0.0;
  for (std::size_t j = 0; j < A0_.size(); ++j) {
    const Triangle& t = mesh_.triangles()[j];
    const double excess = triangle_area(x, t) - A0_[j];
    energy += K_d_ * excess * excess / (2.0 * A0_[j]);
    add_area_force(x, t, K_d_ * excess / A0_[j], forces);
  }
  return energy;
}

}  // namespace biofsi::membrane
