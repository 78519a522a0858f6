// The whole step of the chapter 6 curved system (CtcSystem: DPD fluid, vessel wall, membrane
// with its sub-cycled forces, membrane bounce-back, bonds) at the quick profile's size
// (Table 6.1 defaults, curved vessel, f = 30, dt = 1e-3; ~171 500 particles), from the
// release, and the fluid alone with as many particles (fluid_only_same_n): one CSV row each
//   case,threads,particles,ms_per_step,cpu_ms_per_step,particle_steps_per_s
// with the medians of REPS repetitions of STEPS steps after a 3-step warm-up (defaults 10
// and 5): wall time, and the process's CPU time (all threads), which a machine busy with
// other work inflates less than the wall time. Usage: biofsi_bench_ctc_step [STEPS [REPS]].
// OMP threads as the environment sets.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include <omp.h>

#include "ctc/fluid_alone.hpp"
#include "ctc/system.hpp"

namespace {

long positive_argument(const char* text, const char* name) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (*end != '\0' || v < 1) {
    std::fprintf(stderr, "biofsi_bench_ctc_step: %s = %s is outside [1, inf)\n", name, text);
    std::exit(2);
  }
  return v;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// One CSV row: the medians of `reps` timings of `steps` calls of step() after 3 warm-up calls.
template <class Step>
void time_case(const char* name, double particles, long steps, long reps, Step step) {
  for (int k = 0; k < 3; ++k) step();
  std::vector<double> ms, cpu_ms;
  for (long r = 0; r < reps; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    for (long k = 0; k < steps; ++k) step();
    cpu_ms.push_back(1e3 * double(std::clock() - cpu_start) / CLOCKS_PER_SEC / double(steps));
    ms.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / double(steps));
  }
  const double wall = median(ms), cpu = median(cpu_ms);
  std::printf("%s,%d,%.0f,%.2f,%.2f,%.4g\n", name, omp_get_max_threads(), particles, wall, cpu,
              particles / (wall * 1e-3));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? positive_argument(argv[1], "STEPS") : 10;
  const long reps = argc > 2 ? positive_argument(argv[2], "REPS") : 5;
  biofsi::ctc::CtcParameters p;  // Table 6.1, curved vessel, f = 30
  p.fluid.dt = 1e-3;             // the quick profile (reproductions/chapter6/sweep.conf)
  std::printf("case,threads,particles,ms_per_step,cpu_ms_per_step,particle_steps_per_s\n");
  std::size_t n = 0;
  {
    biofsi::ctc::CtcSystem system(p);
    n = system.particle_count();
    time_case("curved_f30_quick", double(n), steps, reps, [&] { system.step(); });
  }
  biofsi::dpd::Simulation fluid = biofsi::ctc::fluid_alone(p, n);
  time_case("fluid_only_same_n", double(fluid.particles().size()), steps, reps, [&] { fluid.step(); });
  return 0;
}
