// `make bench`: the whole coupled step of the chapter 4 baseline (the cilium channel:
// fluid + immersed boundary + filament; and its no-cilium reference) at N = 10, 20, 40
// and 60 cells per cilium length (the quick profile's, and the thesis's 60), against the
// kernel-only rate of the same variant on the same box, in the same process:
//   case          baseline_N<N>_<nx>x<ny>x<nz>
//   cells         of the cilium box
//   tau           the `fluid.tau` default of `biofsi cilium` (cilium/parameters.hpp)
//   threads       OpenMP threads (make bench runs 1 and 2; the sweeps run one per case)
//   steps_per_s   whole coupled steps (cilium channel + reference column) per second
//   cell_mlups    cell updates of both channels per second / 1e6
//   kernel_mlups  flow::Fluid alone, the cilium channel's variant and box, no IB
//   ib_fraction   IB + filament time over the fluid time inside the coupled step
//   rest_fraction what is left: 1 - (fluid + IB + reference) / coupled step
//   coupled_over_kernel  cell_mlups / kernel_mlups (1 = the IB and the reference are free)
//   reference_column_s, reference_box_s  one step of the column reference, and what the
//                 full-box reference it replaced costs (the saving of the column)
// Medians of 5 repetitions after a warm-up. OMP threads as the environment sets them
// (small boxes stay single-threaded: flow/fluid.cpp's bulk sweep).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

#include <omp.h>

#include "cilium/channel.hpp"

namespace {

using biofsi::cilium::CiliumChannel;
using biofsi::cilium::Footprint;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median seconds per call of `work` (called `calls` times per repetition).
double seconds_per_call(const std::function<void()>& work, long calls) {
  std::vector<double> t;
  for (int rep = 0; rep < 5; ++rep) {
    const auto start = std::chrono::steady_clock::now();
    for (long k = 0; k < calls; ++k) work();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / double(calls));
  }
  return median(t);
}

void bench(int cells_per_length, long steps) {
  biofsi::cilium::PhysicalParameters p;
  const biofsi::cilium::Resolution r = [&] {
    biofsi::cilium::Resolution res;
    res.cells_per_length = cells_per_length;
    return res;
  }();
  CiliumChannel channel(p, r);
  p.with_cilium = false;
  CiliumChannel column(p, r), box(p, r, Footprint::full_box);
  // Warm-up: once the cilium moves (from the first step on) its supports and
  // lambda are rebuilt every step, as in production.
  for (int k = 0; k < 20; ++k) channel.step(), column.step(), box.step();
  const auto before = channel.coupling().timing();
  const double coupled = seconds_per_call([&] { channel.step(), column.step(); }, steps);
  const auto after = channel.coupling().timing();
  const double fluid = (after.fluid_seconds - before.fluid_seconds) / double(after.steps - before.steps);
  const double ib = (after.ib_seconds - before.ib_seconds) / double(after.steps - before.steps);
  const double column_s = seconds_per_call([&] { column.step(); }, steps);
  const double box_s = seconds_per_call([&] { box.step(); }, std::max(1L, steps / 2));
  // The kernel alone: the cilium channel's fluid (its variant, box and boundaries), no IB.
  auto& kernel = channel.fluid();
  const double kernel_s = seconds_per_call([&] { kernel.step(); }, steps);
  const auto& e = channel.setup().extent;
  const double cells = double(e.cells()), both = cells + double(column.setup().extent.cells());
  const double mlups = both / coupled / 1e6, kernel_mlups = cells / kernel_s / 1e6;
  std::printf("baseline_N%d_%dx%dx%d,%.0f,%g,%d,%.4g,%.4g,%.4g,%.4f,%.4f,%.4f,%.4g,%.4g\n", cells_per_length, e.nx,
              e.ny, e.nz, cells, r.tau, omp_get_max_threads(), 1 / coupled, mlups, kernel_mlups, ib / fluid,
              1 - (fluid + ib + column_s) / coupled, mlups / kernel_mlups, column_s, box_s);
  std::fflush(stdout);
}

}  // namespace

int main() {
  std::printf(
      "case,cells,tau,threads,steps_per_s,cell_mlups,kernel_mlups,ib_fraction,rest_fraction,coupled_over_kernel,"
      "reference_column_s,reference_box_s\n");
  bench(10, 400);
  bench(20, 100);
  bench(40, 20);
  bench(60, 8);
  return 0;
}
