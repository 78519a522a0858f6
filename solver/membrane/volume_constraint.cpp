#include "membrane/volume_constraint.hpp"

#include <stdexcept>
#include <string>

#include "membrane/geometry.hpp"

namespace biofsi::membrane {

VolumeConstraint::VolumeConstraint(const TriangleMesh& mesh, double K_v)
    : mesh_(mesh), K_v_(K_v), V0_(enclosed_volume(mesh.vertices(), mesh)) {
  if (!(K_v >= 0.0)) throw std::invalid_argument("VolumeConstraint: K_v = " + std::to_string(K_v) + " must be >= 0");
  if (!(V0_ > 0.0))
    throw std::invalid_argument("VolumeConstraint: reference volume = " + std::to_string(V0_) +
                                " must be > 0 (inward-oriented triangles?)");
}

double VolumeConstraint::add_forces(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces) const {
  check_columns(x, forces, mesh_.vertex_count(), "VolumeConstraint");
  const double excess = enclosed_volume(x, mesh_) - V0_;
  add_volume_gradient(x, mesh_, -K_v_ * excess / V0_, forces);
  return K_v_ * excess * excess / (2.0 * V0_);
}

}  // namespace biofsi::membrane
