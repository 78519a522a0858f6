// Bad input is refused with a message naming the parameter.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "structure/filament.hpp"

using namespace biofsi::structure;

namespace {

void expect_refused(const std::function<void(FilamentParameters&)>& spoil, const std::string& name) {
  FilamentParameters p;
  spoil(p);
  try {
    p.validate();
    FAIL() << "accepted bad " << name;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(FilamentParameters, DefaultsAreValid) { EXPECT_NO_THROW(FilamentParameters{}.validate()); }

TEST(FilamentParameters, RefusesBadValues) {
  expect_refused([](auto& p) { p.length = -1; }, "length");
  expect_refused([](auto& p) { p.segments = 2; }, "N_b");
  expect_refused([](auto& p) { p.stretching = -1; }, "K_s");
  expect_refused([](auto& p) { p.bending = NAN; }, "K_b");
  expect_refused([](auto& p) { p.excess_linear_density = -0.1; }, "rho_d");
  expect_refused([](auto& p) { p.damping = -1; }, "damping");
  expect_refused([](auto& p) { p.substep_safety = 1.5; }, "substep_safety");
  expect_refused([](auto& p) { p.base_normal.setZero(); }, "base_normal");
  expect_refused([](auto& p) { p.reference_direction = p.base_normal; }, "reference_direction");
  expect_refused(
      [](auto& p) {
        p.base = BaseCondition::RotationalSpring;
        p.bending = 0;
      },
      "K_b");
}

TEST(FilamentParameters, RefusesStateOffTheBase) {
  FilamentParameters p;
  Filament f(p);
  Filament::Points x = f.positions();
  x(0, 0) += 1e-3;
  EXPECT_THROW(f.set_state(x, Filament::Points::Zero(3, x.cols())), std::invalid_argument);
  EXPECT_THROW(f.set_state(x.leftCols(5), Filament::Points::Zero(3, 5)), std::invalid_argument);
  EXPECT_THROW(f.step(-1.0), std::invalid_argument);
}
