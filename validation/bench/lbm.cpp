// make bench: million lattice updates per second (MLUPS) of every compiled
// stream-collide variant on a periodic box, at a given thread count, and the
// fraction of the memory-bandwidth roofline reached.
// Bytes per update: 19 doubles read + 19 written = 304 B (AA pattern, in
// place, no write-allocate since every written line was just read); the
// force-field variant also reads 3 doubles (328 B).
//   biofsi_bench_lbm --size N [--size2 M] --threads T --bandwidth-gbs B
// prints CSV rows: biofsi,<kernel>,double,<cells>,<threads>,<mlups>,<roofline_fraction>
#include <omp.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <vector>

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

double measure_mlups(const Variant& v, int n, double seconds_target) {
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
  std::vector<double> rates;
  for (int r = 0; r < 3; ++r) rates.push_back(double(n) * n * n * steps / time_steps(steps) / 1e6);
  std::sort(rates.begin(), rates.end());
  return rates[1];
}

}  // namespace

int main(int argc, char** argv) {
  int size = 128, size2 = 0, threads = 1;
  double bandwidth = 0, seconds = 1.5;
  std::string only;
  po::options_description opts("biofsi_bench_lbm");
  opts.add_options()("help", "this text")("size", po::value(&size), "box edge (cells)")(
      "size2", po::value(&size2), "a second box edge (0 = none)")(
      "threads", po::value(&threads), "OpenMP threads")(
      "bandwidth-gbs", po::value(&bandwidth), "measured in-place update bandwidth for the roofline (GB/s)")(
      "seconds", po::value(&seconds), "target seconds per repeat")(
      "only", po::value(&only), "run only the kernel with this name");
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
  for (auto c : {lbm::Collision::bgk, lbm::Collision::mrt})
    for (auto f : {lbm::Forcing::none, lbm::Forcing::uniform, lbm::Forcing::field})
      for (auto v : {lbm::Viscosity::newtonian, lbm::Viscosity::power_law})
        variants.push_back({c, f, v});
  for (int n : {size, size2}) {
    if (n <= 0) continue;
    for (const auto& v : variants) {
      if (!only.empty() && kernel_name(v) != only) continue;
      const double mlups = measure_mlups(v, n, seconds);
      const double bytes = v.forcing == lbm::Forcing::field ? 328.0 : 304.0;
      const double fraction = bandwidth > 0 ? mlups * 1e6 * bytes / (bandwidth * 1e9) : 0.0;
      std::printf("biofsi,%s,double,%ld,%d,%.2f,%.3f\n", kernel_name(v).c_str(), long(n) * n * n,
                  threads, mlups, fraction);
      std::fflush(stdout);
    }
  }
  return 0;
}
