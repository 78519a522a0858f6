// The velocity drag of Filament::set_drag: exact exponential relaxation and an impulse
// that is exactly the momentum the drag gave (the IB coupling relies on both).
#include <gtest/gtest.h>

#include <cmath>

#include "structure/filament.hpp"

using namespace biofsi::structure;

namespace {

// No elastic forces: every free point obeys rho U' = -c (U - W).
FilamentParameters forceless(double rho) {
  FilamentParameters p;
  p.segments = 8;
  p.stretching = 0.0;
  p.bending = 0.0;
  p.excess_linear_density = rho;
  return p;
}

}  // namespace

TEST(FilamentDrag, LightFilamentMovesWithTheOverdampedMobility) {
  // rho U' = F - c U with rho -> 0: U = F / c at once (the IMEX step is exact there).
  const double c = 2.0;
  Filament f(forceless(1e-8));
  f.set_uniform_external_force_density(Eigen::Vector3d(0.3, 0.0, -0.1));
  f.set_drag(Eigen::VectorXd::Constant(f.points(), c), Filament::Points::Zero(3, f.points()));
  f.advance(0.5);
  for (Eigen::Index i = 1; i < f.points(); ++i)
    EXPECT_NEAR((f.velocities().col(i) - Eigen::Vector3d(0.15, 0.0, -0.05)).norm(), 0.0, 1e-8);
}

TEST(FilamentDrag, StiffDragLetsAnElasticFilamentRelaxStably) {
  // c / rho = 1e5: explicit RK3 would need dt < 2e-5; the IMEX step is limited by
  // the overdamped elastic rate K / c instead, and the bent filament straightens.
  FilamentParameters p = forceless(1e-4);
  p.bending = 1.0;
  p.stretching = 10.0;
  p.base = BaseCondition::Clamped;
  Filament f(p, straight_configuration(p, Eigen::Vector3d(0.4, 0.0, 1.0)));
  f.set_drag(Eigen::VectorXd::Constant(f.points(), 10.0), Filament::Points::Zero(3, f.points()));
  const double dt_rk3 = std::sqrt(3.0) * 1e-4 / 10.0;
  EXPECT_GT(f.stable_time_step(), 10 * dt_rk3);
  double energy = f.diagnostics().elastic_energy();
  for (int k = 0; k < 20; ++k) {
    f.advance(0.05);
    const double e = f.diagnostics().elastic_energy();
    EXPECT_LE(e, energy * (1 + 1e-12)) << "chunk " << k;
    energy = e;
  }
  EXPECT_LT(f.diagnostics().basal_angle, 0.05);  // nearly straight along the normal again
}

TEST(FilamentDrag, ImpulseMatchesMomentumWithoutInternalForces) {
  const double rho = 0.02;
  Filament f(forceless(rho));
  Filament::Points target = Filament::Points::Random(3, f.points());
  f.set_drag(Eigen::VectorXd::Constant(f.points(), 3.0), target);
  f.reset_drag_impulse();
  f.advance(0.01);
  // Free point i: rho U_i(t) - rho U_i(0) = impulse_i, to round-off (RK3 weights).
  for (Eigen::Index i = 1; i < f.points(); ++i)
    EXPECT_NEAR((rho * f.velocities().col(i) - f.drag_impulse().col(i)).norm(), 0.0, 1e-13);
  EXPECT_EQ(f.drag_impulse().col(0).norm(), 0.0);  // the pinned base takes none
}

TEST(FilamentDrag, RejectsBadInput) {
  Filament f(forceless(1.0));
  EXPECT_THROW(f.set_drag(Eigen::VectorXd::Constant(3, 1.0), f.velocities()), std::invalid_argument);
  EXPECT_THROW(f.set_drag(Eigen::VectorXd::Constant(f.points(), -1.0), f.velocities()), std::invalid_argument);
}
