#pragma once
// The hydrodynamic radius of the IB sphere, measured on a problem with an exact answer that
// the oscillating-sphere test does not use: steady Stokes flow through a simple cubic array
// of fixed spheres (a periodic box of side L around one sphere). The drag per sphere is
//   F = 6 pi rho nu a U K(c),  c = (4 pi / 3) a^3 / L^3,
//   K(c) = 1 / (1 - 1.7601 c^(1/3) + c - 1.5593 c^2 + 3.9799 c^(8/3) - 3.0734 c^(10/3))
// (Hasimoto 1959, J. Fluid Mech. 5, 317, its first three terms; the rest by Sangani & Acrivos
// 1982, Int. J. Multiphase Flow 8, 343; it gives Zick & Homsy's 1982 K = 2.008 at c = 0.027
// and 2.810 at c = 0.064 to the digits they print), U the superficial velocity (the box
// average of u, zero inside the sphere). The radius a = R_h for which the measured F/U
// matches is the sphere's hydrodynamic radius; R_h - R is the excess that the diffuse
// interface (4-point delta, h = dx) adds to the nominal radius R of the points.
//
// Run at the oscillating test's tau for the same R (the excess of a diffuse interface may
// depend on nu), box L = 4R (c = 0.065: the array term moves K by a factor 2.8, which makes
// F/U sensitive to a: d ln(F/U) / d ln a = 2.5). Constant flow rate instead of a body force:
// the fluid starts at u = U_0 everywhere, and each step a uniform force -F/L^3 returns the
// momentum the sphere took, so the total momentum stays L^3 U_0 exactly and no slow mode of the
// mean flow (the box's time L^3 / 6 pi nu a K, ~10^4 steps at R = 10) has to die out; what
// remains relaxes on the diffusive time L^2 / (4 pi^2 nu). U_0 gives Re = 2 U R / nu = 0.1.
#include <cmath>
#include <numbers>

#include "flow/fluid.hpp"
#include "ibm/coupling.hpp"
#include "ibm/rigid_body.hpp"
#include "sphere_case.hpp"
#include "summary.hpp"

namespace biofsi::validation::sphere {

// Drag factor K of a simple cubic array of spheres at volume fraction c.
inline double cubic_array_drag_factor(double c) {
  const double s = std::cbrt(c);
  return 1.0 / (1 - 1.7601 * s + c - 1.5593 * c * c + 3.9799 * std::pow(s, 8) - 3.0734 * std::pow(s, 10));
}

struct HydrodynamicRadius {
  double radius = NAN;      // R_h, cells
  double excess = NAN;      // R_h - R (nominal), cells
  double drag_ratio = NAN;  // F / (6 pi rho nu U R): measured drag over the nominal sphere's Stokes drag
  double reynolds = NAN;    // 2 U R / nu
  double converged = NAN;   // estimated relative distance of F from its steady value
  long steps = 0;
  double seconds = 0;
};

// The sphere of `points` Saff-Kuijlaars points placed at radius R - retraction (the
// nominal radius is R: R_h is compared with it), at the given tau; `points` as in the
// oscillating test.
inline HydrodynamicRadius measure_hydrodynamic_radius(int R, double retraction, int points, double tau) {
  Stopwatch clock;
  const int L = 4 * R;
  const double nu = biofsi::lattice::viscosity_of_tau(tau);
  const double u0 = 0.1 * nu / (2 * R);
  flow::FluidSetup s;
  s.extent = {L, L, L};
  s.collision = lbm::Collision::mrt;
  s.params.mrt_magic = true;
  s.params.tau = tau;
  s.forcing = lbm::Forcing::field;  // faces periodic by default
  flow::Fluid fluid(s);
  fluid.initialize_uniform(1.0, {u0, 0, 0});
  const Eigen::Vector3d centre = Eigen::Vector3d::Constant(0.5 * (L - 1));
  ibm::Coupling coupling(fluid);
  const auto b = coupling.add_body(ibm::sphere_points("sphere", points, R - retraction, centre));
  coupling.body(b).velocity.setZero();

  // Relaxation time of the slowest diffusive mode; F is sampled every `chunk` steps and the
  // run stops when the geometric tail of its changes is below 1e-6 of F (or after 40 times).
  const double relaxation = L * L / (4 * std::numbers::pi * std::numbers::pi * nu);
  const long chunk = std::max(50L, long(relaxation / 10));
  const long max_steps = long(40 * relaxation);
  double force = 0, previous = NAN, change = NAN, tail = INFINITY;
  HydrodynamicRadius h;
  while (h.steps < max_steps && !(tail < 1e-6)) {
    for (long k = 0; k < chunk; ++k, ++h.steps) {
      coupling.compute_forces();
      force = coupling.force_on_fluid(b).x();
      coupling.set_background_force({-force / double(fluid.extent().cells()), 0, 0});
      coupling.spread_forces();
      fluid.step();
    }
    const double new_change = force - previous;
    const double r = new_change / change;
    if (std::isfinite(r) && r > 0 && r < 1) tail = std::abs(new_change * r / (1 - r) / force);
    previous = force, change = new_change;
  }
  h.converged = tail;

  // Superficial velocity: the conserved total momentum less what is inside the nominal sphere.
  double total = 0;
  for (int z = 0; z < L; ++z)
    for (int y = 0; y < L; ++y)
      for (int x = 0; x < L; ++x) {
        const auto m = fluid.moments(x, y, z);
        total += m.rho * m.u[0];
      }
  const double U = (total - ibm::fluid_momentum_inside_sphere(fluid, centre, R).x()) / double(L * L * L);
  const double drag = -force;  // the fluid's force on the sphere, along the flow
  h.drag_ratio = drag / (6 * std::numbers::pi * nu * U * R);
  h.reynolds = 2 * U * R / nu;
  // a K(c(a)) = F / (6 pi nu U), increasing in a.
  const auto drag_over_stokes = [&](double a) {
    return a * cubic_array_drag_factor(4 * std::numbers::pi / 3 * a * a * a / double(L * L * L));
  };
  h.radius =
      solve_increasing(drag_over_stokes, drag / (6 * std::numbers::pi * nu * U), 0.5 * R, std::min(1.5 * R, 0.5 * L));
  h.excess = h.radius - R;
  h.seconds = clock.seconds();
  return h;
}

}  // namespace biofsi::validation::sphere
