#pragma once
// The steady equilibrium of the cilium in a steady drive (the equilibrium profile and tip
// deflection of the grid study, thesis 3.4 / Fig. 3.4b) without integrating its slow
// approach: the cilium relaxes on the drag-over-stiffness time, 80-300 viscous times H^2/nu
// as it flattens (1e6-1e7 fluid steps per grid, validation/cilium_equilibrium), while the
// flow around a cilium held still settles within a few viscous times. A partitioned fixed-point iteration:
//   fluid      the cilium held still at X_k (eq. 66 with U = 0), the channel stepped until
//              the hydrodynamic load on it is steady;
//   structure  the static shape S(X_k) under that load, continued to nearby shapes by a
//              slender-body drag model in the undisturbed flow (exact at X_k; why:
//              equilibrium.cpp; structure/static_shape);
//   update     X_{k+1} = X_k + relaxation (S(X_k) - X_k), capped so no point moves more
//              than max_update L at once.
// At the fixed point the cilium is at rest in a steady flow under the discrete equations
// of the time-stepping coupling itself (ImmersedFilament: a filament at rest gives exactly
// eq. 66 with U = 0 and f_elastic + load = 0), so it is the equilibrium the coupled run
// tends to, not a model of it: validation/cilium_grid checks that the time-stepping stays
// there on every grid, validation/cilium_equilibrium that it gets there on the coarsest.
#include <vector>

#include "cilium/channel.hpp"

namespace biofsi::cilium {

struct EquilibriumOptions {
  double shape_tolerance = 1e-6;  // converged: the last update S(X) - X below this many L at every point
  double fluid_chunk = 0.1;       // viscous times H^2/nu between two checks of the load
  // A fluid phase ends when the load changes by less than max(load_floor, load_factor *
  // last shape residual) of its largest value over one chunk (looser while far from the
  // fixed point, where an exact flow is wasted).
  double load_floor = 1e-7, load_factor = 0.01;
  double relaxation = 1.0;
  double max_update = 1.0;  // largest point displacement per update, in L
  int max_iterations = 200;
  bool progress = false;  // one line per iteration on stderr
};

struct EquilibriumIteration {
  double tip_deflection = 0;  // signed, in L, of X_k
  double residual = 0;        // max |S(X_k) - X_k| / L
  double fluid_time = 0;      // viscous times of this fluid phase
  int static_iterations = 0;  // Newton steps of the static solve
};

struct EquilibriumResult {
  bool converged = false;
  double fluid_time = 0;  // viscous times in all
  double seconds = 0;
  std::vector<EquilibriumIteration> history;
};

// Leaves the channel's cilium at rest at the equilibrium shape, in the flow of the last
// fluid phase. Needs a channel with a cilium and a steady drive (Wo = 0): throws
// std::invalid_argument otherwise.
EquilibriumResult solve_equilibrium(CiliumChannel& channel, const EquilibriumOptions& options = {});

}  // namespace biofsi::cilium
