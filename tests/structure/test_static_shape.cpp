// The Newton static solve (structure/static_shape.hpp) against analytic mechanics and
// against the damped dynamics of the same discrete filament.
#include <gtest/gtest.h>

#include <cmath>

#include "filament_test_setups.hpp"
#include "structure/static_shape.hpp"

using namespace biofsi::structure;

namespace {

FilamentParameters cantilever(int segments, BaseCondition base) {
  FilamentParameters p = biofsi::structure::testing::unit_filament(segments, base);
  p.stretching = 1e4;
  p.spring = BasalSpring{11.0, 5.0, SpringUnits::MomentPerRadian};  // k_r L / K_b = 11 (Table 4.1)
  p.spring_angle = SpringAngle::AtWall;
  return p;
}

Filament::Points uniform_load(const Filament& f, const Eigen::Vector3d& q) {
  Filament::Points load(3, f.points());
  load.colwise() = q;
  return load;
}

}  // namespace

// Euler-Bernoulli: w(L) = q L^4 / (8 K_b) for a clamped cantilever under a small uniform
// load, to second order in ds.
TEST(StaticShape, ClampedCantileverMatchesEulerBernoulli) {
  const double q = 1e-3;
  double previous = 0;
  for (int segments : {16, 32}) {
    Filament f(cantilever(segments, BaseCondition::Clamped));
    const auto s = static_shape(f, uniform_load(f, {q, 0, 0}));
    ASSERT_TRUE(s.converged) << s.residual;
    f.set_state(s.positions, Filament::Points::Zero(3, f.points()));
    const double error = std::abs(f.diagnostics().tip_deflection_signed - q / 8) / (q / 8);
    if (previous > 0) {
      EXPECT_LT(error, 5e-3);
      EXPECT_LT(error, previous / 3) << "second order in ds";
    }
    previous = error;
  }
}

// Large deflection (tip ~0.6 L) with the nonlinear basal spring: the Newton shape is the
// state the damped dynamics of the same filament comes to rest in.
TEST(StaticShape, AgreesWithDampedDynamicsAtLargeDeflection) {
  auto p = cantilever(20, BaseCondition::RotationalSpring);
  p.damping = 4.0;
  Filament f(p);
  const Filament::Points load = uniform_load(f, {4.0, 0, 0.5});
  const auto s = static_shape(f, load);
  ASSERT_TRUE(s.converged) << s.residual;
  EXPECT_LT(s.residual, 1e-9);
  f.external_force_density() = load;
  biofsi::structure::testing::relax(f, 40.0);
  ASSERT_LT(f.velocities().norm(), 1e-9);
  const double tip = f.diagnostics().tip_deflection_signed;
  EXPECT_GT(tip, 0.3);
  EXPECT_LT((s.positions - f.positions()).colwise().norm().maxCoeff(), 1e-7);
}

TEST(StaticShape, RejectsALoadOfTheWrongSize) {
  Filament f(cantilever(8, BaseCondition::Clamped));
  const Filament::Points wrong = Filament::Points::Zero(3, 5);
  EXPECT_THROW(static_shape(f, wrong), std::invalid_argument);
}
