// Validation: a flexible rope pendulum swings under gravity (thesis 3.2, Fig. 3.2).
//
// 1. K_b = 0, theta = 0.01 (Fig. 3.2c): the tip x-displacement of the filament solver
//    (section 2.2: eq. 52-54 tension, SSP-RK3 eq. 55-60, hinged top, free tip) against
//    the Bessel series of eq. 96 with its time factor restored (INTERPRETATIONS.md:
//    Pendulum: eq. 96 time factor), over 2.2 periods, for a
//    series of N_b. Error = max_t |x_num - x_an| / (theta L).
//    Convergence threshold. The exact tip signal has kinks: released straight, the rope
//    falls freely (x_tip = theta L (1 - g t^2 / 2L)) until the signal of the fixed pivot
//    arrives at t = 2 sqrt(L/g), and the wave speed sqrt(g (L - s)) vanishes at the tip,
//    so the uniform grid is coarse there in travel time (the tip segment takes
//    2 sqrt(ds/g) to cross). A second-order dispersive scheme smears a derivative jump
//    into a train whose max-norm error falls like ds^(2/3): the modes of a kink decay
//    like k^-2 and those with phase error O(1) after a time t start at
//    k* ~ (t ds^2)^(-1/3), leaving sum_{k > k*} k^-2 ~ ds^(2/3). The order row therefore
//    asks for >= 0.6 (2/3 less a margin); the measured order is ~0.73-0.75.
//    Time step: advance() sub-cycles at 0.9x the limit set by K_s = 1e5, so the RK3 error
//    is negligible; the time-step and K_s sensitivity rows show it.
// 2. K_b = 1e-3, theta = 0.15 pi (Fig. 3.2b): one cycle of the large swing, profiles to
//    <out>/pendulum_swing.csv; checked for the thesis's inextensibility criterion
//    (stretch < 0.5 %) and energy conservation.
// Both start from the straight line at rest, axially pre-stretched to the static tension
// rho g cos(theta) (L - s): an unstretched release rings axially and compresses the nearly
// tensionless tip segments, which a K_b = 0 rope cannot resist (it buckles at grid scale,
// seen at N_b = 1024).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "csv_reader.hpp"

#include "pendulum_case.hpp"
#include "structure/filament.hpp"
#include "structure/hanging_chain.hpp"
#include "summary.hpp"

namespace {

namespace pc = biofsi::validation::pendulum;
using biofsi::structure::BaseCondition;
using biofsi::structure::Filament;
using biofsi::structure::FilamentParameters;
using biofsi::structure::HangingChainSeries;
using biofsi::validation::Stopwatch;
using biofsi::validation::Summary;

FilamentParameters rope(int segments, double bending, double stretching, double safety) {
  FilamentParameters p;
  p.length = pc::length;
  p.segments = segments;
  p.bending = bending;
  p.stretching = stretching;
  p.excess_linear_density = pc::density;
  p.base = BaseCondition::Hinged;
  p.base_normal = -Eigen::Vector3d::UnitZ();  // hanging down
  p.reference_direction = Eigen::Vector3d::UnitX();
  p.substep_safety = safety;
  return p;
}

Filament released(const FilamentParameters& p, double theta) {
  const Eigen::Vector3d direction(std::sin(theta), 0.0, -std::cos(theta));
  Filament f(p,
             biofsi::structure::prestretched_configuration(p, direction, pc::density * pc::gravity * std::cos(theta)));
  f.set_uniform_external_force_density(Eigen::Vector3d(0.0, 0.0, -pc::density * pc::gravity));
  return f;
}

struct TipRun {
  int segments = 0;
  std::vector<double> x;  // tip x at the sample times
  double error = 0.0;     // max |x - x_an| / (theta L)
  double max_stretch = 0.0;
  double seconds = 0.0;
};

TipRun small_swing(int segments, double stretching, double safety, const std::vector<double>& times,
                   const std::vector<double>& analytic) {
  Stopwatch clock;
  TipRun run;
  run.segments = segments;
  Filament f = released(rope(segments, 0.0, stretching, safety), pc::small_angle);
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (k > 0) f.advance(times[k] - times[k - 1]);
    const double x = f.positions()(0, segments);
    run.x.push_back(x);
    run.error = std::max(run.error, std::abs(x - analytic[k]));
    run.max_stretch = std::max(run.max_stretch, f.diagnostics().max_stretch);
  }
  run.error /= pc::small_angle * pc::length;
  run.seconds = clock.seconds();
  return run;
}

void write_tip_csv(const std::string& path, const std::vector<double>& times, const std::vector<double>& analytic,
                   const std::vector<TipRun>& runs) {
  std::ofstream csv(path);
  csv << "t,analytic";
  for (const auto& r : runs) csv << ",N_b=" << r.segments;
  csv << '\n';
  char buf[32];
  for (std::size_t k = 0; k < times.size(); ++k) {
    csv << times[k];
    std::snprintf(buf, sizeof buf, ",%.9e", analytic[k]);
    csv << buf;
    for (const auto& r : runs) {
      std::snprintf(buf, sizeof buf, ",%.9e", r.x[k]);
      csv << buf;
    }
    csv << '\n';
  }
}

// The committed reference file must hold the series this build computes.
double reference_file_deviation(const std::vector<double>& times, const std::vector<double>& analytic) {
  const std::string path = std::string(BIOFSI_SOURCE_DIR) + "/reference-data/pendulum_tip_series.csv";
  io::CSVReader<2, io::trim_chars<' '>, io::no_quote_escape<','>, io::throw_on_overflow,
                io::single_line_comment<'#'>>
      in(path);  // the '# source: ...' line is a comment
  in.read_header(io::ignore_extra_column, "t", "x_tip");
  double t = 0.0, x = 0.0, deviation = 0.0;
  std::size_t k = 0;
  while (in.read_row(t, x)) {
    if (k >= times.size() || std::abs(t - times[k]) > 1e-9) return INFINITY;
    deviation = std::max(deviation, std::abs(x - analytic[k]));
    ++k;
  }
  return k == times.size() ? deviation / (pc::small_angle * pc::length) : INFINITY;
}

