// The chapter-6 system on a small straight vessel (D = 8, a cell of d = 5): the membrane
// keeps plasma and cytoplasm apart (no leaks), conserves its area and volume at rest, and
// the body force carries the cell downstream.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ctc/system.hpp"

using namespace biofsi::ctc;

TEST(CtcSystem, CellAtRestKeepsItsFluidsApartAndItsShape) {
  CtcParameters p = small_straight_case();
  p.fluid.force_density = 0.0;
  CtcSystem system(p);
  EXPECT_EQ(system.leaks(), 0);
  const CellState start = system.cell_state();
  EXPECT_NEAR(start.centre.z(), 4.0, 1e-9);
  for (int n = 0; n < 300; ++n) system.step();
  const CellState end = system.cell_state();
  EXPECT_EQ(system.leaks(), 0);
  EXPECT_NEAR(end.area / start.area, 1.0, 0.01);
  EXPECT_NEAR(end.volume / start.volume, 1.0, 0.01);
  EXPECT_LT((end.centre - start.centre).norm(), 0.2);  // Brownian only
}

TEST(CtcSystem, BodyForceCarriesTheCellDownstream) {
  CtcParameters p = small_straight_case();
  p.fluid.force_density = 30.0;  // 10 per particle: v ~ 10 t at first
  CtcSystem system(p);
  for (int n = 0; n < 300; ++n) system.step();
  const CellState s = system.cell_state();
  EXPECT_EQ(system.leaks(), 0);
  // After t = 0.3 the free acceleration would give v = 3; the walls' drag keeps it below.
  EXPECT_GT(s.velocity.y(), 1.0);
  EXPECT_LT(s.velocity.y(), 3.1);
  EXPECT_GT(s.travelled, 0.1);
  EXPECT_LT(std::abs(s.velocity.x()) + std::abs(s.velocity.z()), 0.3 * s.velocity.y());
}

TEST(CtcSystem, WallContactOfTheReleasedCell) {
  CtcParameters p = small_straight_case();  // the cell on the axis of a D = 8 tube
  const CtcSystem system(p);
  const Eigen::Matrix3Xd x = system.vertex_positions();
  double widest = 0;  // the largest vertex distance from the axis (x = 0, z = D/2)
  for (Eigen::Index k = 0; k < x.cols(); ++k) widest = std::max(widest, std::hypot(x(0, k), x(2, k) - 4.0));
  const CtcSystem::WallContact near = system.wall_contact(1.0);
  EXPECT_NEAR(near.min_distance, 4.0 - widest, 1e-9);
  EXPECT_GT(near.min_distance, 1.0);
  EXPECT_EQ(near.area, 0.0);
  EXPECT_EQ(near.free_receptors, 0);
  // Everything is within a reach wider than the tube: the whole membrane.
  EXPECT_NEAR(system.wall_contact(100.0).area / system.cell_state().area, 1.0, 1e-12);
}

TEST(CtcSystem, ContactModelSetsTheVertexPairs) {
  CtcParameters p = small_straight_case();
  p.cell.membrane_repulsion = 30.0;
  p.cell.membrane_wall_repulsion = 321.0;
  p.cell.membrane_wall_friction = 0.5;
  const CtcSystem system(p);
  const auto& pairs = system.fluid().parameters().pairs;
  EXPECT_EQ(pairs.a(vertex, wall), 321.0);
  EXPECT_EQ(pairs.a(wall, vertex), 321.0);
  EXPECT_EQ(pairs.gamma(vertex, wall), 0.5);
  for (int fluid : {plasma, cytoplasm}) {
    EXPECT_EQ(pairs.a(vertex, fluid), 30.0);
    EXPECT_EQ(pairs.gamma(vertex, fluid), p.cell.membrane_friction);
  }
  EXPECT_EQ(pairs.a(plasma, wall), p.fluid.repulsion);  // the fluid keeps its own a
  EXPECT_EQ(pairs.a(vertex, vertex), 0.0);
}
