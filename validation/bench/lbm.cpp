// make bench: million lattice updates per second (MLUPS) of every compiled
// stream-collide variant on a periodic box, at a given thread count, and the
// fraction of the memory-bandwidth roofline reached.
// Bytes per update: 19 doubles read + 19 written = 304 B (AA pattern, in
// place, no write-allocate since every written line was just read); the
// force-field variant also reads 3 doubles (328 B).
// The roofline is measured in the same process, paired with every timed
// repeat: an in-place update (c = 2 c - 2, as biofsi_bench_stream's "update")
// over a buffer as large as the lattice (and allocated as it is, with huge
// pages), timed just before the repeat's steps.
// The fraction is the median over the repeats of (kernel bytes/s) / (update
// bytes/s), so the drift of a shared machine's memory bandwidth between runs
// cancels; --bandwidth-gbs B replaces the paired measurement by a fixed B.
//   biofsi_bench_lbm --size N [--size2 M] --threads T [--bandwidth-gbs B]
// prints CSV rows: biofsi,<kernel>,double,<cells>,<threads>,<mlups>,<roofline_fraction>
// and on stderr the paired bandwidth of each kernel.
#include <omp.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <vector>

#include "core/huge_page_allocator.hpp"
#include "flow/fluid.hpp"

using namespace biofsi;
namespace po = boost::program_options;

namespace {

struct Variant {
  lbm::Collision collision;
  lbm::Forcing forcing;
  lbm::Viscosity viscosity;
};

std::string kernel_name(const Variant& v) {
  std::string s = lbm::to_string(v.collision);
  if (v.forcing == lbm::Forcing::uniform) s += "_force";
  if (v.forcing == lbm::Forcing::field) s += "_field";
  if (v.viscosity == lbm::Viscosity::power_law) s += "_powerlaw";
  return s;
}

using Buffer = std::vector<double, core::HugePageAllocator<double>>;  // as the lattice's

// The in-place update of biofsi_bench_stream over `buffer` (all 2.0: the fixed
// point), in GB/s at 16 B per element.
double inplace_update_gbs(Buffer& buffer) {
  double* c = buffer.data();
  const std::ptrdiff_t size = std::ptrdiff_t(buffer.size());
  const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < size; ++i) c[i] = 2.0 * c[i] - 2.0;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return 16.0 * double(size) / seconds / 1e9;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t half = values.size() / 2;
  return values.size() % 2 ? values[half] : 0.5 * (values[half - 1] + values[half]);
}

struct Measured {
  double mlups;          // median of the repeats
  double bandwidth_gbs;  // median paired in-place bandwidth
  double fraction;       // median of the repeats' kernel/bandwidth ratios
};

Measured measure(const Variant& v, int n, double seconds_target, double fixed_bandwidth) {
  flow::FluidSetup s;
  s.extent = {n, n, n};
  s.collision = v.collision;
  s.forcing = v.forcing;
  s.viscosity = v.viscosity;
  s.params.tau = 0.8;
  s.params.force = {1e-6, 0, 0};
  s.params.power_law = {0.05, 0.7, 0.51, 5.0};
  flow::Fluid fluid(s);
  fluid.initialize([&](int x, int y, int z, double& rho, lattice::Vec3& u) {
    rho = 1.0;
    u = {0.01 * std::sin(0.1 * z), 0.01 * std::cos(0.1 * x), 0.005 * std::sin(0.1 * y)};
  });
  for (int i = 0; i < 4; ++i) fluid.step();  // warm-up, first touch done by initialize
  // Steps per repeat from a short timing, then the median of 3 repeats.
  auto time_steps = [&](int steps) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < steps; ++i) fluid.step();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const double t2 = time_steps(2);
  const int steps = std::max(2, int(seconds_target / std::max(t2 / 2, 1e-6)));
  const double bytes = v.forcing == lbm::Forcing::field ? 328.0 : 304.0;
  // A buffer of the lattice's size, filled as the lattice is (by one thread;
  // this machine has one NUMA node, so first touch does not matter here).
  Buffer buffer(std::size_t(fluid.storage().padded_cells()) * lattice::Q, 2.0);
  inplace_update_gbs(buffer);  // warm-up
  std::vector<double> rates, bandwidths, fractions;
  for (int r = 0; r < 5; ++r) {
    const double gbs = fixed_bandwidth > 0 ? fixed_bandwidth : inplace_update_gbs(buffer);
    const double mlups = double(n) * n * n * steps / time_steps(steps) / 1e6;
    rates.push_back(mlups);
    bandwidths.push_back(gbs);
    fractions.push_back(mlups * 1e6 * bytes / (gbs * 1e9));
  }
  return {median(rates), median(bandwidths), median(fractions)};
}

}  // namespace

int main(int argc, char** argv) {
  int size = 128, size2 = 0, threads = 1;
  double bandwidth = 0, seconds = 1.5;
  std::string only;
  po::options_description opts("biofsi_bench_lbm");
  opts.add_options()("help", "this text")("size", po::value(&size), "box edge (cells)")(
      "size2", po::value(&size2), "a second box edge (0 = none)")("threads", po::value(&threads), "OpenMP threads")(
      "bandwidth-gbs", po::value(&bandwidth),
      "a fixed roofline bandwidth (GB/s) instead of the paired in-place measurement")(
      "seconds", po::value(&seconds), "target seconds per repeat")("only", po::value(&only),
                                                                   "run only the kernel with this name");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, opts), vm);
    po::notify(vm);
  } catch (const std::exception& e) {
    std::cerr << "biofsi_bench_lbm: " << e.what() << "\n" << opts;
    return 2;
  }
  if (vm.count("help")) {
    std::cout << opts;
    return 0;
  }
  omp_set_num_threads(threads);
  std::vector<Variant> variants;
  for (auto c : biofsi::core::values_of<lbm::Collision>())
    for (auto f : biofsi::core::values_of<lbm::Forcing>())
      for (auto v : biofsi::core::values_of<lbm::Viscosity>()) variants.push_back({c, f, v});
  for (int n : {size, size2}) {
    if (n <= 0) continue;
    for (const auto& v : variants) {
      if (!only.empty() && kernel_name(v) != only) continue;
      const Measured m = measure(v, n, seconds, bandwidth);
      std::printf("biofsi,%s,double,%ld,%d,%.2f,%.3f\n", kernel_name(v).c_str(), long(n) * n * n, threads, m.mlups,
                  m.fraction);
      std::fflush(stdout);
      std::fprintf(stderr,
                   "# biofsi %s N=%d threads=%d: MLUPS median %.2f of 5; paired in-place "
                   "bandwidth median %.2f GB/s%s; roofline fraction median %.3f\n",
                   kernel_name(v).c_str(), n, threads, m.mlups, m.bandwidth_gbs,
                   bandwidth > 0 ? " (fixed by --bandwidth-gbs)" : "", m.fraction);
    }
  }
  return 0;
}