void compare_with_series(Summary& summary) {
  const HangingChainSeries series(pc::length, pc::gravity, pc::small_angle);
  const std::vector<double> times = pc::sample_times(series.first_period());
  std::vector<double> analytic;
  for (double t : times) analytic.push_back(series.tip_displacement(t));
  summary.info_row("series terms (eq. 96, to 1e-12 theta L)", static_cast<double>(series.terms()));
  summary.info_row("stretching K_s", pc::stretching);
  summary.error_row("reference-data file vs series (max dev/amplitude)", reference_file_deviation(times, analytic), 0.0,
                    reference_file_deviation(times, analytic), 1e-9);

  const std::vector<int> resolutions =
      summary.quick() ? std::vector<int>{128, 256, 512} : std::vector<int>{64, 128, 256, 512, 1024};
  std::vector<TipRun> runs;
  std::vector<double> h, errors;
  for (int n : resolutions) {
    runs.push_back(small_swing(n, pc::stretching, 0.9, times, analytic));
    const auto& r = runs.back();
    h.push_back(pc::length / n);
    errors.push_back(r.error);
    const std::string tag = " N_b=" + std::to_string(n);
    if (n == resolutions.back())
      summary.error_row("tip x max error/amplitude" + tag, r.error, 0.0, r.error, 0.02, r.seconds);
    else
      summary.info_row("tip x max error/amplitude" + tag, r.error, r.seconds);
    summary.error_row("max stretch ratio" + tag, r.max_stretch, 0.0, r.max_stretch, 5e-3);
  }
  summary.order_row("tip x error order in ds (kinked signal, >= 0.6)", biofsi::validation::observed_order(h, errors),
                    0.6);

  // The spatial error must dominate: halving the sub-step or a 10x stiffer rope changes
  // the tip history far less than the error at that resolution.
  const TipRun& base = runs.front();
  auto change = [&](const TipRun& other) {
    double d = 0.0;
    for (std::size_t k = 0; k < times.size(); ++k) d = std::max(d, std::abs(other.x[k] - base.x[k]));
    return d / (pc::small_angle * pc::length) / base.error;
  };
  const std::string tag = " N_b=" + std::to_string(base.segments);
  const TipRun half_dt = small_swing(base.segments, pc::stretching, 0.45, times, analytic);
  summary.error_row("change/error with half the sub-step" + tag, change(half_dt), 0.0, change(half_dt), 0.05,
                    half_dt.seconds);
  const TipRun stiff = small_swing(base.segments, 10 * pc::stretching, 0.9, times, analytic);
  summary.error_row("change/error with K_s x10" + tag, change(stiff), 0.0, change(stiff), 0.1, stiff.seconds);

  write_tip_csv((std::filesystem::path(summary.options().out_dir) / "pendulum_tip.csv").string(), times, analytic,
                runs);
}

// One cycle of the K_b = 1e-3, 0.15 pi swing: the cycle ends at the second turning point
// of the centre of mass (the tip itself wiggles with the higher modes).
void large_swing(Summary& summary) {
  Stopwatch clock;
  Filament f = released(rope(pc::swing_segments, pc::swing_bending, pc::stretching, 0.9), pc::swing_angle);
  auto energy = [](const Filament& g) {
    const auto d = g.diagnostics();
    return d.kinetic_energy + d.elastic_energy() + g.constant_force_potential();
  };
  auto centre_velocity = [](const Filament& g) { return g.velocities().row(0).mean(); };
  const double e0 = energy(f);
  std::ofstream csv(std::filesystem::path(summary.options().out_dir) / "pendulum_swing.csv");
  csv << "t,point,s,x,z\n";
  auto snapshot = [&] {
    for (Eigen::Index i = 0; i < f.points(); ++i)
      csv << f.time() << ',' << i << ',' << i * f.ds() << ',' << f.positions()(0, i) << ',' << f.positions()(2, i)
          << '\n';
  };
  snapshot();
  double drift = 0.0, stretch = 0.0, next_snapshot = pc::snapshot_interval;
  int turning_points = 0;
  double previous = 0.0;
  while (turning_points < 2 && f.time() < 5.0) {
    f.advance(pc::sample_interval);
    const double v = centre_velocity(f);
    if (previous != 0.0 && v * previous < 0.0) ++turning_points;
    previous = v;
    drift = std::max(drift, std::abs(energy(f) - e0));
    stretch = std::max(stretch, f.diagnostics().max_stretch);
    if (f.time() >= next_snapshot - 1e-9 || turning_points == 2) {
      snapshot();
      next_snapshot += pc::snapshot_interval;
    }
  }
  const double scale = pc::density * pc::gravity * pc::length * pc::length;
  summary.info_row("swing 0.15pi cycle period [s]", f.time(), clock.seconds());
  summary.info_row("swing period / linear first period", f.time() / (5.2255 * std::sqrt(pc::length / pc::gravity)));
  summary.error_row("swing max stretch ratio", stretch, 0.0, stretch, 5e-3);
  summary.error_row("swing energy drift / (rho g L^2)", drift / scale, 0.0, drift / scale, 1e-5);
}

}  // namespace

int main(int argc, char** argv) {
  Summary summary("pendulum", biofsi::validation::parse_options(argc, argv));
  std::filesystem::create_directories(summary.options().out_dir);
  compare_with_series(summary);
  large_swing(summary);
  return summary.finish();
}
