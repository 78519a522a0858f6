// The pair random number: symmetric in (i, j), zero mean, unit variance, no correlation
// between neighbouring pairs or successive steps (each tested at 5 standard errors).
#include <gtest/gtest.h>

#include <cmath>

#include "core/pair_random.hpp"

using namespace biofsi::core;

TEST(DpdPairRandom, SymmetricInTheTwoIds) {
  const auto key = step_key(42, 17);
  for (std::uint32_t i = 0; i < 50; ++i)
    for (std::uint32_t j = 0; j < 50; ++j) EXPECT_EQ(pair_random(i, j, key), pair_random(j, i, key));
}

TEST(DpdPairRandom, ZeroMeanUnitVarianceUncorrelated) {
  const int n = 1'000'000;
  double sum = 0, sum2 = 0, pair_corr = 0, step_corr = 0;
  for (int k = 0; k < n; ++k) {
    const std::uint32_t i = k % 1000, j = 1000 + k / 1000;
    const double xi = pair_random(i, j, step_key(7, 3));
    sum += xi, sum2 += xi * xi;
    pair_corr += xi * pair_random(i + 1, j, step_key(7, 3));
    step_corr += xi * pair_random(i, j, step_key(7, 4));
  }
  // Uniform on [-sqrt 3, sqrt 3): Var(xi) = 1, Var(xi^2) = 9/5 - 1 = 4/5.
  EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(sum2 / n, 1.0, 5.0 * std::sqrt(0.8 / n));
  EXPECT_NEAR(pair_corr / n, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(step_corr / n, 0.0, 5.0 / std::sqrt(n));
}

TEST(DpdPairRandom, BoundedBySqrt3AndDependsOnTheSeed) {
  int same = 0;
  for (std::uint32_t k = 0; k < 10000; ++k) {
    const double a = pair_random(k, k + 7, step_key(1, 0));
    EXPECT_LT(std::abs(a), std::sqrt(3.0) + 1e-15);
    same += a == pair_random(k, k + 7, step_key(2, 0));
  }
  EXPECT_EQ(same, 0);
}
