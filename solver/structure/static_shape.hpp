#pragma once
// The static shape of a filament under a load that may depend on the shape: the points
// X_1..X_N with
//     f_elastic(X) + f_load(X) = 0          (eq. 50 at rest, per unit length)
// for the filament's own tension, bending and base condition (filament.hpp), solved by
// Newton's method inside pseudo-transient continuation (static_shape.cpp says why). Used by
// the steady coupled solve of the cilium (cilium/equilibrium.hpp), where the fluid supplies
// the load of the shape it last saw.
//
// Why Newton and not a damped relaxation of eq. 50: the stretching stiffness that keeps
// the filament inextensible (K_s ds^2 / K_b ~ 600 for the cilium of Table 4.1 at
// N_b = 20) limits an explicit step ~150 times below the bending limit, and the slowest
// bending mode needs ~N_b^4 bending steps: an estimated ~1e7 sub-steps per solve. The
// Jacobian of the N_b + 1 point system is small (3 N_b columns, each one force evaluation
// by central differences), so a dense Newton step costs less than one relaxation period.
#include <functional>

#include <Eigen/Core>

#include "structure/filament.hpp"

namespace biofsi::structure {

struct StaticShapeOptions {
  // Converged when max_i |f_elastic + f_load| <= residual_tolerance * max_i |f_load|
  // (free points) ...
  double residual_tolerance = 1e-8;
  // ... or when a Newton step moves no point by more than this many ds (round-off floor).
  double step_tolerance = 1e-7;
  int max_iterations = 500;  // Newton steps over all pseudo-time steps
};

struct StaticShape {
  Filament::Points positions;  // column 0 = the base
  int iterations = 0;          // Newton steps in all
  double residual = 0;         // relative, as in StaticShapeOptions, of the last accepted step
  bool converged = false;
};

// The force per unit length on every point of a shape (column 0, the pinned base, is
// ignored); it must be smooth in the positions (Newton differentiates it numerically).
using LoadModel = std::function<Filament::Points(const Filament::Points& positions)>;

// `filament` gives the parameters and the starting shape (its positions). Throws
// std::invalid_argument for a load of the wrong size or a non-finite one.
StaticShape static_shape(Filament filament, const LoadModel& load, const StaticShapeOptions& options = {});
// A dead load: held fixed while the filament deforms.
StaticShape static_shape(Filament filament, const Filament::Points& load, const StaticShapeOptions& options = {});

}  // namespace biofsi::structure
