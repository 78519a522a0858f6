#pragma once
// Vorticity and the Q-criterion of a lattice velocity field (thesis Fig. 4.7-4.9: the
// recirculation around the cilium and its vortical structures). With the velocity gradient
// G = grad u split into its symmetric part S (strain rate) and antisymmetric part W (spin),
//   omega = curl u,   Q = (|W|^2 - |S|^2) / 2 = -(1/2) G_ij G_ji
// (Hunt, Wray & Moin 1988): Q > 0 where rotation dominates strain, the usual vortex marker.
// The gradient is the second-order central difference, wrapped across periodic axes and
// one-sided (second order, -3 u0 + 4 u1 - u2) at the first and last node of the others.
// Lattice units: spacing 1, so omega is in 1/step and Q in 1/step^2.
#include <array>
#include <vector>

#include "flow/fluid.hpp"

namespace biofsi::analysis {

// Node (x, y, z) at index x + nx (y + ny z), the order of io::write_vti.
struct GridVelocity {
  std::array<int, 3> nodes{1, 1, 1};
  std::array<bool, 3> periodic{true, true, true};
  std::array<std::vector<double>, 3> u;  // ux, uy, uz
};

struct VortexFields {
  std::array<std::vector<double>, 3> vorticity;
  std::vector<double> q;
};

// The velocity with the half-force correction (Fluid::moments); an axis is periodic when
// both its faces are.
GridVelocity grid_velocity(const flow::Fluid& fluid);

// Throws std::invalid_argument for fewer than 3 nodes along a non-periodic axis or arrays
// whose size is not the node count.
VortexFields vortex_fields(const GridVelocity& velocity);

}  // namespace biofsi::analysis
