// The power-law relaxation time (eq. 108-113): the reference solve against its defining
// equation tau = 1/2 + 3 m (P / tau)^(n-1), and the kernel's table against the reference
// solve, with the fourth-order convergence of a cubic Hermite table.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "lbm/power_law_tau.hpp"

using namespace biofsi::lbm;

namespace {

// Largest relative difference in the viscosity nu = (tau - 1/2)/3 (which amplifies a
// tau error by tau / (tau - 1/2)) between the table and the reference solve, over P
// log-uniform in [1e-12, 1e2]: beyond the table's ends on both sides for these cases.
double worst_table_error(const PowerLaw& pl, int intervals) {
  const PowerLawTau table(pl, intervals);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> lnP(std::log(1e-12), std::log(1e2));
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    const double P = std::exp(lnP(gen));
    const double exact = solve_power_law_tau(P, pl);
    worst = std::max(worst, std::abs(table(P) - exact) / (exact - 0.5));
  }
  return worst;
}

}  // namespace

TEST(PowerLaw, TauSolvesTheDefiningEquation) {
  for (double n : {0.5, 0.7, 1.0, 1.5}) {
    PowerLaw pl{0.05, n, 0.5001, 1e6};
    for (double P : {1e-6, 1e-4, 1e-2}) {
      const double tau = solve_power_law_tau(P, pl);
      const double gammadot = P / tau;
      EXPECT_NEAR(tau, 0.5 + 3.0 * pl.m * std::pow(gammadot, n - 1), 1e-10 * tau) << n << " " << P;
    }
  }
}

TEST(PowerLaw, TauIsClampedToItsBounds) {
  PowerLaw thinning{0.05, 0.5, 0.51, 2.0};
  EXPECT_DOUBLE_EQ(solve_power_law_tau(0.0, thinning), 2.0);
  EXPECT_DOUBLE_EQ(solve_power_law_tau(1e-12, thinning), 2.0);
  PowerLaw thickening{0.05, 1.5, 0.51, 2.0};
  EXPECT_DOUBLE_EQ(solve_power_law_tau(0.0, thickening), 0.51);
  for (const PowerLaw& pl : {thinning, thickening}) {
    const PowerLawTau table(pl);
    EXPECT_EQ(table(0.0), solve_power_law_tau(0.0, pl));
    EXPECT_EQ(table(std::numeric_limits<double>::quiet_NaN()), solve_power_law_tau(0.0, pl));
    EXPECT_EQ(table(1e-12), solve_power_law_tau(1e-12, pl));
    EXPECT_EQ(table(1e3), solve_power_law_tau(1e3, pl));
  }
}

TEST(PowerLawTable, MatchesTheReferenceSolve) {
  // Shear-thinning and -thickening, narrow and wide clamp ranges, n close to 1 (a flat
  // table spanning hundreds of e-folds of P, cut at |ln P| = 460) and n = 1 (no table).
  for (double n : {0.3, 0.5, 0.7, 0.95, 0.999, 1.0, 1.01, 1.3, 2.0})
    for (auto bounds : {std::pair{0.51, 5.0}, std::pair{0.5001, 1e6}}) {
      const PowerLaw pl{0.05, n, bounds.first, bounds.second};
      EXPECT_LT(worst_table_error(pl, 2048), 1e-8) << "n = " << n << ", tau_max = " << bounds.second;
    }
}

TEST(PowerLawTable, ErrorFallsAtFourthOrder) {
  // Cubic Hermite interpolation with exact slopes: error ~ h^4.
  const PowerLaw pl{0.05, 0.5, 0.5001, 1e6};
  const double coarse = worst_table_error(pl, 64), fine = worst_table_error(pl, 128);
  const double order = std::log2(coarse / fine);
  EXPECT_GT(order, 3.5) << coarse << " -> " << fine;
  EXPECT_LT(order, 4.5) << coarse << " -> " << fine;
}

TEST(PowerLawTable, RejectsInvalidParameters) {
  EXPECT_THROW(PowerLawTau(PowerLaw{0.0, 0.5, 0.51, 5.0}), std::invalid_argument);
  EXPECT_THROW(PowerLawTau(PowerLaw{0.05, -1.0, 0.51, 5.0}), std::invalid_argument);
  EXPECT_THROW(PowerLawTau(PowerLaw{0.05, 0.5, 0.5, 5.0}), std::invalid_argument);
  EXPECT_THROW(PowerLawTau(PowerLaw{0.05, 0.5, 0.6, 0.6}), std::invalid_argument);
}
