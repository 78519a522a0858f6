// Dynamic checks: inextensibility, energy conservation, mirror symmetry.
#include <gtest/gtest.h>

#include <cmath>

#include "filament_test_setups.hpp"
#include "structure/filament.hpp"

using namespace biofsi::structure;
using namespace biofsi::structure::testing;

namespace {

// Largest stretch ratio over one swing (about one period 1.8 s) of the 0.15 pi pendulum.
double max_stretch_over_swing(double stretching) {
  Filament f = released_pendulum(pendulum_parameters(32, stretching, 1e-3), 0.15 * M_PI);
  double worst = 0.0;
  for (int k = 0; k < 90; ++k) {
    f.advance(0.02);
    worst = std::max(worst, f.diagnostics().max_stretch);
  }
  return worst;
}

// Largest |E(t) - E(0)| / (rho g L^2) over a swing advanced with dt = fraction * limit.
double energy_drift(double fraction) {
  Filament f = released_pendulum(pendulum_parameters(16, 2e3, 1e-3), 0.15 * M_PI);
  const double dt = fraction * f.critical_time_step(), e0 = total_energy(f);
  double drift = 0.0;
  for (long k = 0; k < static_cast<long>(0.4 / dt); ++k) {
    f.step(dt);
    drift = std::max(drift, std::abs(total_energy(f) - e0));
  }
  return drift / 10.0;
}

}  // namespace

// Thesis 2.2: K_s is chosen so that the stretch ratio stays below 0.5 %.
TEST(FilamentDynamics, LargeStretchingKeepsSwingingRopeInextensible) {
  EXPECT_LT(max_stretch_over_swing(1e4), 5e-3);
  EXPECT_GT(max_stretch_over_swing(1e2), 5e-3) << "the check can fail: a soft rope stretches";
}

// Undamped and conservative: total energy (kinetic + bending + stretching + gravity) is
// conserved up to the RK3 error, which falls like dt^3 (SSP-RK3 is dissipative at
// O((omega dt)^4) per step on an oscillator). Measured: 1.4e-7 and 1.8e-8 (ratio 7.9).
TEST(FilamentDynamics, UndampedEnergyDriftIsSmallAndFallsWithDt) {
  const double coarse = energy_drift(0.8), fine = energy_drift(0.4);
  EXPECT_LT(coarse, 1e-6);
  EXPECT_LT(fine, coarse / 6.0) << "third order in dt expected";
}

// Mirroring x -> -x (a reflection containing the normal) of the initial state and of the
// loads must mirror the whole trajectory; catches e.g. alpha theta^2 instead of
// alpha theta |theta| in the spring.
TEST(FilamentDynamics, MirroredInitialConditionGivesMirroredMotion) {
  FilamentParameters p;
  p.segments = 20;
  p.bending = 1.0;
  p.stretching = 1e3;
  p.base = BaseCondition::RotationalSpring;
  p.spring = BasalSpring{3.0, 2.0, SpringUnits::ForceAtLength};
  const Eigen::Matrix3d mirror = Eigen::Vector3d(-1.0, 1.0, 1.0).asDiagonal();

  auto run = [&](const Eigen::Matrix3d& m) {
    Filament::Points x(3, p.segments + 1), force(3, p.segments + 1);
    for (int i = 0; i <= p.segments; ++i) {
      const double s = static_cast<double>(i) / p.segments;
      x.col(i) = m * Eigen::Vector3d(0.3 * s * s, 0.1 * s * s * s, s);
      force.col(i) = m * Eigen::Vector3d(2.0 * s, -0.5 * s, -1.0);
    }
    Filament f(p, prestretched_configuration(p, Eigen::Vector3d::UnitZ(), 0.0));
    f.set_state(x, Filament::Points::Zero(3, x.cols()));
    f.external_force_density() = force;
    for (int k = 0; k < 50; ++k) f.advance(0.01);
    return f;
  };
  const Filament a = run(Eigen::Matrix3d::Identity()), b = run(mirror);
  EXPECT_LT((mirror * a.positions() - b.positions()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(a.positions().row(0).cwiseAbs().maxCoeff(), 0.1) << "it has moved";
  EXPECT_NEAR(a.diagnostics().basal_angle, -b.diagnostics().basal_angle, 1e-12);
}

// Released at rest, the tip of the small-angle pendulum starts towards the vertical in
// free fall along x (the fixed pivot's signal needs 2 sqrt(L/g) to reach it).
TEST(FilamentDynamics, PendulumStartsTowardsTheVertical) {
  Filament f = released_pendulum(pendulum_parameters(16, 1e4, 0.0), 0.05);
  const double x0 = f.positions()(0, 16);
  f.advance(0.05);
  EXPECT_LT(f.positions()(0, 16), x0);
  // Acceleration -g sin(theta) cos(theta) normal to the rope, ~ -g theta along x.
  EXPECT_NEAR(f.positions()(0, 16) - x0, -0.5 * 10.0 * 0.05 * 0.05 * 0.05, 2e-5);
}
