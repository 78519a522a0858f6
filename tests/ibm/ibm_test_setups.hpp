#pragma once
// Small fluids and point sets shared by the IB tests.
#include <cmath>
#include <random>

#include <Eigen/Core>

#include "flow/fluid.hpp"
#include "ibm/points.hpp"

namespace biofsi::ibm::testing {

// A fluid with a force field; x periodic, y periodic or walled, z walled.
inline flow::Fluid small_fluid(lbm::Extent e, bool y_periodic = true, bool z_periodic = false) {
  flow::FluidSetup s;
  s.extent = e;
  s.collision = lbm::Collision::bgk;
  s.forcing = lbm::Forcing::field;
  s.params.tau = 0.8;
  if (!y_periodic) s.faces[2].type = s.faces[3].type = boundary::Type::bounce_back;
  if (!z_periodic) s.faces[4].type = s.faces[5].type = boundary::Type::bounce_back;
  flow::Fluid f(s);
  f.initialize_uniform(1.0, {0, 0, 0});
  return f;
}

// n random points inside [lo, hi] per axis with random volumes and forces.
inline LagrangianPoints random_points(int n, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, unsigned seed,
                                      double h = 1.0) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::Matrix3Xd X(3, n);
  Eigen::VectorXd dV(n);
  for (int p = 0; p < n; ++p) {
    for (int a = 0; a < 3; ++a) X(a, p) = lo[a] + (hi[a] - lo[a]) * u(gen);
    dV[p] = 0.2 + u(gen);
  }
  LagrangianPoints pts("random", X, dV, h);
  for (int p = 0; p < n; ++p)
    for (int a = 0; a < 3; ++a) pts.force(a, p) = u(gen) - 0.5;
  return pts;
}

}  // namespace biofsi::ibm::testing
