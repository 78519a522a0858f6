// Rates (eq. 91/92), probabilities (eq. 89/90) and the bond spring (eq. 93) as closed forms,
// the thresholds d_on / d_off, the Bell option, parameter checks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "adhesion/rates.hpp"

using namespace biofsi::adhesion;

TEST(AdhesionRates, UnstressedRatesAtTheRestLength) {
  const AdhesionParameters p;
  EXPECT_DOUBLE_EQ(on_rate(p, p.rest_length), 1960.0);
  EXPECT_DOUBLE_EQ(off_rate(p, p.rest_length), 3.92);
}

TEST(AdhesionRates, ThesisFormDependsOnTheSquaredStretchBothWays) {
  const AdhesionParameters p;
  // l = 0.075: (l - l0)^2 = 0.0025; sigma_on 0.0025 / 2 = 0.146025, sigma_off ... = 0.0146.
  EXPECT_NEAR(on_rate(p, 0.075), 1960.0 * std::exp(-0.146025), 1e-9);
  EXPECT_NEAR(off_rate(p, 0.075), 3.92 * std::exp(0.0146), 1e-12);
  // Symmetric in l - l0 (both rates depend on (l_b - l_b0)^2 as printed; INTERPRETATIONS.md:
  // Adhesion: rate laws (eq. 91/92)).
  EXPECT_NEAR(on_rate(p, 0.0), on_rate(p, 0.05), 1e-9);
  EXPECT_NEAR(off_rate(p, 0.0), off_rate(p, 0.05), 1e-12);
}

TEST(AdhesionRates, BellRuptureGrowsExponentiallyWithTheTension) {
  AdhesionParameters p;
  p.rupture_law = RuptureLaw::bell;
  p.bell_length = 1e-5;
  // F = K_s |l - l0| = 4.67e5 * 0.05 = 23350; x_b F / kBT = 0.2335.
  EXPECT_NEAR(off_rate(p, 0.075), 3.92 * std::exp(0.2335), 1e-10);
  EXPECT_NEAR(off_rate(p, 0.0), 3.92 * std::exp(1e-5 * 4.67e5 * 0.025), 1e-10);
  EXPECT_DOUBLE_EQ(off_rate(p, p.rest_length), 3.92);
}

TEST(AdhesionRates, ProbabilitiesAreOneMinusExpOfRateTimesStepInsideTheDistances) {
  AdhesionParameters p;
  for (double l : {0.0, 0.025, 0.06, 0.0999}) {
    EXPECT_NEAR(on_probability(p, l), 1.0 - std::exp(-on_rate(p, l) * p.dt), 1e-15);
    EXPECT_NEAR(off_probability(p, l), 1.0 - std::exp(-off_rate(p, l) * p.dt), 1e-15);
  }
  // Strict thresholds as printed: l < d_on forms, l >= d_off breaks for certain.
  EXPECT_EQ(on_probability(p, p.d_on), 0.0);
  EXPECT_EQ(on_probability(p, 0.2), 0.0);
  EXPECT_GT(on_probability(p, std::nextafter(p.d_on, 0.0)), 0.0);
  EXPECT_EQ(off_probability(p, p.d_off), 1.0);
  EXPECT_LT(off_probability(p, std::nextafter(p.d_off, 0.0)), 0.01);
}

TEST(AdhesionRates, SpringForceIsMinusTheGradientOfTheEnergy) {
  const AdhesionParameters p;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  const double h = 1e-7;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d f = bond_force_on_receptor(p, d);
    Eigen::Vector3d grad;
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(a);
      grad[a] = (bond_energy(p, (d + e).norm()) - bond_energy(p, (d - e).norm())) / (2 * h);
    }
    EXPECT_LT((f + grad).norm(), 1e-6 * (1.0 + f.norm())) << d.transpose();
    // eq. 93: magnitude K_s |l - l0| along the bond.
    EXPECT_NEAR(f.norm(), p.spring_constant * std::abs(d.norm() - p.rest_length), 1e-8);
  }
}

TEST(AdhesionRates, BadParametersAreRejectedWithTheFieldName) {
  auto message = [](AdhesionParameters p) {
    try {
      p.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  AdhesionParameters p;
  p.d_on = 0.0;
  EXPECT_NE(message(p).find("d_on"), std::string::npos);
  p = {};
  p.d_off = 0.05;
  EXPECT_NE(message(p).find("d_off"), std::string::npos);
  p = {};
  p.dt = -1.0;
  EXPECT_NE(message(p).find("dt"), std::string::npos);
  p = {};
  p.k_on0 = NAN;
  EXPECT_NE(message(p).find("k_on0"), std::string::npos);
  EXPECT_EQ(message(AdhesionParameters{}), "no exception");
}
