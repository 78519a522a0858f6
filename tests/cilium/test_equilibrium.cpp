// The pieces of the steady coupled solve (cilium/equilibrium.hpp); the solve itself is
// checked in validation/cilium_grid (the coupled time-stepping from it stays put) and
// validation/cilium_equilibrium (the time-stepping comes to it).
#include <gtest/gtest.h>

#include <stdexcept>

#include "cilium/channel.hpp"
#include "cilium/equilibrium.hpp"

using namespace biofsi::cilium;

namespace {
PhysicalParameters steady() {
  PhysicalParameters p;
  p.reynolds_peak = 0.02;
  p.womersley = 0;
  return p;
}
Resolution coarse() {
  Resolution r;
  r.cells_per_length = 10;
  r.tau = 0.8;
  return r;
}
}  // namespace

TEST(CiliumEquilibrium, RefusesAnOscillatingDriveAndAChannelWithoutCilium) {
  PhysicalParameters oscillating = steady();
  oscillating.womersley = 0.6;
  CiliumChannel with_sine(oscillating, coarse());
  EXPECT_THROW(solve_equilibrium(with_sine), std::invalid_argument);
  PhysicalParameters bare = steady();
  bare.with_cilium = false;
  CiliumChannel without(bare, coarse());
  EXPECT_THROW(solve_equilibrium(without), std::invalid_argument);
}

// A held step leaves the cilium where it is, and the load it reports is exactly what the
// fluid got back: sum_i load_i l_i = -(total force spread into the fluid).
TEST(CiliumEquilibrium, HeldCiliumStaysAndItsLoadBalancesTheFluidForce) {
  CiliumChannel channel(steady(), coarse());
  Eigen::Matrix3Xd bent = channel.filament().positions();
  for (Eigen::Index i = 1; i < bent.cols(); ++i) bent(0, i) += 0.02 * double(i * i);  // bent along the flow
  channel.place_cilium(bent);
  for (int k = 0; k < 200; ++k) channel.step_held();
  EXPECT_EQ((channel.filament().positions() - bent).norm(), 0.0);
  EXPECT_EQ(channel.filament().velocities().norm(), 0.0);
  const Eigen::Matrix3Xd load = channel.cilium_load();
  Eigen::Vector3d on_cilium = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < load.cols(); ++i) on_cilium += load.col(i) * channel.filament().lumped_length(i);
  const Eigen::Vector3d on_fluid = channel.coupling().force_on_fluid(0);
  EXPECT_GT(on_cilium.x(), 0) << "the flow drags the cilium downstream";
  EXPECT_LT((on_cilium + on_fluid).norm(), 1e-12 * on_fluid.norm());
}
