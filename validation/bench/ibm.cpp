// `make bench`: the immersed-boundary cost per fluid step of
// the chapter-4 baseline (one cilium; interpolate U*, lambda, the filament's
// IMEX sub-steps, spread) against the fluid step it rides on, at the quick
// resolution (10 cells per L), 20 and the thesis's 60. Prints CSV rows
//   case,points,fluid_step_s,ib_step_s,fraction
// (medians of 5 repetitions of `steps` steps after a short warm-up).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "cilium/channel.hpp"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void bench(int cells_per_length, long steps) {
  biofsi::cilium::PhysicalParameters p;
  biofsi::cilium::Resolution r;
  r.cells_per_length = cells_per_length;
  r.tau = 2.0;
  biofsi::cilium::CiliumChannel channel(p, r);
  // Warm-up: once the cilium moves (from the first step on) its supports and
  // lambda are rebuilt every step, as in production.
  channel.steps(20);
  std::vector<double> fluid, ib;
  for (int rep = 0; rep < 5; ++rep) {
    const auto before = channel.coupling().timing();
    channel.steps(steps);
    const auto after = channel.coupling().timing();
    const double n = double(after.steps - before.steps);
    fluid.push_back((after.fluid_seconds - before.fluid_seconds) / n);
    ib.push_back((after.ib_seconds - before.ib_seconds) / n);
  }
  const double f = median(fluid), i = median(ib);
  std::printf("baseline_N%d_%dx%dx%d,%ld,%.4g,%.4g,%.4f\n", cells_per_length, channel.setup().extent.nx,
              channel.setup().extent.ny, channel.setup().extent.nz, long(channel.filament().points()), f, i, i / f);
  std::fflush(stdout);
}

}  // namespace

int main() {
  std::printf("case,points,fluid_step_s,ib_step_s,fraction\n");
  bench(10, 400);
  bench(20, 100);
  bench(60, 10);
  return 0;
}
