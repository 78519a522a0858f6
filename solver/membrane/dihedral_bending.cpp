#include "membrane/dihedral_bending.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "membrane/geometry.hpp"

#include "membrane/dihedral_angle.hpp"

namespace biofsi::membrane {

DihedralBending::DihedralBending(const TriangleMesh& mesh, double k_b, double uniform_theta0)
    : vertex_count_(mesh.vertex_count()), dihedrals_(mesh.dihedrals()), k_b_(k_b) {
  if (!(k_b >= 0.0)) throw std::invalid_argument("DihedralBending: k_b = " + std::to_string(k_b) + " must be >= 0");
  if (dihedrals_.empty()) throw std::invalid_argument("DihedralBending: the mesh has no pair of adjacent triangles");
  const auto& x = mesh.vertices();
  for (const auto& [a, b, c, d] : dihedrals_) {
    // From the mesh: cos and sin as add_forces computes them, so the reference state's
    // energy is round-off (1 - cos^2 - sin^2), not the atan2/cos round trip's.
    if (!std::isnan(uniform_theta0)) {
      cos_theta0_.push_back(std::cos(uniform_theta0));
      sin_theta0_.push_back(std::sin(uniform_theta0));
      continue;
    }
    const DihedralAngle angle = dihedral_angle_with_gradient(x.col(a), x.col(b), x.col(c), x.col(d));
    cos_theta0_.push_back(angle.cos_theta);
    sin_theta0_.push_back(angle.sin_theta);
  }
}

double DihedralBending::add_forces(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces) const {
  check_columns(x, forces, vertex_count_, "DihedralBending");
  double energy = 0.0;
  for (std::size_t k = 0; k < dihedrals_.size(); ++k) {
    const Dihedral& h = dihedrals_[k];
    const DihedralAngle angle = dihedral_angle_with_gradient(x.col(h.a), x.col(h.b), x.col(h.c), x.col(h.d));
    // cos and sin of theta - theta0 by the angle-difference identities (no trigonometry).
    const double cos_delta = angle.cos_theta * cos_theta0_[k] + angle.sin_theta * sin_theta0_[k];
    const double sin_delta = angle.sin_theta * cos_theta0_[k] - angle.cos_theta * sin_theta0_[k];
    energy += k_b_ * (1.0 - cos_delta);
    const double dE_dtheta = k_b_ * sin_delta;
    const int vertex[4] = {h.a, h.b, h.c, h.d};
    for (int v = 0; v < 4; ++v) forces.col(vertex[v]) -= dE_dtheta * angle.gradient[v];
  }
  return energy;
}

// The Hessian of one pair's k_b [1 - cos(theta - theta0)] is
//   k_b [cos(theta - theta0) g g^T + sin(theta - theta0) d2theta/dx2],
// g = dtheta/d(a, b, c, d). The rank-one part's block (v, w) is g_v g_w^T, whose rows sum to at
// most sqrt3 |g_v| |g_w| (Gershgorin, as spring_block_row_bound). The curvature part's blocks
// scale as the same products (d2theta/da2 has norm <= 2 |g_a|^2, the torsion Hessian of Blondel
// and Karplus), so the rank-one bound counted curvature_factor times covers both. Measured
// (tests/membrane/test_stiffness_bound.cpp) against the central-difference Hessian's row
// sums on randomly crumpled meshes, and against the power-iteration eigenvalue at the curved
// f = 45 seed-2 bonded wall contact, where this term was 30-1000 times stiffer than the springs
// (|g| ~ 1/h grows as a triangle flattens, h its height over the shared edge) and the sub-steps
// chosen without it went unstable.
void DihedralBending::add_stiffness_bound(const Eigen::Matrix3Xd& x, Eigen::VectorXd& rows) const {
  constexpr double curvature_factor = 2.0;
  const double scale = curvature_factor * std::sqrt(3.0) * k_b_;
  for (const Dihedral& h : dihedrals_) {
    const DihedralAngle angle = dihedral_angle_with_gradient(x.col(h.a), x.col(h.b), x.col(h.c), x.col(h.d));
    double norms[4], sum = 0.0;
    for (int v = 0; v < 4; ++v) sum += norms[v] = angle.gradient[v].norm();
    const int vertex[4] = {h.a, h.b, h.c, h.d};
    for (int v = 0; v < 4; ++v) rows[vertex[v]] += scale * norms[v] * sum;
  }
}

}  // namespace biofsi::membrane
