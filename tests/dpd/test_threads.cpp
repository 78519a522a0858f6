// Trajectories are bitwise identical for 1 and 2 threads: the pair random numbers are keyed
// by (ids, step, seed) and each particle sums its own neighbours in a fixed order.
#include <gtest/gtest.h>
#include <omp.h>

#include <memory>

#include "dpd/initial_state.hpp"
#include "dpd/parallel.hpp"
#include "dpd/simulation.hpp"
#include "dpd/walls.hpp"

using namespace biofsi::dpd;

namespace {

Particles run_with_threads(int threads) {
  omp_set_num_threads(threads);
  Parameters par;
  par.sort_every = 2;                                    // exercise the reordering too
  const Box box(Vec3(16, 16, 22), {true, true, false});  // 16896 >= kParallelThreshold
  Particles start = random_fluid(box, 3.0, 1.0, 1.0, 3);
  EXPECT_TRUE(use_threads(start.size()));
  auto walls = std::make_shared<PlanarWalls>(2, 0.0, 22.0);
  Simulation sim(box, par, start);
  sim.set_reflecting_boundary(walls);
  sim.set_body_force(Vec3(0.05, 0, 0));
  sim.set_body_force_field([](const Vec3& r) { return Vec3(0, 0.01 * r.z(), 0); });
  sim.run(60);
  // Compare in id order: the order of the arrays is the same too, but ids are the names.
  Particles p = sim.particles();
  std::vector<std::uint32_t> order(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) order[p.id[i]] = static_cast<std::uint32_t>(i);
  p.permute(order);
  return p;
}

}  // namespace

TEST(DpdThreads, OneAndTwoThreadsGiveBitwiseIdenticalTrajectories) {
  const int saved = omp_get_max_threads();
  const Particles one = run_with_threads(1);
  const Particles two = run_with_threads(2);
  omp_set_num_threads(saved);
  ASSERT_EQ(one.size(), two.size());
  EXPECT_EQ(one.x, two.x);
  EXPECT_EQ(one.y, two.y);
  EXPECT_EQ(one.z, two.z);
  EXPECT_EQ(one.vx, two.vx);
  EXPECT_EQ(one.vy, two.vy);
  EXPECT_EQ(one.vz, two.vz);
  EXPECT_EQ(one.id, two.id);
}
