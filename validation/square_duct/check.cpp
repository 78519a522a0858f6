// Validation: fully developed flow in a square duct (White, Viscous Fluid Flow, eq. 3-48),
// a channel flow with a two-dimensional cross-section: the bounce-back walls meet at the
// corners, where the plates of validate_poiseuille have none.
//  1. The exact series (duct_exact.hpp) against a published number it did not produce:
//     the Fanning friction factor of the square duct, f Re = 2 g a^2 / (nu U_mean) = 14.22708
//     (Shah & London 1978, Table 40), from the series' mean over the cross-section.
//  2. The lattice solution (duct_case.hpp: 1 x H x H, body force, started at rest) against
//     the series: relative L2 over the cross-section at H = 8..24 (quick) or 8..64 (full) at
//     tau = 0.8, BGK, MRT with the thesis rates and MRT with the magic rates; the observed
//     order must be >= 1.8 as for the plates, and MRT magic at the finest grid within the
//     thesis' channel tolerance 1e-3 (3.1).
#include <cstdio>
#include <string>
#include <vector>

#include "duct_case.hpp"

using namespace biofsi;
using biofsi::validation::Summary;

namespace {

// The series' f Re by the midpoint rule on an n x n grid of the unit duct (a = 1/2, g/nu = 1).
double series_friction_factor(int n) {
  double sum = 0;
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k) sum += validation::square_duct::exact_velocity((j + 0.5) / n, (k + 0.5) / n, 1, 1);
  const double mean = sum / (double(n) * n);
  return 2 * 0.25 / mean;
}

}  // namespace

int main(int argc, char** argv) {
  Summary summary("square_duct", validation::parse_options(argc, argv));
  {
    const validation::Stopwatch clock;
    const double fre = series_friction_factor(400), published = 14.22708;
    // The midpoint rule's O(1/n^2) error at n = 400 is ~1e-6 of the mean (n = 800 gives
    // 14.227051); 1e-4 leaves room for it and catches a wrong coefficient or sign of a term
    // (dropping the second term alone moves f Re by 4e-3).
    summary.error_row("series f Re (Shah & London 14.22708)", fre, published, std::abs(fre / published - 1), 1e-4,
                      clock.seconds());
  }
  const std::vector<int> sizes = summary.quick() ? std::vector<int>{8, 12, 16, 24} : std::vector<int>{8, 16, 32, 64};
  struct Variant {
    const char* name;
    lbm::Collision collision;
    bool magic;
  };
  const Variant variants[] = {{"bgk", lbm::Collision::bgk, false},
                              {"mrt(thesis rates)", lbm::Collision::mrt, false},
                              {"mrt(magic)", lbm::Collision::mrt, true}};
  const double tau = 0.8, u_centre = 0.01;
  for (const auto& v : variants) {
    std::vector<double> h, e;
    double seconds = 0;
    for (int H : sizes) {
      // 1e-10 of the profile: far below the smallest error of the series (> 1e-6).
      const auto stop = validation::poiseuille::viscous_time_criterion(H, tau, 1e-10);
      const auto r = validation::square_duct::run(v.collision, H, tau, u_centre, v.magic, stop);
      std::printf("  %s H = %d: L2 = %.3e (%ld steps, %.2f s)\n", v.name, H, r.error, r.steps, r.seconds);
      summary.info_error_row(std::string("L2(u - series) ") + v.name + " tau=0.8 H=" + std::to_string(H), r.error, 0.0,
                             r.error, r.seconds);
      h.push_back(1.0 / H);
      e.push_back(r.error);
      seconds += r.seconds;
    }
    summary.order_row(std::string("order ") + v.name + " tau=0.8", validation::observed_order(h, e), 1.8, seconds);
    if (v.magic)
      summary.error_row(std::string("L2(u - series) ") + v.name + " at the finest grid", e.back(), 0.0, e.back(), 1e-3);
  }
  return summary.finish();
}
