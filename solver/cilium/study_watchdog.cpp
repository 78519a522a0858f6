#include "cilium/study_watchdog.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

namespace biofsi::cilium {

namespace {

// The first point (by index) that breaks a limit, as "point i: <what>", or "".
std::string first_violation(const structure::Filament& f, const CiliumLimits& limits) {
  const auto& x = f.positions();
  const auto& u = f.velocities();
  for (Eigen::Index i = 1; i < f.points(); ++i) {
    const double stretch = (x.col(i) - x.col(i - 1)).norm() / f.ds() - 1;
    if (std::abs(stretch) > limits.stretch)
      return fmt::format("point {}: segment stretched by {:.3g} of its rest length (limit {:g})", i, stretch,
                         limits.stretch);
    if (u.col(i).norm() > limits.cells_per_step)
      return fmt::format("point {}: moves {:.3g} cells per step (limit {:g})", i, u.col(i).norm(),
                         limits.cells_per_step);
    if (x(2, i) < -0.5) return fmt::format("point {}: through the bottom wall (z = {:.3g} cells < -0.5)", i, x(2, i));
  }
  return "";
}

}  // namespace

void throw_unstable(const CiliumChannel& channel, const std::string& what) {
  const auto& s = channel.setup();
  throw CiliumUnstable(fmt::format("cilium unstable at step {} (t/T = {:.4g}): {}; tau = {:g}, peak lattice velocity "
                                   "{:.3g}, {} cells per length: lower flow.reynolds_peak, raise "
                                   "resolution.cells_per_length, or stiffen the cilium (cilium.* keys)",
                                   channel.step_count(), channel.phase_time(), what, s.units.tau(), s.peak_velocity,
                                   s.filament.length));
}

void check_cilium(const CiliumChannel& channel, const CiliumLimits& limits) {
  const std::string what = first_violation(channel.filament(), limits);
  if (!what.empty()) throw_unstable(channel, what);
}

}  // namespace biofsi::cilium
