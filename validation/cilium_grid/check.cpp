// Validation: grid independence of the coupled cilium (thesis 3.4, Fig. 3.4b).
//
// One cilium (Table 4.1, base spring and linear density as in
// solver/cilium/parameters.hpp), initially vertical, in the steady flow of
// the channel of chapter 4 (box L_d = 2L, W_d = 0.8L, H_d = D/2 = 2L; periodic
// x/y, bounce-back bottom, symmetry top) driven by the steady pressure
// gradient A = 8 rho u0 nu / D^2, Re = u0 D / nu = 0.02 (u0 = the maximal
// upstream velocity). Grid unit (INTERPRETATIONS.md: Cilium: grid unit of the grid study):
// dx = L / N, N cells per cilium
// length; the thesis's dx = 1/40, 1/60, 1/90 read in units of L are N = 40,
// 60, 90. As in the thesis, dt/dx is kept fixed (tau - 1/2 grows like N) and
// ds = dx. The thesis rule h = max(radius, dx) keeps the delta width at the radius
// only from N = 60 on; below it h = dx, so every coarser grid has a different, thicker
// diffuse cilium (drag ~ 1/ln(L/h)): a series of different problems, not a convergence
// series (the thesis-rule rows of the full run, `make validate`: delta/L = 0.1103 (N = 10, where
// h = dx = L/10 too), 0.1114, 0.1121, 0.1129 at N = 15, 20, 30: it grows as h shrinks). The checked series therefore
// holds h fixed in L, h = L/10 (1, 1.5, 2, 3 cells at N = 10, 15, 20, 30; Resolution::min_delta_width), the diffuse
// cilium the coarsest grid can carry, so that each grid discretises the same problem; the full run adds the thesis rule
// on the finer grids and reports how far the width moves delta.
//
// Two parts.
// 1. The transient: the cilium relaxes to its equilibrium on the time scale
//    zeta L^3 / (k L) ~ 1e-2 s, 100-170 viscous times H^2/nu (1.2e-4 s), i.e. 1e6-1e7 fluid
//    steps per grid, so the deflection delta(t) is compared over a fixed window of physical
//    time (the transient of Fig. 3.4b), with how far from equilibrium the window ends
//    (d delta / dt at its end): delta(t_end)/L, its relative change between successive
//    grids, the Richardson-extrapolated value from the last three grids with the observed
//    order.
// 2. The equilibrium (the profile and tip deflection of Fig. 3.4b) by the steady coupled
//    solve of cilium/equilibrium.hpp (the cilium held still while the flow settles, its
//    static shape under that load, repeated: 9-10 viscous times instead of more than 1000), with
//    the same per-grid rows. Checked against something it did not produce: the coupled
//    time-stepping started from the equilibrium must stay there: the tip drifts by less
//    than 1e-6 L in one viscous time. Near it the transient relaxes with a time of ~170
//    viscous times (N = 10: 1.3e-4 L per viscous time at 0.879 L, 400 viscous times in), so
//    this holds delta_eq within ~2e-4 L of the time-stepping's limit (measured drift: 8e-9 L);
//    validate_cilium_equilibrium time-steps the vertical cilium towards it (1500 viscous times).
// The tip series, the transient's final profiles and the equilibrium profiles go to
// <out>/cilium_grid_tip.csv, cilium_grid_profile.csv and cilium_grid_equilibrium.csv
// (paper-figures/chapter3.py draws Fig. 3.4b).
//   quick: transient N = 10, 15, 20 over 1 viscous time, equilibrium N = 10;
//   full:  transient N = 10, 15, 20, 30 over 8, equilibrium N = 10, 15, 20, 30; and the
//          thesis rule h = max(radius, dx) = dx: transient N = 15, 20, 30, equilibrium 15, 20.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cilium/channel.hpp"
#include "cilium/equilibrium.hpp"
#include "grid_scene.hpp"
#include "io/csv_writer.hpp"
#include "summary.hpp"

