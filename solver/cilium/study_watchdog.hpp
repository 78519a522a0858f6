#pragma once
// What stops a cilium study that went unstable, after every step (study_loop.cpp): the signs an
// unstable coupled step shows first, checked on the filament's points only (O(points), nothing
// against the fluid step), before the fluid's own check (flow::Fluid::find_instability, at every
// sample) sees the damage:
//   - (inside the step, thrown there as structure::FilamentUnstable and reworded by
//     throw_unstable) a non-finite filament, or a non-finite fluid velocity at a point;
//   - a segment stretched past `stretch` of its rest length ds (the filament is inextensible:
//     K_s holds the segments to a small fraction of that in every archived run);
//   - a point moving more than `cells_per_step` cells in one fluid step (the 4-point delta and
//     the explicit coupling resolve motions far below a cell per step: the baseline's tip moves
//     ~1e-3 cells per step);
//   - a point through the bottom wall (z < -1/2, the half-way bounce-back plane), where the
//     delta support has no fluid.
// Each throws CiliumUnstable naming the step, t/T, the point, the quantity, its limit and the
// keys to change; the run stops unstable (exit 3) and keeps what it wrote.
#include <stdexcept>

#include "cilium/channel.hpp"

namespace biofsi::cilium {

class CiliumUnstable : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct CiliumLimits {
  double stretch = 0.1;         // |segment / ds - 1|
  double cells_per_step = 0.5;  // |U| of a point, lattice units
};

// Requires channel.has_cilium().
void check_cilium(const CiliumChannel& channel, const CiliumLimits& limits = {});

// `what` (an instability found inside a step: structure::FilamentUnstable) with the step, t/T
// and the keys to change, as check_cilium says its own.
[[noreturn]] void throw_unstable(const CiliumChannel& channel, const std::string& what);

}  // namespace biofsi::cilium
