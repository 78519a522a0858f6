// The chapter-6 cell in its fluid (solver/ctc): checks that need no thesis figure.
//
// (1) A relaxed cell at rest (f = 0): the membrane holds its reference area and volume
//     (drift bounds 0.5 %: the global area and volume moduli of Table 6.1, K = 7.83e5, allow
//     thermal fluctuations of relative size sqrt(kBT/(K A)) ~ 1e-4), no plasma or cytoplasm
//     particle crosses it (leaks = 0, exactly), and the fluid's kinetic temperature is k_BT
//     (2 %: the integrator's O(dt) bias is < 0.5 % at dt = 0.01 and smaller here, the rest is
//     the initial state's relaxation).
// (2) The time step of the quick profile: the first part of the driven transit (from rest,
//     f = 30, up to t_end) at dt = 1e-3 (quick profile), 5e-4 and 2.5e-4 (Table 6.1): the
//     cell's speed, travelled distance and area ratio at t_end against the Table 6.1 run.
//     Tolerance 2 % on speed and distance: the DPD noise and the cell's Brownian motion give
//     run-to-run differences of this order at these cell sizes (the dt runs use different
//     random streams); a dt error of the integrator shows as a systematic trend in dt.
// Quick: a small straight vessel (D = 8, d_c = 5, level 3); full: the thesis's curved vessel
// and cell (D = 14, d_c = 9, level 4), the transit's first time unit.
#include <cmath>
#include <cstdio>
#include <vector>

#include "ctc/system.hpp"
#include "dpd/diagnostics.hpp"
#include "summary.hpp"

using namespace biofsi::ctc;
namespace bv = biofsi::validation;

namespace {

CtcParameters case_for(bool quick) {
  CtcParameters p = quick ? small_straight_case() : CtcParameters{};
  p.run.equilibration_steps = 300;
  return p;
}

struct Drift {
  double area = 0, volume = 0;
  int leaks = 0;
  double temperature = 0;
};

Drift relaxed_cell(CtcParameters p, double duration) {
  p.fluid.force_density = 0.0;
  p.fluid.dt = 1e-3;
  CtcSystem system(p);
  const CellState start = system.cell_state();
  Drift d;
  const long steps = std::lround(duration / p.fluid.dt), every = steps / 10;
  for (long n = 1; n <= steps; ++n) {
    system.step();
    if (n % every) continue;
    const CellState s = system.cell_state();
    d.area = std::max(d.area, std::abs(s.area / start.area - 1.0));
    d.volume = std::max(d.volume, std::abs(s.volume / start.volume - 1.0));
    d.leaks = std::max(d.leaks, system.leaks());
  }
  d.temperature = biofsi::dpd::kinetic_temperature(system.fluid().particles(), 1.0);
  return d;
}

struct Transit {
  double speed, travelled, area_ratio, seconds;
};

Transit early_transit(CtcParameters p, double dt, double t_end) {
  bv::Stopwatch clock;
  p.fluid.dt = dt;
  CtcSystem system(p);
  const double area0 = system.cell_state().area;
  const long steps = std::lround(t_end / dt);
  for (long n = 0; n < steps; ++n) system.step();
  const CellState s = system.cell_state();
  return {s.velocity.norm(), s.travelled, s.area / area0, clock.seconds()};
}

}  // namespace

int main(int argc, char** argv) {
  bv::Summary summary("ctc_cell", bv::parse_options(argc, argv));
  const bool quick = summary.quick();
  const CtcParameters base = case_for(quick);

  bv::Stopwatch clock;
  const Drift d = relaxed_cell(base, quick ? 0.5 : 2.0);
  std::printf("relaxed cell: max |A/A0-1| %.3g, max |V/V0-1| %.3g, leaks %d, kBT %.4f (%.1f s)\n", d.area, d.volume,
              d.leaks, d.temperature, clock.seconds());
  summary.error_row("relaxed cell: max |A/A0 - 1|", d.area, 0.0, d.area, 0.005, clock.seconds());
  summary.error_row("relaxed cell: max |V/V0 - 1|", d.volume, 0.0, d.volume, 0.005);
  summary.error_row("relaxed cell: particles across the membrane", d.leaks, 0.0, d.leaks, 0.0);
  summary.error_row("relaxed cell: fluid kBT", d.temperature, 1.0, std::abs(d.temperature - 1.0), 0.02);

  const double t_end = quick ? 0.3 : 1.0;
  const std::vector<double> dts = quick ? std::vector<double>{1e-3, 5e-4} : std::vector<double>{1e-3, 5e-4, 2.5e-4};
  std::vector<Transit> runs;
  for (double dt : dts) {
    runs.push_back(early_transit(base, dt, t_end));
    const Transit& r = runs.back();
    std::printf("dt %.3g: speed %.5f, travelled %.5f, A/A0 %.5f at t = %.2f (%.1f s)\n", dt, r.speed, r.travelled,
                r.area_ratio, t_end, r.seconds);
  }
  const Transit& finest = runs.back();
  for (std::size_t k = 0; k + 1 < runs.size(); ++k) {
    const Transit& r = runs[k];
    char label[96];
    std::snprintf(label, sizeof label, "transit to t=%.1f: speed, dt=%.2g vs dt=%.2g (rel)", t_end, dts[k], dts.back());
    summary.error_row(label, r.speed, finest.speed, std::abs(r.speed / finest.speed - 1.0), 0.02, r.seconds);
    std::snprintf(label, sizeof label, "transit to t=%.1f: travelled, dt=%.2g vs dt=%.2g (rel)", t_end, dts[k],
                  dts.back());
    summary.error_row(label, r.travelled, finest.travelled, std::abs(r.travelled / finest.travelled - 1.0), 0.02);
    std::snprintf(label, sizeof label, "transit to t=%.1f: A/A0, dt=%.2g vs dt=%.2g", t_end, dts[k], dts.back());
    summary.error_row(label, r.area_ratio, finest.area_ratio, std::abs(r.area_ratio - finest.area_ratio), 0.005);
  }
  summary.info_row("transit at the finest dt: wall seconds", finest.seconds, finest.seconds);
  return summary.finish();
}
