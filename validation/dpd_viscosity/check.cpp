// Viscosity of the thesis DPD fluid by reverse periodic Poiseuille flow (method in
// solver/dpd/viscometry.hpp), against the Fan et al. kinetic-theory formula.
//
// The fluid is Table 6.1's: n = 3, gamma = 4.5, kBT = 1, r_c = 1, w_D = (1 - r)^(1/2),
// with a = 25 (the thesis does not state a; 25 = 75 kBT / (n r_c) is the Groot-Warren
// water value for n = 3), dt = 0.01 and lambda = 0.5; a second (and, in the full run, a
// third) gamma shows how eta follows the friction.
//
// Tolerances:
// * eta vs Fan et al.: 25%. The formula (solver/dpd/viscosity.hpp; INTERPRETATIONS.md: DPD:
//   number density and viscosity) leaves out the
//   conservative force (its collisional stress) and assumes an ideal-gas pair structure;
//   at a = 25 both are O(10-20%) corrections of opposite trend in gamma (measured in the
//   full run: +19% at gamma = 2.25, +14% at 4.5, -1% at 9). The measured eta is the number
//   to use: for the thesis fluid 1.62(1), not 1.43.
// * parabola rms residual / u_max: 5% (Newtonian within the noise, ~1% measured).
// * peculiar kBT: 3 block errors + 1%, the modified velocity-Verlet's O(dt) temperature
//   error at dt = 0.01 (+0.47(12)% in equilibrium, tests/dpd/test_temperature.cpp).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dpd/viscometry.hpp"
#include "dpd/viscosity.hpp"
#include "summary.hpp"

using namespace biofsi::dpd;
namespace bv = biofsi::validation;

int main(int argc, char** argv) {
  bv::Summary summary("dpd_viscosity", bv::parse_options(argc, argv));
  // Quick: 3072 particles, 8 blocks of 20 time units per gamma (~25 s each on one core).
  // Full: 6000 particles, 8 blocks of 40 time units, three gammas (~4-5 min on one core).
  ReversePoiseuilleSetup setup;
  if (!summary.quick()) {
    setup.box = Vec3(10, 10, 20);
    setup.warm_up = 60.0;
    setup.blocks = 8;
    setup.block_time = 40.0;
    setup.bins = 80;
  }
  const std::vector<double> gammas =
      summary.quick() ? std::vector<double>{4.5, 9.0} : std::vector<double>{2.25, 4.5, 9.0};
  for (double gamma : gammas) {
    Parameters fluid;
    fluid.pairs = InteractionTable(1, 25.0, gamma);
    fluid.seed = 1000 + static_cast<std::uint64_t>(gamma * 4);
    const ViscosityMeasurement m = reverse_poiseuille_viscosity(fluid, setup);
    const double fan = fan_viscosity(fluid.weight_exponent, gamma, setup.density, fluid.kBT, fluid.cutoff, fluid.mass);
    char tag[32];
    std::snprintf(tag, sizeof tag, "gamma=%.2f ", gamma);
    std::printf("gamma %.2f: eta = %.4f +- %.4f (fitted 1 r_c from the reversals %.4f +- %.4f; "
                "Fan %.4f), kBT = %.5f +- %.5f, u_max %.3f, rms fit residual %.4f u_max, %.1f s\n",
                gamma, m.eta.mean, m.eta.error, m.eta_away_from_reversals.mean, m.eta_away_from_reversals.error, fan,
                m.temperature.mean, m.temperature.error, m.u_max, m.residual, m.seconds);
    const std::string t = tag;
    summary.info_row(t + "eta measured", m.eta.mean, m.seconds);
    summary.info_row(t + "eta standard error (blocks)", m.eta.error);
    summary.info_row(t + "eta fitted 1 r_c from reversals", m.eta_away_from_reversals.mean);
    summary.error_row(t + "eta vs Fan et al. (rel)", m.eta.mean, fan, std::abs(m.eta.mean - fan) / fan, 0.25);
    summary.error_row(t + "parabola rms residual / u_max", m.residual, 0.0, m.residual, 0.05);
    summary.error_row(t + "kBT (peculiar)", m.temperature.mean, fluid.kBT, std::abs(m.temperature.mean - fluid.kBT),
                      3.0 * m.temperature.error + 0.01);
    summary.info_row(t + "kBT standard error (blocks)", m.temperature.error);
  }
  return summary.finish();
}
