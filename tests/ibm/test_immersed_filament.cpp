// The elastic filament as an immersed body (ibm/immersed_filament.hpp): the
// held-still limit is plain direct forcing, a filament much lighter than the
// fluid stays stable, the drag deflects it downstream, and a mirrored flow
// gives the mirrored filament.
#include <gtest/gtest.h>

#include <cmath>

#include "ibm/coupling.hpp"
#include "ibm/immersed_filament.hpp"
#include "ibm_test_setups.hpp"

using namespace biofsi;

namespace {

constexpr int kNx = 16, kNy = 12, kNz = 20;

structure::FilamentParameters cilium(double rho_d, double bending) {
  structure::FilamentParameters p;
  p.length = 8.0;
  p.segments = 8;
  p.stretching = 50.0;
  p.bending = bending;
  p.excess_linear_density = rho_d;
  p.base = structure::BaseCondition::Clamped;
  p.base_position = Eigen::Vector3d(kNx / 2.0, kNy / 2.0, -0.5);  // on the half-way wall
  return p;
}

struct CoupledCilium {
  flow::Fluid fluid = ibm::testing::small_fluid({kNx, kNy, kNz});
  ibm::Coupling coupling;
  ibm::ImmersedFilament body;
  CoupledCilium(const structure::FilamentParameters& p, double force_x, bool tao = true)
      : coupling(fluid, ibm::CouplingOptions{tao}), body("cilium", structure::Filament(p), 1.0) {
    coupling.add_body(body.points());
    coupling.set_background_force({force_x, 0, 0});
  }
  void steps(int n) {
    for (int k = 0; k < n; ++k) coupling.step([&](std::size_t, ibm::LagrangianPoints& pts) { body.update(pts); });
  }
  // RMS |U(X) - U_filament| / RMS |U*(X)| over the points after the last spread.
  double no_slip_residual() {
    Eigen::Matrix3Xd u;
    coupling.interpolate_fluid_velocity(0, u);
    const auto& pts = coupling.body(0);
    return (u - pts.velocity).norm() / pts.unforced.norm();
  }
};

}  // namespace

TEST(ImmersedFilament, HeldStillItIsDirectForcing) {
  // Heavy and stiff: the filament barely moves, so the force must be eq. 66 with U = 0.
  CoupledCilium run(cilium(1e4, 1e4), 1e-5);
  run.steps(60);
  const auto& pts = run.coupling.body(0);
  EXPECT_LT(pts.velocity.norm(), 0.05 * pts.unforced.norm());
  for (Eigen::Index i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d eq66 = 2.0 * pts.lambda[i] * pts.density[i] * (pts.velocity.col(i) - pts.unforced.col(i));
    EXPECT_LT((pts.force.col(i) - eq66).norm(), 1e-3 * eq66.norm() + 1e-12) << "point " << i;
  }
  // Tao's lambda (eq. 67) must cut the slip of the plain direct forcing (lambda = 1) of a
  // dense line (ds = dx, overlapping supports) by far; it is not exact (row-sum lumping).
  CoupledCilium plain(cilium(1e4, 1e4), 1e-5, false);
  plain.steps(60);
  const double with_tao = run.no_slip_residual(), without = plain.no_slip_residual();
  EXPECT_GT(without, 0.7);
  EXPECT_LT(with_tao, 0.5 * without) << "with lambda " << with_tao << ", without " << without;
}

TEST(ImmersedFilament, LightFilamentStaysStableAndDeflectsDownstream) {
  // rho_d = 1e-3 against fluid rho dx^2 = 1: the frozen-force exchange would amplify by ~2000.
  CoupledCilium run(cilium(1e-3, 2.0), 1e-5);
  run.steps(400);
  const auto& f = run.body.filament();
  ASSERT_TRUE(f.positions().allFinite());
  const auto d = f.diagnostics();
  EXPECT_GT(d.tip_deflection, 0.05);  // the tip moved with the flow (+x)
  EXPECT_GT(f.positions()(0, f.segments()), f.parameters().base_position.x());
  EXPECT_LT(std::abs(f.positions()(1, f.segments()) - kNy / 2.0), 1e-9);  // no sideways motion
  EXPECT_LT(d.max_stretch, 0.01);
  EXPECT_GE(run.body.last_substeps(), 2);
  EXPECT_LT(run.no_slip_residual(), 0.6);
}

TEST(ImmersedFilament, MirroredFlowGivesTheMirroredFilament) {
  CoupledCilium forward(cilium(1e-2, 2.0), 1e-5), backward(cilium(1e-2, 2.0), -1e-5);
  forward.steps(150);
  backward.steps(150);
  const auto& a = forward.body.filament().positions();
  const auto& b = backward.body.filament().positions();
  const double x0 = kNx / 2.0;
  double moved = 0;
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    EXPECT_NEAR(a(0, i) - x0, -(b(0, i) - x0), 1e-9) << "point " << i;
    EXPECT_NEAR(a(2, i), b(2, i), 1e-9) << "point " << i;
    moved = std::max(moved, std::abs(a(0, i) - x0));
  }
  EXPECT_GT(moved, 1e-3);  // something happened to mirror
}

TEST(ImmersedFilament, RejectsANeutrallyBuoyantFilament) {
  // rho_d = 0 needs the Zhu-Peskin form (points move with the fluid), not this coupling.
  auto p = cilium(1.0, 1.0);
  p.excess_linear_density = 0.0;
  EXPECT_THROW(ibm::ImmersedFilament("c", structure::Filament(p), 1.0), std::invalid_argument);
}
