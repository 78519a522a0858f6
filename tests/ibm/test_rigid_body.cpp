// Saff-Kuijlaars sphere points, rigid translation, oscillation kinematics and
// the momentum of the fluid inside the sphere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ibm/rigid_body.hpp"
#include "ibm_test_setups.hpp"

using namespace biofsi;

TEST(SaffKuijlaars, PointsLieOnTheSphereFromPoleToPoleAndAreEvenlySpread) {
  const int n = 4000;
  const Eigen::Matrix3Xd X = ibm::saff_kuijlaars_sphere(n);
  for (int k = 0; k < n; ++k) ASSERT_NEAR(X.col(k).norm(), 1.0, 1e-14);
  EXPECT_NEAR((X.col(0) - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-14);
  EXPECT_NEAR((X.col(n - 1) - Eigen::Vector3d(0, 0, 1)).norm(), 0, 1e-14);
  // Equal-area bands in z: the centroid vanishes to O(1/n).
  EXPECT_LT(X.rowwise().mean().norm(), 1.0 / n);
  // Nearest-neighbour distances are near the spacing sqrt(4 pi / n) of an even
  // covering, with no clusters and no holes, except next to the poles, where the
  // spiral (phi_1 = phi_n = 0) leaves the first two points 0.56 spacings apart
  // and the third at 0.80 (measured independently in Python for n = 160, 640,
  // 4000: 0.565/0.800, 0.565/0.799, 0.564/0.798; all others within 0.89-1.03).
  std::vector<double> nn(std::size_t(n), 1e9);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) nn[std::size_t(i)] = std::min(nn[std::size_t(i)], (X.col(i) - X.col(j)).norm());
  const double spacing = std::sqrt(4 * std::numbers::pi / n);
  EXPECT_NEAR(nn[0] / spacing, 0.564, 0.01);
  EXPECT_NEAR(nn[2] / spacing, 0.798, 0.01);
  const auto [lo, hi] = std::minmax_element(nn.begin() + 3, nn.end() - 3);
  EXPECT_GT(*lo, 0.88 * spacing);
  EXPECT_LT(*hi, 1.05 * spacing);
  EXPECT_THROW(ibm::saff_kuijlaars_sphere(1), std::invalid_argument);
}

TEST(SpherePoints, VolumesAddUpToTheShellOfOneCell) {
  const auto s = ibm::sphere_points("s", 640, 8.0, {20, 21, 22});
  EXPECT_NEAR(s.volume.sum(), 4 * std::numbers::pi * 64.0, 1e-10);
  for (Eigen::Index k = 0; k < s.size(); ++k)
    ASSERT_NEAR((s.position.col(k) - Eigen::Vector3d(20, 21, 22)).norm(), 8.0, 1e-12);
}

TEST(RigidTranslation, PlacesTheShapeAndGivesEveryPointTheVelocity) {
  auto s = ibm::sphere_points("s", 100, 4.0, {10, 10, 10});
  const Eigen::Matrix3Xd shape = s.position;
  const ibm::RigidTranslation rigid(s, {10, 10, 10});
  rigid.place(s, {11.5, 9, 10.25}, {0.01, 0, -0.02});
  EXPECT_NEAR((s.position - (shape.colwise() + Eigen::Vector3d(1.5, -1, 0.25))).norm(), 0, 1e-13);
  for (Eigen::Index k = 0; k < s.size(); ++k) ASSERT_EQ(s.velocity.col(k), Eigen::Vector3d(0.01, 0, -0.02));
}

TEST(OscillatingTranslation, DisplacementVelocityAccelerationAreDerivatives) {
  const ibm::OscillatingTranslation m{0.05, 0.01, Eigen::Vector3d(0, 1, 0)};
  const double dt = 1e-3;
  for (double t : {0.0, 37.0, 200.0}) {
    const Eigen::Vector3d v = (m.displacement(t + dt) - m.displacement(t - dt)) / (2 * dt);
    const Eigen::Vector3d a = (m.velocity(t + dt) - m.velocity(t - dt)) / (2 * dt);
    EXPECT_NEAR((v - m.velocity(t)).norm(), 0, 1e-9);
    EXPECT_NEAR((a - m.acceleration(t)).norm(), 0, 1e-9);
  }
  EXPECT_NEAR(m.velocity(0).y(), 0.05, 1e-15);
  EXPECT_NEAR(m.displacement(0).norm(), 0, 1e-15);
}

// A uniform flow: the momentum inside is rho u times the number of nodes
// within R, counted here by brute force over the whole grid.
TEST(FluidMomentum, InsideSphereCountsTheNodesWithinTheRadius) {
  auto fluid = ibm::testing::small_fluid({20, 20, 20}, true, true);
  fluid.initialize_uniform(1.02, {0.01, -0.005, 0.002});
  const Eigen::Vector3d c(9.3, 10.1, 8.7);
  const double R = 4.6;
  int count = 0;
  for (int z = 0; z < 20; ++z)
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 20; ++x) count += (Eigen::Vector3d(x, y, z) - c).norm() <= R;
  const Eigen::Vector3d p = ibm::fluid_momentum_inside_sphere(fluid, c, R);
  EXPECT_NEAR((p - 1.02 * count * Eigen::Vector3d(0.01, -0.005, 0.002)).norm(), 0, 1e-13);
  EXPECT_GT(count, 300);
}
