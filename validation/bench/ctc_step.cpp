// The whole step of the chapter 6 curved system (CtcSystem: DPD fluid, vessel wall, membrane
// with its sub-cycled forces, membrane bounce-back, bonds) at the quick profile's size
// (Table 6.1 defaults, curved vessel, f = 30, dt = 1e-3; 171 577 particles), from the
// release: one CSV row
//   case,threads,particles,ms_per_step,particle_steps_per_s
// with the median of REPS repetitions of STEPS steps after a 3-step warm-up (defaults 10
// and 5). Usage: biofsi_bench_ctc_step [STEPS [REPS]]. OMP threads as the environment sets.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <omp.h>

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

}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? positive_argument(argv[1], "STEPS") : 10;
  const long reps = argc > 2 ? positive_argument(argv[2], "REPS") : 5;
  biofsi::ctc::CtcParameters p;  // Table 6.1, curved vessel, f = 30
  p.fluid.dt = 1e-3;             // the quick profile (reproductions/chapter6/sweep.conf)
  biofsi::ctc::CtcSystem system(p);
  for (int k = 0; k < 3; ++k) system.step();
  std::vector<double> ms;
  for (long r = 0; r < reps; ++r) {
    const auto start = std::chrono::steady_clock::now();
    for (long k = 0; k < steps; ++k) system.step();
    ms.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / double(steps));
  }
  std::sort(ms.begin(), ms.end());
  const double median = ms[ms.size() / 2];
  const double n = double(system.particle_count());
  std::printf("case,threads,particles,ms_per_step,particle_steps_per_s\n");
  std::printf("curved_f30_quick,%d,%.0f,%.2f,%.4g\n", omp_get_max_threads(), n, median, n / (median * 1e-3));
  return 0;
}
