#pragma once
// The planar Poiseuille channel of validate_poiseuille (thesis 3.1, eq. 94-95), shared with
// the accuracy-cost benchmark (validation/bench/accuracy.cpp): a body force f between two
// half-way bounce-back plates across z, periodic along the plates, run to steady state.
//   u(z) = f/(2 rho nu) (H z' - z'^2),  z' = z + 1/2,  H = nz cells.
// See poiseuille/check.cpp for the wall slip of bounce-back and the tolerances.
#include <algorithm>
#include <cmath>
#include <vector>

#include "channel.hpp"
#include "summary.hpp"

namespace biofsi::validation::poiseuille {

struct Result {
  double error;           // against the continuous parabola
  double discrete_error;  // against parabola + the bounce-back slip of Lambda
  double seconds;
  long steps;
  long cells;
  std::vector<double> u;  // u_x(z) at (0, 0), for Fig. 3.1
};

// Lambda of the exact bounce-back solution; NaN where no closed form is used
// (MRT with the thesis rates has two odd rates, s_q and s_m, in play).
inline double bounce_back_lambda(lbm::Collision model, double tau, bool magic) {
  if (model == lbm::Collision::bgk) return (tau - 0.5) * (tau - 0.5);
  return magic ? 3.0 / 16.0 : NAN;
}

// The stop criterion of run_to_steady: the profile changes by less than `tolerance` (of its
// maximum) over `check_every` steps.
struct SteadyCriterion {
  double tolerance;
  long check_every;
  long max_steps = 400000;
};

// The criterion scaled with the channel's viscous time H^2 / nu: a check every 0.05 H^2 / nu
// steps (at least 100), where the slowest plate mode, exp(-pi^2 nu t / H^2), falls by 0.61, so
// the transient left at the stop is < tolerance / (1 - 0.61) = 2.6 tolerance of the profile
// (duct: its slowest mode decays twice as fast, < 1.6 tolerance); at most 200 H^2 / nu steps.
inline SteadyCriterion viscous_time_criterion(int H, double tau, double tolerance) {
  const double viscous_time = double(H) * H / biofsi::lattice::viscosity_of_tau(tau);
  return {tolerance, std::max(100L, long(std::ceil(0.05 * viscous_time))), long(200 * viscous_time)};
}

// An n_along x n_along x H channel (n_along = 150: the thesis' 150 x 30 x 30 box).
inline Result run(lbm::Collision model, int n_along, int H, double tau, double u_max, bool magic,
                  const SteadyCriterion& stop) {
  flow::FluidSetup s;
  s.extent = {n_along, n_along == 150 ? 30 : n_along, H};
  s.collision = model;
  s.forcing = lbm::Forcing::uniform;
  s.params.tau = tau;
  s.params.mrt_magic = magic;
  const double nu = biofsi::lattice::viscosity_of_tau(tau);
  const double f = 8.0 * nu * u_max / (double(H) * H);
  s.params.force = {f, 0, 0};
  bounce_back_plates(s);
  Stopwatch clock;
  flow::Fluid fluid(s);
  fluid.initialize_uniform(1.0, {0, 0, 0});
  const long steps = run_to_steady(fluid, 0, 0, stop.tolerance, stop.max_steps, stop.check_every);
  auto parabola = [&](int z) {
    const double zp = z + 0.5;
    return f / (2.0 * nu) * (H * zp - zp * zp);
  };
  const double slip = u_max * (16 * bounce_back_lambda(model, tau, magic) - 3) / (3.0 * H * H);
  const double err = relative_l2(fluid, 0, 0, parabola);
  const double discrete = relative_l2(fluid, 0, 0, [&](int z) { return parabola(z) + slip; });
  std::vector<double> u;
  for (int z = 0; z < H; ++z) u.push_back(fluid.moments(0, 0, z).u[0]);
  const long cells = long(s.extent.nx) * s.extent.ny * s.extent.nz;
  return {err, discrete, clock.seconds(), steps, cells, u};
}

}  // namespace biofsi::validation::poiseuille
