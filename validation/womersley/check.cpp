// Validation: the chapter-4 channel without its cilium against the exact
// oscillating (Womersley) channel flow: the reference flow of every WSS/OSI
// comparison of chapters 4-5 (thesis 4.1, eq. 100-102).
//
// Plates at z = 0 and D (the case models the half 0 <= z <= D/2 with a
// symmetry plane), body force f = A sin(w t) along x (eq. 102, rho = 1). The
// periodic solution of u_t = nu u_zz + f is u = Im[U(z) e^{i w t}] with
//   U(z) = (A / (i w)) (1 - cosh(k (z - D/2)) / cosh(k D/2)),  k = sqrt(i w / nu).
// Nodes sit at z = k + 1/2 (half-way bounce-back wall at -1/2). The check
// runs one period to forget the start (the slowest transient decays like
// exp(-pi^2 nu t / D^2): a factor e^-170 per period at Wo = 0.6), then
// compares the x-velocity profile with U at 16 phases of the next period:
// the error is the relative L2 norm over all phases, at Re_peak = 0.2 and
// Wo = 0.6 (the 4.2 baseline) for MRT (magic rates) and BGK at tau = 2 (the
// quick-profile tau: the wall slip of BGK at large tau is what it shows).
// Observed order over N = 5, 10 (quick) or 5, 10, 20 (full) cells per L.
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include "cilium/channel.hpp"
#include "summary.hpp"

namespace {

using biofsi::cilium::CiliumChannel;
using biofsi::validation::Stopwatch;
using biofsi::validation::Summary;
using cd = std::complex<double>;

double exact(double z, double t, double A, double w, double nu, double D) {
  const cd k = std::sqrt(cd(0, w / nu));
  const cd U = A / cd(0, w) * (1.0 - std::cosh(k * (z - D / 2)) / std::cosh(k * (0.5 * D)));
  return std::imag(U * std::exp(cd(0, w * t)));
}

struct Result {
  double error = 0, seconds = 0;
  long steps = 0;
};

Result run(int n, biofsi::lbm::Collision collision, bool magic) {
  biofsi::cilium::PhysicalParameters p;
  p.with_cilium = false;
  biofsi::cilium::Resolution r;
  r.cells_per_length = n;
  r.tau = 2.0;
  r.collision = collision;
  r.mrt_magic = magic;
  CiliumChannel ch(p, r);
  const auto& s = ch.setup();
  const double nu = s.units.lattice_viscosity(), D = 2.0 * s.extent.nz, w = 2 * std::numbers::pi / s.period;
  const long period = long(std::lround(s.period));
  const Stopwatch clock;
  ch.steps(period);
  double num = 0, den = 0;
  const int phases = 16;
  for (int k = 0; k < phases; ++k) {
    const long target = period + long(std::lround(k * s.period / phases));
    ch.steps(target - ch.step_count());
    // The velocity with the half force (eq. 19) is the one of time step_count().
    for (int z = 0; z < s.extent.nz; ++z) {
      const double u = ch.fluid().moments(0, 0, z).u[0];
      const double e = exact(z + 0.5, double(ch.step_count()), s.drive_amplitude, w, nu, D);
      num += (u - e) * (u - e);
      den += e * e;
    }
  }
  return {std::sqrt(num / den), clock.seconds(), ch.step_count()};
}

}  // namespace

int main(int argc, char** argv) {
  Summary summary("womersley", biofsi::validation::parse_options(argc, argv));
  const std::vector<int> grids = summary.quick() ? std::vector<int>{5, 10} : std::vector<int>{5, 10, 20};
  struct Variant {
    const char* name;
    biofsi::lbm::Collision collision;
    bool magic;
    double tolerance;  // finest grid
  };
  const Variant variants[] = {{"MRT magic", biofsi::lbm::Collision::mrt, true, 1e-2},
                              {"BGK", biofsi::lbm::Collision::bgk, false, 5e-2}};
  for (const auto& v : variants) {
    std::vector<double> h, e;
    double seconds = 0;
    for (int n : grids) {
      const Result r = run(n, v.collision, v.magic);
      std::printf("  %s N = %d: L2 = %.3e (%ld steps, %.1f s)\n", v.name, n, r.error, r.steps, r.seconds);
      std::fflush(stdout);
      summary.info_row(std::string(v.name) + " relative L2 N=" + std::to_string(n), r.error, r.seconds);
      h.push_back(1.0 / n);
      e.push_back(r.error);
      seconds += r.seconds;
    }
    summary.error_row(std::string(v.name) + " relative L2 at the finest grid", e.back(), 0, e.back(), v.tolerance);
    summary.order_row(std::string(v.name) + " observed order", biofsi::validation::observed_order(h, e), 1.5, seconds);
  }
  return summary.finish();
}