namespace {

using biofsi::cilium::CiliumChannel;
using biofsi::cilium::PhysicalParameters;
using biofsi::cilium::Resolution;
using biofsi::validation::Stopwatch;
using biofsi::validation::Summary;

using namespace biofsi::validation::grid_scene;

struct GridRun {
  int n = 0;
  double h = 1;  // delta width, cells
  double tau = 0, seconds = 0, ib_fraction = 0;
  long steps = 0, cells = 0;
  std::vector<double> t, deflection;     // t in viscous times, delta / L
  Eigen::Matrix3Xd profile;              // final positions / L, base at the origin
  double max_stretch = 0, end_rate = 0;  // end_rate: d(delta/L)/d(t/t_v) over the last 10 %
  // delta/L at exactly the window's end: the last sample is up to one step past it, which at
  // end_rate is ~1e-4 of delta, the size of the grid-to-grid change with h fixed.
  double at_window = 0;
};

Eigen::Matrix3Xd profile_over_length(const CiliumChannel& channel, int n) {
  const auto& x = channel.filament().positions();
  return (x.colwise() - x.col(0)) / double(n);
}

GridRun run_grid(int n, double viscous_times, int samples, double min_delta_width) {
  const Resolution r = grid(n, min_delta_width);
  CiliumChannel channel(steady_flow(), r);
  GridRun g;
  g.n = n;
  g.h = channel.setup().h;
  g.tau = r.tau;
  g.cells = channel.setup().extent.cells();
  g.steps = steps_of(channel, viscous_times);
  const long every = std::max(1L, g.steps / samples);
  const Stopwatch clock;
  for (long done = 0; done < g.steps;) {
    const long chunk = std::min(every, g.steps - done);
    channel.steps(chunk);
    done += chunk;
    const auto d = channel.filament().diagnostics();
    g.t.push_back(channel.phase_time());
    g.deflection.push_back(d.tip_deflection_signed / n);
    g.max_stretch = std::max(g.max_stretch, d.max_stretch);
  }
  g.seconds = clock.seconds();
  const auto& timing = channel.coupling().timing();
  g.ib_fraction = timing.ib_seconds / timing.fluid_seconds;
  g.profile = profile_over_length(channel, n);
  const std::size_t k = g.t.size() - 1, k0 = std::size_t(0.9 * double(k));
  g.end_rate = (g.deflection[k] - g.deflection[k0]) / (g.t[k] - g.t[k0]);
  g.at_window = g.deflection[k] - g.end_rate * (g.t[k] - viscous_times);
  std::printf("  N = %2d  h = %.2f cells  tau = %.3f  %ld cells x %ld steps: delta/L = %.5f at t = %.2f t_v, "
              "d(delta/L)/d(t/t_v) = %.2e, max stretch %.2e, IB/fluid time %.2f, %.1f s\n",
              n, g.h, g.tau, g.cells, g.steps, g.at_window, viscous_times, g.end_rate, g.max_stretch, g.ib_fraction,
              g.seconds);
  std::fflush(stdout);
  return g;
}

struct EquilibriumRun {
  int n = 0;
  double deflection = 0;               // delta / L
  double seconds = 0, fluid_time = 0;  // viscous times
  int iterations = 0;
  bool converged = false;
  double drift = 0;  // |delta(t + drift_window) - delta| / L of the coupled time-stepping from it
  Eigen::Matrix3Xd profile;
};

// A profile (in L, base at the origin, points at s = j / N_coarse) resampled at the n + 1
// points s = i / n of a finer grid, in its cells: linear in s, so each segment is ds to
// O(ds^2 curvature^2), which the first static solve removes.
Eigen::Matrix3Xd resampled(const Eigen::Matrix3Xd& profile, int n, const Eigen::Vector3d& base) {
  const Eigen::Index coarse = profile.cols() - 1;
  Eigen::Matrix3Xd x(3, n + 1);
  for (int i = 0; i <= n; ++i) {
    const double j = double(i) * double(coarse) / n;
    const Eigen::Index j0 = std::min<Eigen::Index>(Eigen::Index(j), coarse - 1);
    const double w = j - double(j0);
    x.col(i) = base + n * ((1 - w) * profile.col(j0) + w * profile.col(j0 + 1));
  }
  return x;
}

// start: the equilibrium profile of a coarser grid to begin from (grid sequencing: 5
// iterations at N = 15, 20, 30 against 8 from the vertical cilium; the flow's spin-up, ~2.5
// viscous times, is not saved), or empty.
EquilibriumRun run_equilibrium(int n, double min_delta_width, double drift_window, const Eigen::Matrix3Xd& start,
                               bool progress) {
  CiliumChannel channel(steady_flow(), grid(n, min_delta_width));
  const Stopwatch clock;
  if (start.cols() > 0) channel.place_cilium(resampled(start, n, channel.filament().parameters().base_position));
  biofsi::cilium::EquilibriumOptions options;
  options.progress = progress;  // a line per iteration on stderr (N = 30: 856 s in all)
  const auto solved = biofsi::cilium::solve_equilibrium(channel, options);
  EquilibriumRun e;
  e.n = n;
  e.seconds = clock.seconds();
  e.fluid_time = solved.fluid_time;
  e.iterations = int(solved.history.size());
  e.converged = solved.converged;
  e.deflection = signed_tip_deflection(channel, n);
  e.profile = profile_over_length(channel, n);
  channel.steps(steps_of(channel, drift_window));
  e.drift = std::abs(signed_tip_deflection(channel, n) - e.deflection);
  std::printf("  N = %2d equilibrium: delta/L = %.7f after %d iterations, %.2f viscous times, %.1f s; "
              "coupled time-stepping from it: drift %.1e L in %.1f viscous times\n",
              n, e.deflection, e.iterations, e.fluid_time, e.seconds, e.drift, drift_window);
  std::fflush(stdout);
  return e;
}

// delta(h) = delta* + C h^p through three grids (any ratios): p by bisection on
// (d1 - d2)/(d2 - d3) = (h1^p - h2^p)/(h2^p - h3^p). NaN when not monotone.
struct Richardson {
  double value = NAN, order = NAN;
};
Richardson richardson(const double h[3], const double d[3]) {
  const double target = (d[0] - d[1]) / (d[1] - d[2]);
  if (!(target > 0)) return {};
  auto ratio = [&](double p) {
    return (std::pow(h[0], p) - std::pow(h[1], p)) / (std::pow(h[1], p) - std::pow(h[2], p));
  };
  double lo = 0.05, hi = 8;
  if ((ratio(lo) - target) * (ratio(hi) - target) > 0) return {};
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((ratio(mid) - target) * (ratio(lo) - target) > 0 ? lo : hi) = mid;
  }
  const double p = 0.5 * (lo + hi);
  const double c = (d[1] - d[2]) / (std::pow(h[1], p) - std::pow(h[2], p));
  return {d[2] - c * std::pow(h[2], p), p};
}

