// Validation: the steady coupled solve of the cilium (cilium/equilibrium.hpp) against the
// coupled time-stepping it stands in for, on the grid study's scene (thesis 3.4,
// cilium_grid/grid_scene.hpp) at N = 10, h = L/10.
//   quick: the equilibrium attracts: the equilibrium profile turned 0.05 rad back towards
//          the wall normal (a rigid rotation about the base: lengths kept) and time-stepped
//          for 20 viscous times comes back towards delta_eq, without overshooting it.
//   full:  time-stepping from the vertical cilium over 1500 viscous times (1254 s on one
//          core in `make validate`): the tip approaches delta_eq from below (never above
//          it), and the Aitken extrapolation of delta(700), delta(1100), delta(1500) lands
//          within 1e-3 of delta_eq. The approach slows as the cilium flattens (the gap halves every ~80
//          viscous times early on, every ~200 after 1000; measured by the full run: gap 2.1e-3 L
//          at 1000, Aitken over 100-t_v spacings 0.900736 against delta_eq = 0.9007813),
//          which is why the grid study uses the steady solve.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Geometry>

#include "cilium/equilibrium.hpp"
#include "grid_scene.hpp"
#include "summary.hpp"

namespace {

using namespace biofsi::validation::grid_scene;
using biofsi::cilium::CiliumChannel;
using biofsi::validation::Stopwatch;
using biofsi::validation::Summary;

constexpr int n = coarsest;

// Aitken's delta-squared limit of three equally spaced samples of a geometric approach.
double aitken(double a, double b, double c) { return c - (c - b) * (c - b) / ((c - b) - (b - a)); }

void attracts(Summary& summary, CiliumChannel& channel, double delta_eq) {
  const auto& p = channel.filament().parameters();
  const Eigen::AngleAxisd back(-0.05, channel.filament().binormal());  // positive angles turn downstream
  Eigen::Matrix3Xd x = channel.filament().positions();
  for (Eigen::Index i = 1; i < x.cols(); ++i) x.col(i) = p.base_position + back * (x.col(i) - p.base_position);
  channel.place_cilium(x);
  const double start = signed_tip_deflection(channel, n);
  const Stopwatch clock;
  channel.steps(steps_of(channel, 20.0));
  const double end = signed_tip_deflection(channel, n);
  std::printf("  turned back 0.05 rad: delta/L %.7f -> %.7f in 20 viscous times (delta_eq %.7f)\n", start, end,
              delta_eq);
  const double ratio = (delta_eq - end) / (delta_eq - start);
  summary.info_row("turned back 0.05 rad: gap to delta_eq at the start / L", delta_eq - start);
  // Attracted: the gap shrinks (measured 0.717: the rigid turn is mostly the basal spring's
  // fast mode; the slow flattening mode relaxes with ~300 viscous times).
  summary.error_row("turned back: gap after 20 viscous times over the gap at the start (< 0.99: attracted)", ratio, 0,
                    ratio, 0.99, clock.seconds());
  summary.error_row("turned back: overshoot past delta_eq / L", std::max(0.0, end - delta_eq), 0,
                    std::max(0.0, end - delta_eq), 1e-7);
}

void time_stepped(Summary& summary, double delta_eq) {
  CiliumChannel channel(steady_flow(), grid(n, fixed_delta_width));
  const long per_sample = steps_of(channel, 10.0);
  std::vector<double> delta;
  double highest = 0;
  const Stopwatch clock;
  for (int k = 1; k <= 150; ++k) {  // t = 10, 20, ..., 1500 viscous times
    channel.steps(per_sample);
    delta.push_back(signed_tip_deflection(channel, n));
    highest = std::max(highest, delta.back());
    if (k % 10 == 0) {
      std::printf("  time-stepping: t = %4d viscous times, delta/L = %.7f, %.0f s\n", 10 * k, delta.back(),
                  clock.seconds());
      std::fflush(stdout);
    }
  }
  const double limit = aitken(delta[69], delta[109], delta[149]);
  summary.info_row("time-stepped delta/L at t = 1000 viscous times", delta[99]);
  summary.info_row("time-stepped delta/L at t = 1500 viscous times", delta.back(), clock.seconds());
  summary.error_row("time-stepping: highest delta/L above delta_eq (approach from below)",
                    std::max(0.0, highest - delta_eq), 0, std::max(0.0, highest - delta_eq), 1e-7);
  summary.error_row("Aitken limit of delta(700, 1100, 1500) against delta_eq (relative)", limit, delta_eq,
                    std::abs(limit - delta_eq) / delta_eq, 1e-3);
}

}  // namespace

int main(int argc, char** argv) {
  Summary summary("cilium_equilibrium", biofsi::validation::parse_options(argc, argv));
  CiliumChannel channel(steady_flow(), grid(n, fixed_delta_width));
  const Stopwatch clock;
  const auto solved = biofsi::cilium::solve_equilibrium(channel);
  const double delta_eq = signed_tip_deflection(channel, n);
  std::printf(
      "cilium_equilibrium: N = %d, h = L/%d: delta_eq/L = %.7f after %zu iterations, %.2f viscous times, %.1f s\n", n,
      coarsest, delta_eq, solved.history.size(), solved.fluid_time, clock.seconds());
  summary.info_row("steady solve: delta_eq/L", delta_eq, clock.seconds());
  summary.error_row("steady solve converged (1 = yes)", solved.converged, 1, solved.converged ? 0 : 1, 0);
  attracts(summary, channel, delta_eq);
  if (!summary.quick()) time_stepped(summary, delta_eq);
  return summary.finish();
}
