// The basal spring law M(theta) = lever (k theta + alpha theta |theta|) (eq. 76/104 read
// as a moment balance; INTERPRETATIONS.md: Cilium: basal spring as a moment balance).
#include <gtest/gtest.h>

#include "structure/basal_spring.hpp"

using biofsi::structure::BasalSpring;
using biofsi::structure::SpringUnits;

TEST(BasalSpring, MomentIsOddAndQuadraticTermFollowsTheta) {
  const BasalSpring s{2.0, 0.5, SpringUnits::MomentPerRadian};
  EXPECT_DOUBLE_EQ(s.moment(0.3, 7.0), 2.0 * 0.3 + 0.5 * 0.09);
  EXPECT_DOUBLE_EQ(s.moment(-0.3, 7.0), -s.moment(0.3, 7.0));
  EXPECT_DOUBLE_EQ(s.moment(0.0, 7.0), 0.0);
}

TEST(BasalSpring, ForceAtLengthMultipliesByTheLength) {
  const BasalSpring per_radian{4.6e-12, -1e-10, SpringUnits::MomentPerRadian};
  const BasalSpring at_length{4.6e-12, -1e-10, SpringUnits::ForceAtLength};
  const double length = 6e-6;
  for (double theta : {-0.2, 0.01, 0.3})
    EXPECT_DOUBLE_EQ(at_length.moment(theta, length), length * per_radian.moment(theta, length));
}

TEST(BasalSpring, StiffnessAndEnergyAreConsistentDerivatives) {
  const BasalSpring s{1.5, -0.7, SpringUnits::ForceAtLength};
  const double length = 2.0, h = 1e-6;
  for (double theta : {-0.8, -0.1, 0.05, 0.6}) {
    const double dm = (s.moment(theta + h, length) - s.moment(theta - h, length)) / (2 * h);
    const double de = (s.energy(theta + h, length) - s.energy(theta - h, length)) / (2 * h);
    EXPECT_NEAR(s.stiffness(theta, length), dm, 1e-8) << theta;
    EXPECT_NEAR(s.moment(theta, length), de, 1e-8) << theta;
  }
}

// The literal Resnick constants (Table 4.1): M peaks at k / (2 |alpha|) = 0.023 rad and
// stops resisting beyond k / |alpha| = 0.046 rad.
TEST(BasalSpring, ResnickConstantsStopRestoringBeyondTwoPointSixDegrees) {
  const BasalSpring s{4.6e-12, -1e-10, SpringUnits::ForceAtLength};
  const double length = 6e-6;
  EXPECT_NEAR(s.stiffness(0.023, length), 0.0, 1e-13 * length);
  EXPECT_TRUE(s.is_restoring(0.04, length));
  EXPECT_FALSE(s.is_restoring(0.05, length));
  EXPECT_FALSE(s.is_restoring(-0.248, length));  // the thesis's 14.2 degrees
}
