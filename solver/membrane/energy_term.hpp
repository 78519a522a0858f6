#pragma once
// One term of the membrane energy E{r_i} (eq. 84). The force on vertex i is
// F_i = -dE/dr_i (eq. 83), the analytic gradient of the same energy.
#include <cmath>
#include <string>

#include <Eigen/Core>

namespace biofsi::membrane {

// The absolute row sums of a spring's Hessian block K = a n n^T + b (I - n n^T) (a the
// axial stiffness dT/dl, b = T/l the transverse one, n a unit vector) are at most
// sqrt3 (|a| + |b|); a spring between two free vertices puts +K on each one's own rows and
// -K on the rows they share, so each of its vertices gains twice that (add_stiffness_bound).
inline double spring_block_row_bound(double axial, double transverse) {
  return std::sqrt(3.0) * (std::abs(axial) + std::abs(transverse));
}

class EnergyTerm {
public:
  virtual ~EnergyTerm() = default;
  virtual std::string name() const = 0;
  // Adds F_i = -dE/dr_i to forces (one column per vertex) and returns E at x.
  virtual double add_forces(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces) const = 0;
  // Adds to rows[i] an upper bound of the absolute row sums of the energy's Hessian at
  // the rows of vertex i (Gershgorin: the highest frequency of vertices of mass m is at
  // most sqrt(max rows / m)); used to choose integration sub-steps. The default adds
  // nothing: two terms stiffen without bound, the springs as l -> l_max and the bending as
  // a triangle flattens (both bound theirs); the area and volume terms stay far softer at
  // the Table 6.1 moduli.
  virtual void add_stiffness_bound(const Eigen::Matrix3Xd& /*x*/, Eigen::VectorXd& /*rows*/) const {}
  // E at x (by add_forces into scratch: one formula for energy and force).
  double energy(const Eigen::Matrix3Xd& x) const {
    Eigen::Matrix3Xd scratch = Eigen::Matrix3Xd::Zero(3, x.cols());
    return add_forces(x, scratch);
  }
};

}  // namespace biofsi::membrane
