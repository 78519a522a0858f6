// The coupling of Fig. 2.7: who owns the force field, momentum balance of a
// coupled step, lambda refresh when points move.
#include <gtest/gtest.h>

#include <cmath>

#include "ibm/coupling.hpp"
#include "ibm/rigid_body.hpp"
#include "ibm_test_setups.hpp"

using namespace biofsi;

namespace {

Eigen::Vector3d total_unforced_momentum(const flow::Fluid& fluid) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const auto& e = fluid.extent();
  for (int z = 0; z < e.nz; ++z)
    for (int y = 0; y < e.ny; ++y)
      for (int x = 0; x < e.nx; ++x)
        p += Eigen::Map<const Eigen::Vector3d>(lattice::momentum(fluid.populations(x, y, z)).data());
  return p;
}

Eigen::Vector3d field_sum(const flow::Fluid& fluid) {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  const auto& e = fluid.extent();
  for (int z = 0; z < e.nz; ++z)
    for (int y = 0; y < e.ny; ++y)
      for (int x = 0; x < e.nx; ++x) s += Eigen::Map<const Eigen::Vector3d>(fluid.force_at(x, y, z).data());
  return s;
}

}  // namespace

TEST(Coupling, NeedsAForceField) {
  flow::FluidSetup s;
  s.extent = {8, 8, 8};
  s.forcing = lbm::Forcing::uniform;
  flow::Fluid fluid(s);
  EXPECT_THROW(ibm::Coupling c(fluid), std::invalid_argument);
}

TEST(Coupling, RejectsPointsOutsideTheWalls) {
  auto fluid = ibm::testing::small_fluid({10, 10, 10});
  ibm::Coupling c(fluid);
  EXPECT_THROW(c.add_body(ibm::sphere_points("s", 50, 3.0, {5, 5, 2})), std::invalid_argument);
  EXPECT_EQ(c.body_count(), 0u);  // the rejected body is not kept
}

// Guo forcing adds the full force to the momentum of a step, and periodic
// streaming conserves it: over one coupled step the fluid gains exactly
// sum_n F_n dV_n plus the background force times the number of cells.
TEST(Coupling, OneStepChangesTheFluidMomentumByTheSpreadForce) {
  auto fluid = ibm::testing::small_fluid({16, 14, 12}, true, true);
  ibm::Coupling c(fluid);
  auto sphere = ibm::sphere_points("s", 200, 3.0, {7.3, 6.6, 5.9});
  sphere.velocity.colwise() = Eigen::Vector3d(0.02, -0.01, 0.005);
  c.add_body(sphere);
  const Eigen::Vector3d g(1e-5, 0, -2e-5);
  c.set_background_force(g);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d before = total_unforced_momentum(fluid);
    c.step();
    const Eigen::Vector3d gained = total_unforced_momentum(fluid) - before;
    const Eigen::Vector3d expected = c.force_on_fluid(0) + g * double(fluid.extent().cells());
    EXPECT_GT(c.force_on_fluid(0).norm(), 1e-3);
    // Round-off of summing ~5e4 populations of O(0.1); a factor-2 error in
    // the forcing would show as |expected| ~ 1e-2.
    EXPECT_NEAR((gained - expected).norm(), 0.0, 2e-12) << k;
    EXPECT_NEAR((field_sum(fluid) - expected).norm(), 0.0, 2e-12) << k;
  }
}

// After the body moves, the field holds the background plus the spread at the
// new positions only (the old supports were reset), as a fresh coupling gives.
TEST(Coupling, SpreadingRewritesTheFieldAfterTheBodyMoves) {
  auto fluid = ibm::testing::small_fluid({14, 14, 14}, true, true);
  auto fresh = ibm::testing::small_fluid({14, 14, 14}, true, true);
  ibm::Coupling c(fluid), d(fresh);
  auto pts = ibm::testing::random_points(30, {4, 4, 4}, {9, 9, 9}, 21);
  const std::size_t b = c.add_body(pts);
  c.set_background_force({0, 3e-4, 0});
  c.body(b).velocity.setConstant(0.01);
  c.compute_forces();
  c.spread_forces();
  c.body(b).position.row(0).array() += 2.6;
  c.compute_forces();
  c.spread_forces();
  pts.position = c.body(b).position;
  pts.velocity.setConstant(0.01);
  d.add_body(pts);
  d.set_background_force({0, 3e-4, 0});
  d.compute_forces();
  d.spread_forces();
  for (int a = 0; a < 3; ++a)
    for (std::size_t k = 0; k < fluid.force_field(a).size(); ++k)
      ASSERT_NEAR(fluid.force_field(a)[k], fresh.force_field(a)[k], 1e-15) << a << " " << k;
  // Ghost cells stay untouched (zero).
  EXPECT_EQ(fluid.force_field(1)[std::size_t(fluid.storage().index(-1, 0, 0))], 0.0);
}

// lambda follows the points: moved by a fraction of a cell it changes and
// equals the lambda of a coupling built at the new position.
TEST(Coupling, LambdaIsRecomputedWhenPointsMove) {
  auto fluid = ibm::testing::small_fluid({16, 16, 16}, true, true);
  ibm::Coupling c(fluid);
  c.add_body(ibm::sphere_points("s", 150, 3.0, {8, 8, 8}));
  c.compute_forces();
  const Eigen::VectorXd before = c.body(0).lambda;
  c.body(0).position.row(1).array() += 0.37;
  c.compute_forces();
  const Eigen::VectorXd after = c.body(0).lambda;
  EXPECT_GT((after - before).cwiseAbs().maxCoeff(), 1e-3);
  auto other = ibm::testing::small_fluid({16, 16, 16}, true, true);
  ibm::Coupling d(other);
  d.add_body(c.body(0));
  d.compute_forces();
  EXPECT_NEAR((d.body(0).lambda - after).cwiseAbs().maxCoeff(), 0.0, 1e-13);
}

// Two bodies whose supports overlap correct each other: lambda of the pair
// is smaller than that of either alone near the contact.
TEST(Coupling, OverlappingBodiesShareTheLambdaCorrection) {
  auto fluid = ibm::testing::small_fluid({20, 14, 14}, true, true);
  ibm::Coupling pair(fluid), single(fluid);
  pair.add_body(ibm::sphere_points("a", 150, 3.0, {6.5, 7, 7}));
  pair.add_body(ibm::sphere_points("b", 150, 3.0, {12.5, 7, 7}));  // gap 0: supports overlap
  single.add_body(ibm::sphere_points("a", 150, 3.0, {6.5, 7, 7}));
  pair.compute_forces();
  single.compute_forces();
  EXPECT_LT(pair.body(0).lambda.minCoeff(), 0.8 * single.body(0).lambda.minCoeff());
}
