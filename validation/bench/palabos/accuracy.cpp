// biofsi_bench_palabos_accuracy: the Palabos 1.5 side of the accuracy-cost benchmark
// (validation/bench/accuracy.cpp is biofsi's; run.sh step 5 runs both). The same three
// problems in Palabos's own API: D3Q19 double, Guo forcing (GuoExternalForceBGKdynamics,
// GuoExternalForceMRTdynamics with d'Humieres' rates), walls of BounceBack nodes (Palabos's
// bounce-back: the wall half-way between the solid and the first fluid node, as biofsi's).
//   poiseuille  1 x 1 x (H + 2) nodes, plates at z = 0 and H + 1;
//   duct        1 x (H + 2) x (H + 2), walls on y and z;
//   womersley   1 x 1 x (2 nz + 2): the full channel of width D = 2 nz (biofsi models the
//               half with a symmetry plane; Palabos 1.5 has no half-way specular wall),
//               lattice parameters read from `biofsi_bench_accuracy --describe` (--lattice).
// Same stop criterion as biofsi (poiseuille_case.hpp viscous_time_criterion / run_to_steady):
// every max(100, ceil(0.05 H^2 / nu)) steps the u_x profile along z at biofsi's y = H/2
// is compared with the previous one; the run stops when the largest change is below
// --tolerance of the largest |u_x|, or at 200 H^2 / nu steps. Same errors: relative L2
// against the parabola / the duct series, and for the WSS the first harmonic over the second
// period at 32 phases, stress from the non-equilibrium populations extrapolated to the wall
// (1.5 node 1 - 0.5 node 2, as analysis::wall_shear).
// Prints from rank 0, one CSV row per model, tau and size (no header):
//   palabos,<problem>,<model>,<tau>,<N>,<error>,<wall_seconds>,<cell_updates>,<ranks>
// cell_updates counts Palabos's lattice nodes, walls included.
// Usage: mpirun -np R biofsi_bench_palabos_accuracy --problem P [--models bgk,mrt]
//          [--taus 0.6,0.9,1.5,3] [--sizes 8,16,32] [--tolerance 1e-9] [--lattice FILE]
// Includes: as benchmark.cpp (palabos3D.hh cannot be used with GCC 12).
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

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "accuracy_options.hpp"
#include "duct_exact.hpp"

namespace {

using T = double;
using plb::plint;
using plb::descriptors::ForcedD3Q19Descriptor;
using plb::descriptors::ForcedMRTD3Q19Descriptor;

struct Options : biofsi::bench::Sweep {
  std::string lattice_file;
};

// One line of `biofsi_bench_accuracy --describe`.
struct WomersleyLattice {
  int n = 0, nz = 0;
  double tau = 0, period = 0, amplitude = 0, nu = 0, wss_abs = 0, wss_arg = 0;
};

struct Point {
  double error, seconds;
  long cell_updates;
};

// One line from the first rank only.
biofsi::bench::OptionErrors option_errors() {
  return {"biofsi_bench_palabos_accuracy", plb::global::mpi().isMainProcessor()};
}

[[noreturn]] void bad(const std::string& key, const std::string& value, const std::string& allowed) {
  option_errors().bad(key, value, allowed);
}

Options parse(int argc, char** argv) {
  namespace bench = biofsi::bench;
  const bench::OptionErrors errors = option_errors();
  Options o;
  o.models = {"bgk", "mrt"};
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (i + 1 >= argc) bad(key, "(missing)", "a value");
    const std::string value = argv[++i];
    if (bench::parse_sweep_option(errors, key, value, "bgk,mrt", o)) continue;
    if (key != "--lattice") bad("option", key, "--problem, --models, --taus, --sizes, --tolerance, --lattice");
    o.lattice_file = value;
  }
  if (o.problem.empty()) bad("--problem", "(missing)", "poiseuille, duct, womersley");
  if (o.problem == "womersley" && o.lattice_file.empty()) bad("--lattice", "(missing)", "a --describe table");
  return o;
}

std::vector<WomersleyLattice> read_lattices(const std::string& file) {
  std::ifstream in(file);
  if (!in) bad("--lattice", file, "a readable file");
  std::vector<WomersleyLattice> rows;
  for (std::string line; std::getline(in, line);) {
    WomersleyLattice w;
    if (std::sscanf(line.c_str(), "%d,%lf,%d,%lf,%lf,%lf,%lf,%lf", &w.n, &w.tau, &w.nz, &w.period, &w.amplitude, &w.nu,
                    &w.wss_abs, &w.wss_arg) == 8)
      rows.push_back(w);
  }
  return rows;
}

