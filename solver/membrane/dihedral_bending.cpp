#include "membrane/dihedral_bending.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "membrane/geometry.hpp"

#include "membrane/dihedral_angle.hpp"

namespace biofsi::membrane {

DihedralBending::DihedralBending(const TriangleMesh& mesh, double k_b, double uniform_theta0)
    : vertex_count_(mesh.vertex_count()), dihedrals_(mesh.dihedrals()), k_b_(k_b) {
  if (!(k_b >= 0.0))
    throw std::invalid_argument("DihedralBending: k_b = " + std::to_string(k_b) + " must be >= 0");
  if (dihedrals_.empty())
    throw std::invalid_argument("DihedralBending: the mesh has no pair of adjacent triangles");
  const auto& x = mesh.vertices();
  for (const auto& [a, b, c, d] : dihedrals_)
    theta0_.push_back(std::isnan(uniform_theta0)
                          ? dihedral_angle(x.col(a), x.col(b), x.col(c), x.col(d))
                          : uniform_theta0);
}

double DihedralBending::add_forces(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces) const {
  check_columns(x, forces, vertex_count_, "DihedralBending");
  double energy = 0.0;
  for (std::size_t k = 0; k < dihedrals_.size(); ++k) {
    const Dihedral& h = dihedrals_[k];
    const DihedralAngle angle =
        dihedral_angle_with_gradient(x.col(h.a), x.col(h.b), x.col(h.c), x.col(h.d));
    const double delta = angle.theta - theta0_[k];
    energy += k_b_ * (1.0 - std::cos(delta));
    const double dE_dtheta = k_b_ * std::sin(delta);
    const int vertex[4] = {h.a, h.b, h.c, h.d};
    for (int v = 0; v < 4; ++v) forces.col(vertex[v]) -= dE_dtheta * angle.gradient[v];
  }
  return energy;
}

}  // namespace biofsi::membrane
