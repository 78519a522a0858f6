#pragma once
// Helpers shared by the channel-type validation cases: a flow invariant along
// x and y, walls (or on-node conditions) across z.
#include <cmath>
#include <functional>
#include <vector>

#include "flow/fluid.hpp"

namespace biofsi::validation {

// Half-way bounce-back plates across z (the walls of every channel case).
inline void bounce_back_plates(flow::FluidSetup& s) {
  s.faces[int(boundary::Face::zmin)].type = boundary::Type::bounce_back;
  s.faces[int(boundary::Face::zmax)].type = boundary::Type::bounce_back;
}

// Steps until the u_x profile at (x, y) changes by less than `tolerance`
// (max relative change over `check_every` steps) or `max_steps` is reached.
// Returns the number of steps taken.
inline long run_to_steady(flow::Fluid& fluid, int x, int y, double tolerance, long max_steps, long check_every = 500) {
  const int nz = fluid.extent().nz;
  auto profile = [&] {
    std::vector<double> u(nz);
    for (int z = 0; z < nz; ++z) u[z] = fluid.moments(x, y, z).u[0];
    return u;
  };
  std::vector<double> previous = profile();
  while (fluid.time() < max_steps) {
    for (long k = 0; k < check_every; ++k) fluid.step();
    const auto now = profile();
    double change = 0, scale = 0;
    for (int z = 0; z < nz; ++z) {
      change = std::max(change, std::abs(now[z] - previous[z]));
      scale = std::max(scale, std::abs(now[z]));
    }
    if (!(scale > 0) || !std::isfinite(change)) break;
    if (change / scale < tolerance) break;
    previous = now;
  }
  return fluid.time();
}

// Relative L2 error of the u_x profile along z against an exact profile.
inline double relative_l2(const flow::Fluid& fluid, int x, int y, const std::function<double(int)>& exact) {
  double num = 0, den = 0;
  for (int z = 0; z < fluid.extent().nz; ++z) {
    const double d = fluid.moments(x, y, z).u[0] - exact(z);
    num += d * d;
    den += exact(z) * exact(z);
  }
  return std::sqrt(num / den);
}

}  // namespace biofsi::validation
