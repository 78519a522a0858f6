// biofsi_bench_palabos: the Palabos 1.5 reference for `make bench`.
// A periodic D3Q19 box of N^3 cells in double precision, run with BGKdynamics and
// with MRTdynamics (d'Humieres' D3Q19 MRT, Palabos's MRTD3Q19Descriptor), timed for
// a fixed number of steps after a warm-up. Prints, from rank 0, one CSV row per
// kernel and size (no header; run.sh fills the roofline-fraction column):
//   palabos,<kernel>,double,<cells>,<ranks>,<median MLUPS>,
// Usage: mpirun -np R biofsi_bench_palabos [--size N] [--size2 M] [--steps S]
//          [--warmup W] [--repeats K] [--kernels bgk,mrt] [--tau TAU] [--statistics]
//
// The timed steps are checked to be real LBM steps: the box holds a shear wave
// u_x = A sin(2 pi z / N), whose kinetic energy decays as exp(-2 nu k^2 t) with
// nu = (tau - 1/2)/3; the program fails when the measured viscosity is off by more
// than 2 % or the mass changes.
//
// Palabos 1.5's multiGrid/coarseGridProcessors3D.hh calls vector::assign with three
// arguments, which GCC 12 rejects, so the umbrella palabos3D.hh cannot be used. The
// declarations (palabos3D.h) are all included, the template definitions only of the
// modules a periodic MultiBlockLattice3D with BGK/MRT dynamics needs; multiGrid is
// not one of them.
// They keep palabos3D.hh's order, which they depend on.
#include "palabos3D.h"
// clang-format off
#include "parallelism/headers3D.hh"
#include "latticeBoltzmann/headers3D.hh"
#include "core/headers3D.hh"
#include "basicDynamics/headers3D.hh"
#include "boundaryCondition/headers3D.hh"
#include "complexDynamics/headers3D.hh"
#include "atomicBlock/headers3D.hh"
#include "multiBlock/headers3D.hh"
#include "algorithm/headers3D.hh"
#include "dataProcessors/headers3D.hh"
#include "coProcessors/headers3D.hh"
// clang-format on

#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using T = double;
using plb::plint;

struct Options {
  std::vector<plint> sizes;
  int steps = 20;
  int warmup = 10;
  int repeats = 5;
  std::vector<std::string> kernels{"bgk", "mrt"};
  double tau = 0.8;
  bool statistics = false;  // Palabos's per-step energy/density reduction, off for its best speed
};

struct Measurement {
  std::vector<double> mlups;  // one value per timed repetition
  double viscosity_measured = 0.0;
  double viscosity_expected = 0.0;
  double mass_drift = 0.0;
};

std::string out_of_range(const std::string& name, double value, const std::string& allowed) {
  std::ostringstream message;
  message << "--" << name << " = " << value << " is out of range; allowed: " << allowed;
  return message.str();
}

std::vector<std::string> split_commas(const std::string& list) {
  std::vector<std::string> items;
  std::istringstream stream(list);
  for (std::string item; std::getline(stream, item, ',');) {
    if (item != "bgk" && item != "mrt") {
      throw std::invalid_argument("--kernels: unknown kernel '" + item + "'; allowed: bgk, mrt");
    }
    items.push_back(item);
  }
  return items;
}

void check_ranges(const Options& options) {
  for (plint n : options.sizes) {
    if (n < 8 || n > 1024) throw std::invalid_argument(out_of_range("size", n, "8..1024"));
  }
  if (options.steps < 1) throw std::invalid_argument(out_of_range("steps", options.steps, ">= 1"));
  if (options.warmup < 0) throw std::invalid_argument(out_of_range("warmup", options.warmup, ">= 0"));
  if (options.repeats < 1) {
    throw std::invalid_argument(out_of_range("repeats", options.repeats, ">= 1"));
  }
  if (!(options.tau > 0.5 && options.tau <= 5.0)) {
    throw std::invalid_argument(out_of_range("tau", options.tau, "(0.5, 5]"));
  }
}

// Returns false when --help was asked for.
bool parse_options(int argc, char** argv, Options& options) {
  namespace po = boost::program_options;
  plint size = 128;
  plint size2 = 0;
  std::string kernels = "bgk,mrt";
  po::options_description description("biofsi_bench_palabos options");
  auto add = description.add_options();
  add("help", "this text");
  add("size", po::value(&size)->default_value(size), "box edge N in cells (N^3 cells)");
  add("size2", po::value(&size2), "a second box edge, measured after the first");
  add("steps", po::value(&options.steps)->default_value(options.steps), "steps per timed repetition");
  add("warmup", po::value(&options.warmup)->default_value(options.warmup), "untimed steps first");
  add("repeats", po::value(&options.repeats)->default_value(options.repeats),
      "timed repetitions; the median is printed");
  add("kernels", po::value(&kernels)->default_value(kernels), "comma list of bgk, mrt");
  add("tau", po::value(&options.tau)->default_value(options.tau), "relaxation time of the shear modes");
  add("statistics", po::bool_switch(&options.statistics),
      "keep Palabos's internal per-step statistics (an MPI reduction every step)");
  po::variables_map values;
  po::store(po::parse_command_line(argc, argv, description), values);
  po::notify(values);
  if (values.count("help")) {
    if (plb::global::mpi().isMainProcessor()) std::cout << description;
    return false;
  }
  options.sizes = {size};
  if (values.count("size2")) options.sizes.push_back(size2);
  options.kernels = split_commas(kernels);
  check_ranges(options);
  return true;
}

