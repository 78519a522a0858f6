#pragma once
// Static equilibrium by damped dynamics: FIRE, the "fast inertial relaxation engine"
// (Bitzek et al., PRL 97:170201, 2006) in the semi-implicit Euler form of FIRE 2.0
// (Guenole et al., Comput. Mater. Sci. 175:109584, 2020), unit masses. GSL's minimisers were
// not used because their line searches step far along a direction and the WLC energy is
// infinite past l_max; FIRE's steps are bounded by max_move.
#include <functional>

#include <Eigen/Core>

namespace biofsi::membrane {

// Fills forces (3 x n, overwritten) at x and returns the energy.
using ForceField = std::function<double(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces)>;

struct FireOptions {
  double dt_start = 1e-3;
  double dt_max = 1e-2;
  double max_move = 1e-2;         // largest displacement of a vertex in one step
  double force_tolerance = 1e-6;  // converged when max_i |F_i| <= this
  long max_steps = 1000000;
  int delay_steps = 20;  // N_delay: steps with P > 0 before dt may grow
  double dt_grow = 1.1, dt_shrink = 0.5, alpha_start = 0.25, alpha_shrink = 0.99;
  void validate() const;  // throws std::invalid_argument naming the bad option
};

struct FireResult {
  long steps = 0;
  double energy = 0.0;
  double max_force = 0.0;
  bool converged = false;
};

// Moves x to a local minimum of the energy.
FireResult fire_minimise(const ForceField& field, Eigen::Matrix3Xd& x, const FireOptions& options);

// Largest eigenvalue of the Hessian at x (unit mass: omega_max^2), by power iteration on
// finite differences of the forces; sets a stable FIRE time step, dt ~ 1/omega_max.
double largest_curvature(const ForceField& field, const Eigen::Matrix3Xd& x, int iterations = 30);

}  // namespace biofsi::membrane
