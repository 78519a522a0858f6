// Wall geometries (signed distance, normal), the reflecting boundary, the wall filling,
// and the profile diagnostics on configurations with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "dpd/diagnostics.hpp"
#include "dpd/initial_state.hpp"
#include "dpd/simulation.hpp"
#include "dpd/walls.hpp"

using namespace biofsi::dpd;

TEST(DpdWalls, PlanarAndTubeSignedDistances) {
  const PlanarWalls slit(2, 1.0, 5.0);
  EXPECT_DOUBLE_EQ(slit.signed_distance(Vec3(0, 0, 2.0)), -1.0);
  EXPECT_DOUBLE_EQ(slit.signed_distance(Vec3(0, 0, 5.5)), 0.5);
  EXPECT_DOUBLE_EQ(slit.signed_distance(Vec3(0, 0, 0.25)), 0.75);
  EXPECT_EQ(slit.outward_normal(Vec3(0, 0, 1.1)), Vec3(0, 0, -1));
  const StraightTube tube(0, Vec3(0, 3, 3), 2.0);
  EXPECT_NEAR(tube.signed_distance(Vec3(7, 3, 4)), -1.0, 1e-15);
  EXPECT_NEAR(tube.signed_distance(Vec3(-2, 6, 7)), 3.0, 1e-15);
  EXPECT_NEAR((tube.outward_normal(Vec3(1, 4, 4)) - Vec3(0, 1, 1) / std::sqrt(2.0)).norm(), 0, 1e-15);
  // The default (finite-difference) normal agrees with the analytic one.
  EXPECT_NEAR((tube.WallGeometry::outward_normal(Vec3(1, 4.2, 3.7)) - tube.outward_normal(Vec3(1, 4.2, 3.7))).norm(), 0,
              1e-8);
  EXPECT_THROW(StraightTube(3, Vec3::Zero(), 1.0), std::invalid_argument);
  EXPECT_THROW(PlanarWalls(1, 2.0, 2.0), std::invalid_argument);
}

TEST(DpdWalls, ReflectionKeepsParticlesInsideAndReversesVelocity) {
  Parameters par;
  par.pairs = InteractionTable(1, 0.0, 0.0);  // free particles: only the wall acts
  par.kBT = 0.0;
  const Box box(Vec3(4, 4, 6), {true, true, false});
  Particles one;
  one.add(Vec3(2, 2, 4.98), Vec3(0.3, 0, 5.0));
  Simulation sim(box, par, one);
  sim.set_reflecting_boundary(std::make_shared<PlanarWalls>(2, 1.0, 5.0));
  sim.step();  // z would be 5.03: mirrored to 4.97
  EXPECT_NEAR(sim.particles().z[0], 4.97, 1e-12);
  EXPECT_NEAR(sim.particles().vz[0], -5.0, 1e-12);
  EXPECT_NEAR(sim.particles().vx[0], -0.3, 1e-12);  // bounce-back: every component
  sim.run(200);
  EXPECT_GT(sim.particles().z[0], 1.0);
  EXPECT_LT(sim.particles().z[0], 5.0);
}

TEST(DpdWalls, FillClassifiesFluidAndWallAtTheSnapshotDensity) {
  Parameters par;
  const Vec3 cell(4, 4, 4);
  const Particles snapshot = random_fluid(Box(cell), 3.0, 1.0, 1.0, 8);
  const Box box(Vec3(8, 8, 12), {true, true, false});
  const PlanarWalls slit(2, 1.0, 11.0);
  const Particles p = fill_with_walls(snapshot, cell, box, slit, 1.0);
  std::size_t fluid = 0, wall = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double phi = slit.signed_distance(p.position(i));
    if (p.frozen[i]) {
      ++wall;
      EXPECT_GE(phi, 0.0);
      EXPECT_LT(phi, 1.0);
      EXPECT_EQ(p.velocity(i), Vec3::Zero());
      EXPECT_EQ(p.type[i], 1);
    } else {
      ++fluid;
      EXPECT_LT(phi, 0.0);
    }
  }
  // All snapshot particles of the 2 x 2 x 3 tiles of 192 lie in 0 < z < 12, so none is
  // dropped; the fluid holds ~10/12 of them (binomial spread ~ 16).
  EXPECT_EQ(fluid + wall, 12u * 192u);
  EXPECT_NEAR(double(fluid), 12 * 192 * 10.0 / 12.0, 80.0);
  EXPECT_THROW(fill_with_walls(snapshot, Vec3(3, 4, 4), box, slit, 1.0), std::invalid_argument);
}

TEST(DpdDiagnostics, ProfilesAndTemperatureOfAKnownConfiguration) {
  // Two particles per bin along z, velocities u(z) +- 0.5 in x: density 2 / bin volume
  // and mean u(z) per bin; the peculiar temperature removes u(z) exactly.
  const Box box(Vec3(2, 2, 4));
  Particles p;
  for (int k = 0; k < 4; ++k) {
    const double u = 0.1 * k;
    p.add(Vec3(1, 1, k + 0.5), Vec3(u + 0.5, 0, 0));
    p.add(Vec3(0.5, 1.5, k + 0.5), Vec3(u - 0.5, 0, 0));
  }
  ProfileSampler s = ProfileSampler::along_axis(box, 2, 4);
  s.sample(p);
  s.sample(p);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(s.density()[k], 2.0 / 4.0, 1e-15);
    EXPECT_NEAR(s.velocity(0)[k], 0.1 * k, 1e-15);
  }
  // Over two identical samples each bin has n = 4 and S2 - S1^2/n = 4 * 0.25 = 1.
  EXPECT_NEAR(s.temperature(1.0), 4.0 / (3.0 * 4 * 3), 1e-15);
  EXPECT_NEAR(s.near_wall_density_deviation(0.0, 1.0, 0.5), 0.0, 1e-15);
  // About the mean velocity 0.15: sum |v - V|^2 = 2 sum_k (u_k - 0.15)^2 + 8 * 0.25 = 2.1.
  EXPECT_NEAR(kinetic_temperature(p, 2.0), 2.0 * 2.1 / (3.0 * 7), 1e-14);
}
