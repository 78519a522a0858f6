#pragma once
// The area constraints of eq. 87, both quadratic (INTERPRETATIONS.md: Membrane: area
// constraints (eq. 87)):
//   global: K_tot (A - A0)^2 / (2 A0),      A the total surface area,
//   local:  sum_j K_d (A_j - A_j0)^2 / (2 A_j0),  A_j the area of triangle j,
// with A0 and A_j0 from the reference (spontaneous) state. Two classes so that each can be
// switched on and off on its own.
#include <vector>

#include "membrane/energy_term.hpp"
#include "membrane/triangle_mesh.hpp"

namespace biofsi::membrane {

class GlobalAreaConstraint final : public EnergyTerm {
public:
  // Throws std::invalid_argument for K_tot < 0.
  GlobalAreaConstraint(const TriangleMesh& mesh, double K_tot);
  std::string name() const override { return "global area constraint (eq. 87)"; }
  double add_forces(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces) const override;
  double reference_area() const { return A0_; }

private:
  TriangleMesh mesh_;
  double K_tot_, A0_;
};

class LocalAreaConstraint final : public EnergyTerm {
public:
  // Throws std::invalid_argument for K_d < 0.
  LocalAreaConstraint(const TriangleMesh& mesh, double K_d);
  std::string name() const override { return "local area constraint (eq. 87)"; }
  double add_forces(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces) const override;

private:
  TriangleMesh mesh_;
  double K_d_;
  std::vector<double> A0_;  // per triangle
};

}  // namespace biofsi::membrane
