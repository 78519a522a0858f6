// Power-law channel (thesis 5.2, eq. 108-115): a body force between two
// half-way bounce-back plates, BGK as in the thesis, Re_PL = u0^(2-n) D^n / m
// = 0.3 (eq. 114), n = 0.5, 1, 1.5, against
//   U(z) = (f/m)^(1/n) n/(n+1) [ (D/2)^((n+1)/n) - |D/2 - z'|^((n+1)/n) ]  (eq. 115)
// with z' = z + 1/2 and the force f an acceleration (INTERPRETATIONS.md: Power-law:
// channel profile (eq. 115)). The shear rate comes from the forcing-corrected
// non-equilibrium moments (eq. 112; INTERPRETATIONS.md: LBM: strain rate and stress with
// a body force).
// Diffusive scaling u0 = U/D keeps the wall viscosity, hence tau, fixed under
// refinement. tau is bounded to [0.51, 10]: for n < 1 the centre (zero shear)
// hits tau_max, for n > 1 tau_min; both bounds are reported.
// Tolerance: relative L2 <= 1e-2 at the finest grid. The profile is not
// smooth at the centre for n = 1.5 (|z|^(5/3)) and clipped there for n = 0.5,
// so the order threshold is 1.5, not 2 (measured: 1.9-2.0).
#include <cmath>
#include <cstdio>

#include "channel.hpp"
#include "summary.hpp"

using namespace biofsi;

namespace {

struct Result {
  double error, seconds, tau_lo, tau_hi;
};

Result run(double n, int D, double U) {
  const double u0 = U / D, Re = 0.3;
  const double m = std::pow(u0, 2 - n) * std::pow(double(D), n) / Re;
  // eq. 115 at the centre gives u0 = (f/m)^(1/n) n/(n+1) (D/2)^((n+1)/n).
  const double f = m * std::pow(u0 * (n + 1) / n / std::pow(D / 2.0, (n + 1) / n), n);
  flow::FluidSetup s;
  s.extent = {1, 1, D};
  s.collision = lbm::Collision::bgk;
  s.forcing = lbm::Forcing::uniform;
  s.viscosity = lbm::Viscosity::power_law;
  s.params.power_law = {m, n, 0.51, 10.0};
  s.params.force = {f, 0, 0};
  validation::bounce_back_plates(s);
  validation::Stopwatch clock;
  flow::Fluid fluid(s);
  fluid.initialize_uniform(1.0, {0, 0, 0});
  validation::run_to_steady(fluid, 0, 0, 1e-10, 2000000, 1000);
  const double err = validation::relative_l2(fluid, 0, 0, [&](int z) {
    const double zp = z + 0.5, e = (n + 1) / n;
    return std::pow(f / m, 1 / n) * n / (n + 1) * (std::pow(D / 2.0, e) - std::pow(std::abs(D / 2.0 - zp), e));
  });
  double lo = 1e30, hi = 0;
  for (int z = 0; z < D; ++z) {
    lo = std::min(lo, fluid.local_tau(0, 0, z));
    hi = std::max(hi, fluid.local_tau(0, 0, z));
  }
  return {err, clock.seconds(), lo, hi};
}

}  // namespace

int main(int argc, char** argv) {
  validation::Summary summary("power_law_channel", validation::parse_options(argc, argv));
  const std::vector<int> sizes = summary.quick() ? std::vector<int>{12, 16, 24} : std::vector<int>{16, 32, 64, 96};
  const double U = 0.032;  // u0 = U/D: 1e-3 at D = 32, wall tau ~ 0.7-1.1
  for (double n : {0.5, 1.0, 1.5}) {
    char tag[32];
    std::snprintf(tag, sizeof tag, "n=%.1f", n);
    std::vector<double> hs, errs;
    double total = 0;
    for (int D : sizes) {
      const auto r = run(n, D, U);
      hs.push_back(1.0 / D);
      errs.push_back(r.error);
      total += r.seconds;
      const bool finest = D == sizes.back();
      summary.error_row(std::string("L2(u) ") + tag + " D=" + std::to_string(D), r.error, 0.0, r.error,
                        finest ? 1e-2 : 1e-1, r.seconds);
      if (finest) {
        summary.info_row(std::string("tau min ") + tag, r.tau_lo);
        summary.info_row(std::string("tau max ") + tag, r.tau_hi);
      }
    }
    summary.order_row(std::string("order ") + tag, validation::observed_order(hs, errs), 1.5, total);
  }
  return summary.finish();
}
