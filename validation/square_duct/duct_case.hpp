#pragma once
// The square duct of validate_square_duct, shared with the accuracy-cost benchmark
// (validation/bench/accuracy.cpp): a body force along x in a duct of H x H cells with
// half-way bounce-back walls on y and z (the walls half a cell outside the end nodes),
// periodic along x with one cell (the flow is invariant along it), started at rest and run
// until the u_x profile along z at y = H/2 changes by less than the criterion's tolerance.
// Error: relative L2 of u_x over the cross-section against the series of duct_exact.hpp.
#include "channel.hpp"
#include "duct_exact.hpp"
#include "poiseuille_case.hpp"
#include "summary.hpp"

namespace biofsi::validation::square_duct {

struct Result {
  double error;
  double seconds;
  long steps;
  long cells;
};

inline Result run(lbm::Collision model, int H, double tau, double u_centre, bool magic,
                  const poiseuille::SteadyCriterion& stop) {
  flow::FluidSetup s;
  s.extent = {1, H, H};
  s.collision = model;
  s.forcing = lbm::Forcing::uniform;
  s.params.tau = tau;
  s.params.mrt_magic = magic;
  const double nu = biofsi::lattice::viscosity_of_tau(tau);
  const double f = u_centre * nu / (centre_factor() * H * H);
  s.params.force = {f, 0, 0};
  bounce_back_plates(s);
  s.faces[int(boundary::Face::ymin)].type = boundary::Type::bounce_back;
  s.faces[int(boundary::Face::ymax)].type = boundary::Type::bounce_back;
  const Stopwatch clock;
  flow::Fluid fluid(s);
  fluid.initialize_uniform(1.0, {0, 0, 0});
  const long steps = run_to_steady(fluid, 0, H / 2, stop.tolerance, stop.max_steps, stop.check_every);
  double num = 0, den = 0;
  for (int y = 0; y < H; ++y)
    for (int z = 0; z < H; ++z) {
      const double e = exact_velocity(y + 0.5, z + 0.5, H, f / nu);
      const double d = fluid.moments(0, y, z).u[0] - e;
      num += d * d;
      den += e * e;
    }
  return {std::sqrt(num / den), clock.seconds(), steps, long(H) * H};
}

}  // namespace biofsi::validation::square_duct
