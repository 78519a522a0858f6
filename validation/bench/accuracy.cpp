// biofsi_bench_accuracy: biofsi's side of the accuracy-cost benchmark (run.sh step 5;
// the Palabos side is palabos/accuracy.cpp, the same problems in Palabos's API).
// Three problems with exact solutions, each run from rest to the same stop criterion:
//   poiseuille  planar Poiseuille, 1 x 1 x H (poiseuille/poiseuille_case.hpp), relative L2
//               of u_x(z) against eq. 95;
//   duct        the square duct, 1 x H x H (square_duct/duct_case.hpp), relative L2 over
//               the cross-section against the series;
//   womersley   the chapter-4 channel without cilium at Wo = 1.5 (womersley/womersley_case.hpp,
//               N cells per L, a multiple of 5: the box's W_d = 0.8 N cells), error of the WSS first harmonic:
//               hypot(relative amplitude error, phase error in rad), the first-order size of |C_measured / C - 1|.
// Steady problems stop when the profile along z at y = H/2 changes by less than
// --tolerance of its maximum over 0.05 H^2 / nu steps (viscous_time_criterion); the
// Womersley problem runs one period, then samples the next at 32 phases.
// Prints one CSV row per model, tau and size (no header):
//   biofsi,<problem>,<model>,<tau>,<N>,<error>,<wall_seconds>,<cell_updates>,<threads>
// wall_seconds: construction, steps and checks, excluding the error evaluation's output.
// Usage: biofsi_bench_accuracy --problem P [--models bgk,mrt_thesis,mrt_magic]
//          [--taus 0.6,0.9,1.5,3] [--sizes 8,16,32] [--tolerance 1e-9] [--threads T]
//        biofsi_bench_accuracy --problem womersley --describe ...: prints, per tau and N,
//          N,tau,nz,period,drive_amplitude,nu,wss_abs,wss_arg (the lattice Palabos rebuilds).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "accuracy_options.hpp"
#include "duct_case.hpp"
#include "poiseuille_case.hpp"
#include "womersley_case.hpp"

using namespace biofsi;

namespace {

struct Options : bench::Sweep {
  int threads = 1;
  bool describe = false;
};

struct Point {
  double error, seconds;
  long cell_updates;
};

const bench::OptionErrors errors{"biofsi_bench_accuracy", true};

Options parse(int argc, char** argv) {
  Options o;
  o.models = {"bgk", "mrt_thesis", "mrt_magic"};
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "--describe") {
      o.describe = true;
      continue;
    }
    if (i + 1 >= argc) errors.bad(key, "(missing)", "a value");
    const std::string value = argv[++i];
    if (bench::parse_sweep_option(errors, key, value, "bgk,mrt_thesis,mrt_magic", o)) continue;
    if (key != "--threads")
      errors.bad("option", key, "--problem, --models, --taus, --sizes, --tolerance, --threads, --describe");
    o.threads = int(bench::parse_numbers(errors, key, value, 1, 1024).front());
  }
  if (o.problem.empty()) errors.bad("--problem", "(missing)", "poiseuille, duct, womersley");
  return o;
}

// The centre speed of the steady problems: Ma = 0.017, Re = u H / nu <= 20 on the grids here.
constexpr double u_centre = 0.01;
// The top of the 4.3.2 sweep (validate_womersley's second Wo): its period, pi D^2 / (2 Wo^2 nu)
// steps, is 6.25 times shorter than the 4.2 baseline's (Wo = 0.6), which at tau = 0.6 and N = 10
// runs 1.7 million steps per Palabos run.
constexpr double womersley_number = 1.5;

Point run_one(const Options& o, const std::string& model, double tau, int n) {
  const lbm::Collision collision = model == "bgk" ? lbm::Collision::bgk : lbm::Collision::mrt;
  const bool magic = model == "mrt_magic";
  if (o.problem == "womersley") {
    const validation::Stopwatch clock;
    const auto r = validation::womersley::run(n, womersley_number, collision, magic, tau);
    const auto c = validation::womersley::parameters(n, womersley_number, collision, magic, tau);
    const long nz = cilium::lattice_setup(c.physical, c.resolution).extent.nz;
    const double phase = r.wss_phase_error_deg * std::numbers::pi / 180;
    return {std::hypot(r.wss_amplitude_error, phase), clock.seconds(), nz * r.steps};
  }
  const auto stop = validation::poiseuille::viscous_time_criterion(n, tau, o.tolerance);
  if (o.problem == "duct") {
    const auto r = validation::square_duct::run(collision, n, tau, u_centre, magic, stop);
    return {r.error, r.seconds, r.cells * r.steps};
  }
  const auto r = validation::poiseuille::run(collision, 1, n, tau, u_centre, magic, stop);
  return {r.error, r.seconds, r.cells * r.steps};
}

void describe(const Options& o) {
  for (double tau : o.taus)
    for (int n : o.sizes) {
      const auto c = validation::womersley::parameters(n, womersley_number, lbm::Collision::bgk, false, tau);
      const auto s = cilium::lattice_setup(c.physical, c.resolution);
      const double nu = s.units.lattice_viscosity(), w = 2 * std::numbers::pi / s.period;
      const auto C = validation::womersley::exact_wss(s.drive_amplitude, w, nu, 2.0 * s.extent.nz);
      std::printf("%d,%.17g,%d,%.17g,%.17g,%.17g,%.17g,%.17g\n", n, tau, s.extent.nz, s.period, s.drive_amplitude, nu,
                  std::abs(C), std::arg(C));
    }
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  if (o.describe) {
    describe(o);
    return 0;
  }
  for (const auto& model : o.models)
    for (double tau : o.taus)
      for (int n : o.sizes) {
        const Point p = run_one(o, model, tau, n);
        std::printf("biofsi,%s,%s,%g,%d,%.6e,%.6e,%ld,%d\n", o.problem.c_str(), model.c_str(), tau, n, p.error,
                    p.seconds, p.cell_updates, o.threads);
        std::fflush(stdout);
      }
  return 0;
}