double now_seconds() {
  plb::global::mpi().barrier();  // every rank has finished the steps being timed
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double viscosity(double tau) { return (tau - 0.5) / 3; }

template <template <typename U> class D>
using Lattice = plb::MultiBlockLattice3D<T, D>;

template <template <typename U> class D>
void set_force(Lattice<D>& lattice, double f) {
  plb::setExternalVector(lattice, lattice.getBoundingBox(), D<T>::ExternalField::forceBeginsAt,
                         plb::Array<T, 3>(f, 0, 0));
}

// Every node of a 1 x ny x nz lattice at rest, walls of BounceBack nodes on the z planes
// (and the y planes for the duct), the force f along x.
template <template <typename U> class D>
void build(Lattice<D>& lattice, bool duct, double f) {
  const plint ny = lattice.getNy(), nz = lattice.getNz();
  lattice.periodicity().toggleAll(true);
  lattice.toggleInternalStatistics(false);
  plb::defineDynamics(lattice, plb::Box3D(0, 0, 0, ny - 1, 0, 0), new plb::BounceBack<T, D>(1.));
  plb::defineDynamics(lattice, plb::Box3D(0, 0, 0, ny - 1, nz - 1, nz - 1), new plb::BounceBack<T, D>(1.));
  if (duct) {
    plb::defineDynamics(lattice, plb::Box3D(0, 0, 0, 0, 0, nz - 1), new plb::BounceBack<T, D>(1.));
    plb::defineDynamics(lattice, plb::Box3D(0, 0, ny - 1, ny - 1, 0, nz - 1), new plb::BounceBack<T, D>(1.));
  }
  plb::initializeAtEquilibrium(lattice, lattice.getBoundingBox(), T(1), plb::Array<T, 3>(0, 0, 0));
  set_force(lattice, f);
  lattice.initialize();
}

// u_x with the half force (ExternalForceDynamics::computeVelocity), on every rank.
template <template <typename U> class D>
double velocity_x(Lattice<D>& lattice, plint y, plint z) {
  plb::Array<T, 3> u;
  lattice.get(0, y, z).computeVelocity(u);
  return u[0];
}

// The steps of run_to_steady (validation/harness/channel.hpp) on the profile at (0, y, 1..H).
template <template <typename U> class D>
long run_to_steady(Lattice<D>& lattice, plint y, int H, double tolerance, long check_every, long max_steps) {
  auto profile = [&] {
    std::vector<double> u(H);
    for (int z = 0; z < H; ++z) u[z] = velocity_x(lattice, y, z + 1);
    return u;
  };
  std::vector<double> previous = profile();
  long steps = 0;
  while (steps < max_steps) {
    for (long k = 0; k < check_every; ++k) lattice.collideAndStream();
    steps += check_every;
    const auto now = profile();
    double change = 0, scale = 0;
    for (int z = 0; z < H; ++z) {
      change = std::max(change, std::abs(now[z] - previous[z]));
      scale = std::max(scale, std::abs(now[z]));
    }
    if (!(scale > 0) || !std::isfinite(change) || change / scale < tolerance) break;
    previous = now;
  }
  return steps;
}

template <template <typename U> class D>
Point steady(plb::Dynamics<T, D>* dynamics, const Options& o, double tau, int H) {
  const bool duct = o.problem == "duct";
  const double nu = viscosity(tau), u_centre = 0.01;  // as biofsi_bench_accuracy
  namespace sd = biofsi::validation::square_duct;
  const double f = duct ? u_centre * nu / (sd::centre_factor() * H * H) : 8 * nu * u_centre / (double(H) * H);
  const double start = now_seconds();
  Lattice<D> lattice(1, duct ? H + 2 : 1, H + 2, dynamics);
  build(lattice, duct, f);
  const double viscous_time = double(H) * H / nu;
  const long check_every = std::max(100L, long(std::ceil(0.05 * viscous_time)));
  const long steps =
      run_to_steady(lattice, duct ? H / 2 + 1 : 0, H, o.tolerance, check_every, long(200 * viscous_time));
  double num = 0, den = 0;
  for (int y = 0; y < (duct ? H : 1); ++y)
    for (int z = 0; z < H; ++z) {
      const double zp = z + 0.5;  // fluid node z + 1, half a node above the wall at 1/2
      const double exact = duct ? sd::exact_velocity(y + 0.5, zp, H, f / nu) : f / (2 * nu) * (H * zp - zp * zp);
      const double d = velocity_x(lattice, duct ? y + 1 : 0, z + 1) - exact;
      num += d * d;
      den += exact * exact;
    }
  const double seconds = now_seconds() - start;
  return {std::sqrt(num / den), seconds, long(lattice.getNx() * lattice.getNy() * lattice.getNz()) * steps};
}

// sigma_xz = -(1 - omega/2) Pi^neq_xz (eq. 46; the forcing correction of xz vanishes for
// a force along x and u_z = 0), on every rank.
template <template <typename U> class D>
double shear_stress(Lattice<D>& lattice, plint z, double omega) {
  plb::Array<T, 6> pi_neq;  // xx xy xz yy yz zz
  lattice.get(0, 0, z).computePiNeq(pi_neq);
  return -(1 - 0.5 * omega) * pi_neq[2];
}

template <template <typename U> class D>
Point womersley(plb::Dynamics<T, D>* dynamics, const WomersleyLattice& w) {
  const double start = now_seconds();
  Lattice<D> lattice(1, 1, 2 * w.nz + 2, dynamics);
  build(lattice, false, 0.0);
  const double omega_drive = 2 * std::numbers::pi / w.period, omega = 1 / w.tau;
  long step = 0;
  auto advance_to = [&](long target) {
    for (; step < target; ++step) {
      // The drive of step n -> n+1 sampled at its start, as cilium::CiliumChannel.
      set_force(lattice, w.amplitude * std::sin(omega_drive * double(step)));
      lattice.collideAndStream();
    }
  };
  const long period = std::lround(w.period);
  advance_to(period);
  const int phases = 32;
  double wss_sin = 0, wss_cos = 0;
  for (int k = 0; k < phases; ++k) {
    advance_to(period + std::lround(k * w.period / phases));
    const double t = double(step);
    const double wss = 1.5 * shear_stress(lattice, 1, omega) - 0.5 * shear_stress(lattice, 2, omega);
    wss_sin += 2.0 / phases * wss * std::sin(omega_drive * t);
    wss_cos += 2.0 / phases * wss * std::cos(omega_drive * t);
  }
  const double amplitude_error = std::abs(std::hypot(wss_sin, wss_cos) - w.wss_abs) / w.wss_abs;
  const double phase_error = std::remainder(std::atan2(wss_cos, wss_sin) - w.wss_arg, 2 * std::numbers::pi);
  const double seconds = now_seconds() - start;
  return {std::hypot(amplitude_error, phase_error), seconds, long(lattice.getNz()) * step};
}

template <template <typename U> class D>
Point run_one(plb::Dynamics<T, D>* dynamics, const Options& o, double tau, int n,
              const std::vector<WomersleyLattice>& lattices) {
  if (o.problem != "womersley") return steady(dynamics, o, tau, n);
  for (const auto& w : lattices)
    if (w.n == n && std::abs(w.tau - tau) < 1e-12) return womersley(dynamics, w);
  bad("--lattice", o.lattice_file, "a row for N = " + std::to_string(n) + ", tau = " + std::to_string(tau));
}

Point run_model(const std::string& model, const Options& o, double tau, int n,
                const std::vector<WomersleyLattice>& lattices) {
  const T omega = 1 / tau;
  if (model == "bgk")
    return run_one(new plb::GuoExternalForceBGKdynamics<T, ForcedD3Q19Descriptor>(omega), o, tau, n, lattices);
  // The shear moments relax with omega (nu as for BGK), the others at d'Humieres' rates.
  return run_one(new plb::GuoExternalForceMRTdynamics<T, ForcedMRTD3Q19Descriptor>(omega), o, tau, n, lattices);
}

}  // namespace

int main(int argc, char** argv) {
  plb::plbInit(&argc, &argv);
  const Options o = parse(argc, argv);
  const auto lattices = o.problem == "womersley" ? read_lattices(o.lattice_file) : std::vector<WomersleyLattice>{};
  const int ranks = plb::global::mpi().getSize();
  for (const auto& model : o.models)
    for (double tau : o.taus)
      for (int n : o.sizes) {
        const Point p = run_model(model, o, tau, n, lattices);
        if (plb::global::mpi().isMainProcessor()) {
          std::printf("palabos,%s,%s,%g,%d,%.6e,%.6e,%ld,%d\n", o.problem.c_str(), model.c_str(), tau, n, p.error,
                      p.seconds, p.cell_updates, ranks);
          std::fflush(stdout);
        }
      }
  return 0;
}