// u_x = A sin(2 pi z / N), rho = 1: a divergence-free shear wave of the periodic box.
class ShearWave {
public:
  ShearWave(plint n, T amplitude) : wavenumber_(2 * std::numbers::pi / n), amplitude_(amplitude) {}
  void operator()(plint, plint, plint iZ, T& rho, plb::Array<T, 3>& u) const {
    rho = 1;
    u = plb::Array<T, 3>(amplitude_ * std::sin(wavenumber_ * iZ), T(), T());
  }
  T wavenumber() const { return wavenumber_; }

private:
  T wavenumber_;
  T amplitude_;
};

double now_seconds() {
  plb::global::mpi().barrier();  // every rank has finished the steps being timed
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

template <template <typename U> class Descriptor>
Measurement measure(plb::Dynamics<T, Descriptor>* dynamics, plint n, const Options& options) {
  plb::MultiBlockLattice3D<T, Descriptor> lattice(n, n, n, dynamics);
  lattice.periodicity().toggleAll(true);
  lattice.toggleInternalStatistics(options.statistics);
  const ShearWave wave(n, 0.01);
  plb::initializeAtEquilibrium(lattice, lattice.getBoundingBox(), wave);
  lattice.initialize();
  for (int step = 0; step < options.warmup; ++step) lattice.collideAndStream();

  const T energy_before = plb::computeAverageEnergy(lattice);
  const T mass_before = plb::computeAverageDensity(lattice);
  Measurement result;
  const double cells = static_cast<double>(n) * n * n;
  for (int repeat = 0; repeat < options.repeats; ++repeat) {
    const double start = now_seconds();
    for (int step = 0; step < options.steps; ++step) lattice.collideAndStream();
    result.mlups.push_back(cells * options.steps / (now_seconds() - start) / 1e6);
  }
  const T energy_after = plb::computeAverageEnergy(lattice);
  // E(t) = E(0) exp(-2 nu k^2 t) for the shear wave.
  const double timed_steps = static_cast<double>(options.steps) * options.repeats;
  const double k = wave.wavenumber();
  result.viscosity_measured = -std::log(energy_after / energy_before) / (2 * k * k * timed_steps);
  result.viscosity_expected = (options.tau - 0.5) / 3;
  result.mass_drift = std::abs(plb::computeAverageDensity(lattice) - mass_before);
  return result;
}

Measurement measure_kernel(const std::string& kernel, plint n, const Options& options) {
  const T omega = 1 / options.tau;
  if (kernel == "bgk") {
    return measure<plb::descriptors::D3Q19Descriptor>(new plb::BGKdynamics<T, plb::descriptors::D3Q19Descriptor>(omega),
                                                      n, options);
  }
  // MRTdynamics relaxes the five shear moments with omega (nu as for BGK) and the
  // others with d'Humieres' fixed rates (MRTD3Q19DescriptorBase::S).
  return measure<plb::descriptors::MRTD3Q19Descriptor>(
      new plb::MRTdynamics<T, plb::descriptors::MRTD3Q19Descriptor>(omega), n, options);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t half = values.size() / 2;
  return values.size() % 2 ? values[half] : 0.5 * (values[half - 1] + values[half]);
}

// Prints the CSV row on stdout and the details on stderr; returns whether the
// physics check passed.
bool report(const std::string& kernel, plint n, const Measurement& result) {
  const int ranks = plb::global::mpi().getSize();
  const double cells = static_cast<double>(n) * n * n;
  const double viscosity_error = std::abs(result.viscosity_measured / result.viscosity_expected - 1);
  const bool passed = viscosity_error < 0.02 && result.mass_drift < 1e-10;
  std::cout << "palabos," << kernel << ",double," << static_cast<long long>(cells) << "," << ranks << ","
            << median(result.mlups) << ",\n";
  const auto [slowest, fastest] = std::minmax_element(result.mlups.begin(), result.mlups.end());
  std::cerr << "# palabos " << kernel << " N=" << n << " ranks=" << ranks << ": MLUPS median " << median(result.mlups)
            << " min " << *slowest << " max " << *fastest << " over " << result.mlups.size()
            << " repetitions; shear-wave viscosity " << result.viscosity_measured << " (expected "
            << result.viscosity_expected << ", rel. error " << viscosity_error << "), mass drift " << result.mass_drift
            << (passed ? "  [check PASS]" : "  [check FAIL]") << "\n";
  return passed;
}

}  // namespace

int main(int argc, char** argv) {
  plb::plbInit(&argc, &argv);
  Options options;
  try {
    if (!parse_options(argc, argv, options)) return 0;
  } catch (const std::exception& error) {
    if (plb::global::mpi().isMainProcessor()) std::cerr << "biofsi_bench_palabos: " << error.what() << "\n";
    return 2;
  }
  const bool main_rank = plb::global::mpi().isMainProcessor();
  bool all_passed = true;
  for (plint n : options.sizes) {
    for (const std::string& kernel : options.kernels) {
      const Measurement result = measure_kernel(kernel, n, options);
      if (main_rank) all_passed = report(kernel, n, result) && all_passed;
    }
  }
  return all_passed ? 0 : 1;
}
