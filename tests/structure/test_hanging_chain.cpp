// The analytic tip series of the swinging rope (eq. 96 with its time factor restored;
// INTERPRETATIONS.md: Pendulum: eq. 96 time factor).
#include <gtest/gtest.h>

#include <cmath>

#include "structure/hanging_chain.hpp"

using biofsi::structure::HangingChainSeries;

// Check values of an independent finite-difference solution for g = L = 1, theta = 0.1,
// given to 5 decimals (INTERPRETATIONS.md: Pendulum: eq. 96 time factor). They agree to 6e-6
// except at t = 2, where the series gives -0.1 (see the exact solution below): t = 2 sqrt(L/g)
// is exactly when the signal from the pivot reaches the tip, a kink that a finite-difference
// solution smooths.
TEST(HangingChainSeries, MatchesErrataCheckValues) {
  const HangingChainSeries series(1.0, 1.0, 0.1);
  EXPECT_NEAR(series.tip_displacement(0.5), 0.08750, 6e-6);
  EXPECT_NEAR(series.tip_displacement(1.0), 0.05000, 6e-6);
  EXPECT_NEAR(series.tip_displacement(2.0), -0.09994, 7e-5);
  EXPECT_NEAR(series.tip_displacement(2.5), -0.11944, 6e-6);
  EXPECT_NEAR(series.tip_displacement(5.0), 0.09922, 6e-6);
}

// Exact early-time solution: the linearised rope x_tt = g ((L - s) x_s)_s released
// straight has x_ss = 0, so every point accelerates at -g theta until the disturbance
// from the fixed pivot, travelling at c = sqrt(g (L - s)), reaches it; it reaches the
// tip at t = 2 sqrt(L/g). Until then x_tip = theta L (1 - g t^2 / (2 L)).
TEST(HangingChainSeries, TipFallsFreelyUntilThePivotSignalArrives) {
  const double length = 1.5, g = 10.0, theta = 0.01;
  const HangingChainSeries series(length, g, theta);
  const double arrival = 2.0 * std::sqrt(length / g);
  for (double f : {0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 1.0}) {
    const double t = f * arrival;
    EXPECT_NEAR(series.tip_displacement(t), theta * length * (1.0 - g * t * t / (2.0 * length)), 1e-6 * theta * length)
        << "t = " << t;
  }
}

// At t = 0 the series must reproduce the released straight rope x = theta s.
TEST(HangingChainSeries, InitialShapeIsStraightRope) {
  const double theta = 0.01, length = 2.0;
  const HangingChainSeries series(length, 10.0, theta);
  for (double s : {0.25, 0.5, 1.0, 1.5, 2.0})
    EXPECT_NEAR(series.displacement(s, 0.0), theta * s, 1e-6 * theta * length) << "s = " << s;
  EXPECT_NEAR(series.displacement(0.0, 0.3), 0.0, 1e-6 * theta * length);  // the pivot
}

TEST(HangingChainSeries, FirstPeriodAndScaling) {
  const HangingChainSeries unit(1.0, 1.0, 0.1);
  EXPECT_NEAR(unit.first_period(), 5.2255, 1e-4);  // 5.2255 sqrt(L/g)
  // Dimensional scaling: x / (theta L) depends only on t sqrt(g/L).
  const HangingChainSeries scaled(4.0, 9.0, 0.05);
  const double t = 1.3, t_scaled = t / std::sqrt(9.0 / 4.0);
  EXPECT_NEAR(scaled.tip_displacement(t_scaled) / (0.05 * 4.0), unit.tip_displacement(t) / 0.1, 1e-9);
  EXPECT_GT(unit.terms(), 1000u);  // the i^-2.5 tail needs many terms
}

TEST(HangingChainSeries, RejectsBadInput) {
  EXPECT_THROW(HangingChainSeries(0.0, 1.0, 0.1), std::invalid_argument);
  EXPECT_THROW(HangingChainSeries(1.0, 0.0, 0.1), std::invalid_argument);
}