// One profile per run (GridRun or EquilibriumRun: n and profile), as N, s/L, x/L, z/L rows.
template <class Run>
void write_profiles(const std::string& file, const std::vector<Run>& runs) {
  biofsi::io::CsvWriter prof(file, {"N", "s_over_L", "x_over_L", "z_over_L"});
  for (const auto& r : runs)
    for (Eigen::Index i = 0; i < r.profile.cols(); ++i)
      prof.row({double(r.n), double(i) / r.n, r.profile(0, i), r.profile(2, i)});
}

void write_series(const std::string& dir, const std::vector<GridRun>& runs) {
  std::filesystem::create_directories(dir);
  biofsi::io::CsvWriter tip(dir + "/cilium_grid_tip.csv", {"N", "t_viscous", "tip_deflection_over_L"});
  for (const auto& g : runs)
    for (std::size_t k = 0; k < g.t.size(); ++k) tip.row({double(g.n), g.t[k], g.deflection[k]});
  write_profiles(dir + "/cilium_grid_profile.csv", runs);
}

// The rows of one grid series of delta/L: the relative change between successive grids
// (the last one checked), the Richardson-extrapolated value and the observed order of the
// last three grids.
void report_series(Summary& summary, const std::string& what, const std::vector<int>& ns,
                   const std::vector<double>& delta) {
  double largest_change = 0;
  for (std::size_t k = 1; k < ns.size(); ++k) {
    const double change = std::abs(delta[k] - delta[k - 1]) / std::abs(delta[k]);
    largest_change = std::max(largest_change, change);
    const std::string tag = what + " N=" + std::to_string(ns[k - 1]) + "->" + std::to_string(ns[k]);
    // Converging: the change shrinks grid by grid; the last one is the grid-independence number.
    if (k + 1 < ns.size())
      summary.info_row("relative change of " + tag, change);
    else
      summary.error_row("relative change of " + tag, delta[k], delta[k - 1], change, 0.05);
  }
  if (ns.size() < 3) return;
  const std::size_t m = ns.size();
  const double h[3] = {1.0 / ns[m - 3], 1.0 / ns[m - 2], 1.0 / ns[m - 1]};
  const double d[3] = {delta[m - 3], delta[m - 2], delta[m - 1]};
  const Richardson rich = richardson(h, d);
  summary.info_row("Richardson-extrapolated " + what + " / L (last three grids; NaN: not monotone)", rich.value);
  // The differences must shrink (a converging series): order > 0.5 as a loose floor, unless
  // every change is already below 1e-3 of delta: with h fixed the transient's grids agree
  // to ~1e-4 (measured at 1 viscous time: 3.1e-4 then 2.3e-5 at N = 10, 15, 20), where the sign of the change
  // is set by the O(ds^2) filament and tau-dependent terms and an order is not defined.
  if (largest_change < 1e-3) {
    summary.error_row("largest relative change of " + what + " between grids (converged below 1e-3)", largest_change, 0,
                      largest_change, 1e-3);
    summary.info_row("observed order of " + what + " (last three grids; changes below 1e-3)", rich.order);
  } else {
    summary.order_row("observed order of " + what + " (last three grids)", rich.order, 0.5);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Summary summary("cilium_grid", biofsi::validation::parse_options(argc, argv));
  const std::vector<int> grids = summary.quick() ? std::vector<int>{10, 15, 20} : std::vector<int>{10, 15, 20, 30};
  // quick: 1 viscous time (the three grids 27 s alone; the whole quick case took 80 s in a
  // fresh-clone make test, against 182 s with 2 viscous times).
  const double window = summary.quick() ? 1.0 : 8.0;  // viscous times H^2 / nu
  std::printf("cilium_grid: Re = 0.02 steady channel, %zu grids over %.0f viscous times, h = L/%d\n", grids.size(),
              window, coarsest);
  std::vector<GridRun> runs;
  for (int n : grids) runs.push_back(run_grid(n, window, 400, fixed_delta_width));
  write_series(summary.options().out_dir, runs);

  for (const auto& g : runs) {
    const std::string tag = "N=" + std::to_string(g.n) + " h=L/10";
    summary.info_row("tip deflection delta/L at t_end " + tag, g.at_window, g.seconds);
    summary.error_row("max stretch " + tag + " (thesis keeps < 0.5 %)", g.max_stretch, 0, g.max_stretch, 5e-3);
  }
  std::vector<int> ns;
  std::vector<double> at_window;
  for (const auto& g : runs) {
    ns.push_back(g.n);
    at_window.push_back(g.at_window);
  }
  report_series(summary, "delta(t_end)", ns, at_window);
  summary.info_row("finest grid: d(delta/L)/d(t/t_v) over the last 10 % of the window", runs.back().end_rate);
  summary.info_row("finest grid: IB time / fluid time per step", runs.back().ib_fraction);

  // The equilibrium on each grid, and the coupled time-stepping from it.
  // quick: the coarsest grid only (13 s; N = 15 would add ~75 s to make test).
  const std::vector<int> equilibrium_grids = summary.quick() ? std::vector<int>{10} : grids;
  std::vector<EquilibriumRun> equilibria;
  std::vector<double> delta_eq;
  for (int n : equilibrium_grids) {
    equilibria.push_back(run_equilibrium(n, fixed_delta_width, 1.0,
                                         equilibria.empty() ? Eigen::Matrix3Xd() : equilibria.back().profile,
                                         !summary.quick()));
    const auto& e = equilibria.back();
    delta_eq.push_back(e.deflection);
    const std::string tag = "N=" + std::to_string(n) + " h=L/10";
    summary.info_row("equilibrium tip deflection delta_eq/L " + tag, e.deflection, e.seconds);
    summary.info_row("equilibrium solve: viscous times of flow " + tag, e.fluid_time);
    summary.error_row("equilibrium solve converged (1 = yes) " + tag, e.converged, 1, e.converged ? 0 : 1, 0);
    summary.error_row("coupled time-stepping from the equilibrium: tip drift / L in 1 viscous time " + tag, e.drift, 0,
                      e.drift, 1e-6);
  }
  write_profiles(summary.options().out_dir + "/cilium_grid_equilibrium.csv", equilibria);
  report_series(summary, "delta_eq", equilibrium_grids, delta_eq);

  // Full run: the thesis rule h = max(radius, dx) on the finer grids (h = dx below N = 60:
  // a thinner diffuse cilium on every grid, so not a convergence series of one problem).
  if (!summary.quick())
    for (std::size_t k = 1; k < grids.size(); ++k) {
      const GridRun g = run_grid(grids[k], window, 400, 0.0);
      const std::string tag = "N=" + std::to_string(g.n) + " h=dx (thesis rule)";
      summary.info_row("tip deflection delta/L at t_end " + tag, g.at_window, g.seconds);
      summary.info_row("delta change against h=L/10 " + tag, (g.at_window - runs[k].at_window) / runs[k].at_window);
    }
  // And what the delta width does to the equilibrium (the thinner IB cilium feels less drag,
  // ~1/ln(L/h)): the thesis rule on N = 15 and 20 against h = L/10 on the same grid.
  if (!summary.quick())
    for (std::size_t k = 1; k < 3; ++k) {
      const EquilibriumRun e = run_equilibrium(grids[k], 0.0, 1.0, equilibria[k - 1].profile, true);
      const std::string tag = "N=" + std::to_string(e.n) + " h=dx (thesis rule)";
      summary.info_row("equilibrium tip deflection delta_eq/L " + tag, e.deflection, e.seconds);
      summary.info_row("delta_eq change against h=L/10 " + tag, (e.deflection - delta_eq[k]) / delta_eq[k]);
    }
  return summary.finish();
}
