// save_state/load_state (ctc/transit_state.hpp): a transit saved after k steps and loaded
// into a freshly built system continues bit for bit: after N steps in all every particle's
// position and velocity, the bonds and the sampler's sums equal those of the run that never
// stopped.
#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

#include "ctc/transit_state.hpp"

using namespace biofsi::ctc;

namespace {

// The small vessel with the cell released near the wall and bonds that reach far (d_on = 1)
// with length-independent rates on soft springs, so that bonds form within a few tens of steps.
CtcParameters bonding_case() {
  CtcParameters p = small_straight_case();
  p.adhesion = true;
  p.cell.release_height = 3.05;
  p.bonds.d_on = 1.0;
  p.bonds.d_off = 1.5;
  p.bonds.k_on0 = 1e4;
  p.bonds.sigma_on = p.bonds.sigma_off = 0.0;  // rates that do not depend on the length
  p.bonds.spring_constant = 100.0;
  return p;
}

void advance(CtcSystem& system, TransitSampler& sampler, int steps) {
  for (int n = 0; n < steps; ++n) {
    system.step();
    sampler.count_step();
    if (system.step_count() % 10 == 0) sampler.sample(cell_state_now(system));
  }
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST(TransitState, SavedAndLoadedRunContinuesBitForBit) {
  const CtcParameters p = bonding_case();
  constexpr int total = 60, saved_at = 25;
  CtcSystem straight(p);
  TransitSampler straight_sampler(straight);
  advance(straight, straight_sampler, total);

  CtcSystem first(p);
  TransitSampler first_sampler(first);
  advance(first, first_sampler, saved_at);
  std::stringstream state;
  save_state(state, first);
  save_state(state, first_sampler);

  CtcSystem resumed(p);
  TransitSampler resumed_sampler(resumed);
  load_state(state, resumed);
  load_state(state, resumed_sampler);
  EXPECT_EQ(resumed.step_count(), saved_at);
  advance(resumed, resumed_sampler, total - saved_at);

  const biofsi::dpd::Particles &a = straight.fluid().particles(), &b = resumed.fluid().particles();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.id, b.id);
  for (auto field : {&biofsi::dpd::Particles::x, &biofsi::dpd::Particles::y, &biofsi::dpd::Particles::z,
                     &biofsi::dpd::Particles::vx, &biofsi::dpd::Particles::vy, &biofsi::dpd::Particles::vz})
    EXPECT_TRUE(same_bits(a.*field, b.*field));
  ASSERT_GT(straight.bonds().bond_count(), 0) << "the case should form bonds to test them";
  EXPECT_EQ(straight.bonds().bonds(), resumed.bonds().bonds());
  EXPECT_EQ(straight.step_count(), resumed.step_count());
  EXPECT_EQ(straight.membrane_contacts(), resumed.membrane_contacts());
  TransitSummary x, y;
  x.steps = y.steps = total;
  straight_sampler.summarise(x);
  resumed_sampler.summarise(y);
  EXPECT_EQ(std::memcmp(&x.mean_bonds, &y.mean_bonds, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&x.max_area_expansion, &y.max_area_expansion, sizeof(double)), 0);
  EXPECT_EQ(x.bonds_formed, y.bonds_formed);
  EXPECT_EQ(straight_sampler.steps_with_bonds(), resumed_sampler.steps_with_bonds());
}

TEST(TransitState, RefusesAStateOfAnotherSystem) {
  CtcParameters p = small_straight_case();
  CtcSystem system(p);
  system.step();
  std::stringstream state;
  save_state(state, system);
  p.layout.diameter = 9.0;  // more particles
  CtcSystem other(p);
  EXPECT_THROW(load_state(state, other), std::runtime_error);
  std::stringstream garbage("not a state");
  CtcSystem fresh(small_straight_case());
  EXPECT_THROW(load_state(garbage, fresh), std::runtime_error);
}
