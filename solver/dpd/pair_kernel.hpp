#pragma once
// The hot loop: F_i = sum_j F_ij (eq. 77-81) for every particle with a neighbour list.
#include <cstdint>

#include "dpd/neighbour_list.hpp"
#include "dpd/pair_force.hpp"

namespace biofsi::dpd {

// Everything the pair loop reads, as raw pointers: the loop itself sees no std::function,
// no virtual call and allocates nothing.
struct PairLoopInput {
  std::size_t n;
  const double *x, *y, *z, *vx, *vy, *vz;  // positions, predicted velocities
  const int* type;
  const std::uint32_t* id;
  const PairCoefficients* coefficients;  // [type_i * types + type_j]
  int types;
  double Lx, Ly, Lz, ix, iy, iz;  // box lengths and inverse periods (0: not periodic)
  double rc, inverse_rc;
  std::uint64_t key;  // step_key(seed, step)
};

// Writes the pair force on every particle into fx, fy, fz (0 for particles without a list),
// OpenMP parallel over particles, specialised for s = 1/2, s = 2 and general s.
void pair_force_loop(const PairLoopInput& in, const NeighbourList& list, double weight_exponent, double* fx, double* fy,
                     double* fz);

}  // namespace biofsi::dpd
