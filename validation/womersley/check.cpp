// Validation: the chapter-4 channel without its cilium against the exact
// oscillating (Womersley) channel flow: the reference flow of every WSS/OSI
// comparison of chapters 4-5 (thesis 4.1, eq. 100-102).
//
// Plates at z = 0 and D (the case models the half 0 <= z <= D/2 with a
// symmetry plane), body force f = A sin(w t) along x (eq. 102, rho = 1). The
// periodic solution of u_t = nu u_zz + f is u = Im[U(z) e^{i w t}] with
//   U(z) = (A / (i w)) (1 - cosh(k (z - D/2)) / cosh(k D/2)),  k = sqrt(i w / nu),
// and its wall shear stress tau_w = Im[C e^{i w t}], C = nu U'(0) = nu A k tanh(k D/2) / (i w):
// amplitude |C|, phase arg C against the drive's sin(w t).
// Nodes sit at z = k + 1/2 (half-way bounce-back wall at -1/2). The check
// runs one period to forget the start (the slowest transient decays like
// exp(-pi^2 nu t / D^2): a factor e^-170 per period at Wo = 0.6), then
// over the next period compares the x-velocity profile with U at 32 phases
// (relative L2 norm over all phases) and the first harmonic of the WSS of
// analysis::wall_shear (what the studies report) with |C| and arg C, at
// Re_peak = 0.2 and Wo = 0.6 (the 4.2 baseline) and 1.5 (the top of the 4.3.2
// sweep), for MRT (magic rates) and BGK at tau = 2 (the quick-profile tau: the
// wall slip of BGK at large tau is what it shows). The channel is the studies'
// reference: the 1 x 1 x nz column (cilium/channel.hpp).
// Observed order over N = 5, 10, 20 (quick) or 5, 10, 20, 40 (full) cells per L.
#include <cstdio>
#include <string>
#include <vector>

#include "womersley_case.hpp"

namespace womersley = biofsi::validation::womersley;
using biofsi::validation::Summary;

int main(int argc, char** argv) {
  Summary summary("womersley", biofsi::validation::parse_options(argc, argv));
  const std::vector<int> grids = summary.quick() ? std::vector<int>{5, 10, 20} : std::vector<int>{5, 10, 20, 40};
  struct Variant {
    const char* name;
    biofsi::lbm::Collision collision;
    bool magic;
    // At the finest grid. Velocity: relative L2 over the profile and the period. WSS: the
    // relative amplitude error and the phase error in degrees. Each bound is the largest
    // error of the two Wo at N = 20 (the quick profile's finest grid) rounded up to the next
    // 1-2-5 step: MRT L2 2.4e-4, amplitude 5.2e-5, phase 0.0078 deg; BGK 2.4e-3 (its
    // wall slip at tau = 2), 3.4e-5, 0.034 deg (`validate_womersley --quick`). A scheme or
    // WSS-extrapolation regression crosses them; the order rows catch a lost convergence.
    // The WSS of a body-force driven channel is set by the force balance, so the slip of
    // BGK barely reaches it.
    double velocity_tolerance, amplitude_tolerance, phase_tolerance_deg;
  };
  const Variant variants[] = {{"MRT magic", biofsi::lbm::Collision::mrt, true, 5e-4, 1e-4, 0.01},
                              {"BGK", biofsi::lbm::Collision::bgk, false, 5e-3, 5e-5, 0.05}};
  for (const double wo : {0.6, 1.5}) {
    const std::string at = " Wo=" + std::string(wo == 0.6 ? "0.6" : "1.5");
    for (const auto& v : variants) {
      std::vector<double> h, e, ea, ep;
      double seconds = 0;
      for (int n : grids) {
        const womersley::Result r = womersley::run(n, wo, v.collision, v.magic);
        std::printf("  %s%s N = %d: L2 = %.3e, WSS amplitude %.3e, phase %+.4f deg (%ld steps, %.1f s)\n", v.name,
                    at.c_str(), n, r.error, r.wss_amplitude_error, r.wss_phase_error_deg, r.steps, r.seconds);
        std::fflush(stdout);
        summary.info_row(std::string(v.name) + at + " relative L2 N=" + std::to_string(n), r.error, r.seconds);
        h.push_back(1.0 / n);
        e.push_back(r.error);
        ea.push_back(r.wss_amplitude_error);
        ep.push_back(std::abs(r.wss_phase_error_deg));
        seconds += r.seconds;
      }
      const std::string name = std::string(v.name) + at;
      summary.error_row(name + " relative L2 at the finest grid", e.back(), 0, e.back(), v.velocity_tolerance);
      summary.order_row(name + " observed order", biofsi::validation::observed_order(h, e), 1.5, seconds);
      summary.error_row(name + " WSS amplitude relative error at the finest grid", ea.back(), 0, ea.back(),
                        v.amplitude_tolerance);
      summary.error_row(name + " WSS phase error (deg) at the finest grid", ep.back(), 0, ep.back(),
                        v.phase_tolerance_deg);
      summary.order_row(name + " WSS amplitude observed order", biofsi::validation::observed_order(h, ea), 1.5,
                        seconds);
    }
  }
  return summary.finish();
}
