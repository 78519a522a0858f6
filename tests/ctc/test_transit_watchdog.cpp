// The transit watchdogs (ctc/transit_watchdog.hpp) on hand-made states: a cell thrown at a
// speed no step can resolve, and a sample with a leak, each stop the run naming the step, the
// quantity and the parameter to change; the small case in normal operation passes both.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "ctc/transit_watchdog.hpp"

using namespace biofsi::ctc;

namespace {

std::string message_of(const std::function<void()>& check) {
  try {
    check();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(TransitWatchdog, PassesTheSmallCaseInNormalOperation) {
  CtcSystem system(small_straight_case());
  TransitSampler sampler(system);
  const TransitWatchdog watchdog(system);
  for (int n = 0; n < 50; ++n) {
    system.step();
    EXPECT_NO_THROW(watchdog.after_step());
  }
  EXPECT_NO_THROW(watchdog.after_sample(sampler.sample(cell_state_now(system))));
}

TEST(TransitWatchdog, StopsAParticleFasterThanTheStepResolves) {
  CtcSystem system(small_straight_case());  // dt = 1e-3: 0.5 r_c per step is a speed of 500
  system.step();
  system.launch_cell({0.0, 600.0, 0.0});
  const std::string m = message_of([&] { TransitWatchdog(system).after_step(); });
  EXPECT_NE(m.find("unstable at t = 0.001 (step 1)"), std::string::npos) << m;
  EXPECT_NE(m.find("moves at speed 6"), std::string::npos) << m;
  EXPECT_NE(m.find("lower fluid.dt"), std::string::npos) << m;
  EXPECT_NE(m.find("the step took 20 membrane sub-steps"), std::string::npos) << m;  // the small case at rest
  EXPECT_NE(m.find("cell.substep_phase (now 0.1)"), std::string::npos) << m;
}

TEST(TransitWatchdog, StopsALeak) {
  CtcSystem system(small_straight_case());
  TransitSampler sampler(system);
  CellSample s = sampler.sample(cell_state_now(system));
  s.leaked.push_back({Vec3(1.0, 2.0, 3.0), plasma, -0.25, -2.0});
  const std::string m = message_of([&] { TransitWatchdog(system).after_sample(s); });
  EXPECT_NE(m.find("1 particles on the wrong side of the membrane"), std::string::npos) << m;
  EXPECT_NE(m.find("plasma particle at (1, 2, 3)"), std::string::npos) << m;
  EXPECT_NE(m.find("lower fluid.dt"), std::string::npos) << m;
}
