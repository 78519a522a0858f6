// Tao's lambda (eq. 67 as read in INTERPRETATIONS.md: IB: Tao's lambda) against closed forms,
// and the no-slip
// residual of one direct forcing (eq. 66) with and without it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ibm/coupling.hpp"
#include "ibm/direct_forcing.hpp"
#include "ibm/rigid_body.hpp"
#include "ibm/transfer.hpp"
#include "ibm_test_setups.hpp"

using namespace biofsi;

namespace {

Eigen::VectorXd lambda_of(const flow::Fluid& fluid, ibm::LagrangianPoints& pts) {
  ibm::Support s;
  s.build(ibm::grid_of(fluid), pts.position, pts.h);
  std::vector<double> scratch(std::size_t(fluid.storage().padded_cells()), 0.0);
  ibm::tao_lambda({&s}, {&pts}, scratch);
  for (double v : scratch) EXPECT_EQ(v, 0.0);  // handed back clean
  return pts.lambda;
}

}  // namespace

// An isolated point: lambda = 1 / (dV sum_x delta^2 dx^3), and sum_x delta^2 =
// (sum_j phi(j - X)^2 / h^2)^3 = (3/8)^3 for h = 1, (3/16)^3 for h = 2 (each
// residue class mod 2 is a unit lattice carrying 3/8).
TEST(TaoLambda, IsolatedPointIsTheInverseOfItsDeltaSquaredSum) {
  const auto fluid = ibm::testing::small_fluid({16, 16, 16}, true, true);
  for (const auto& [h, sum_phi2] : {std::pair{1.0, 3.0 / 8.0}, std::pair{2.0, 3.0 / 16.0}}) {
    auto pts = ibm::testing::random_points(1, {3, 3, 3}, {12, 12, 12}, 4, h);
    const double dV = pts.volume[0];
    EXPECT_NEAR(lambda_of(fluid, pts)[0], 1.0 / (dV * std::pow(sum_phi2, 3)), 1e-11) << h;
  }
}

// A straight periodic filament along x with ds = dx/2 and dV = ds dx^2: the
// points' sum_m phi(x - X_m) is 2 (two interleaved unit lattices), so
// g = delta_y delta_z and lambda = 1 / (3/8)^2 = 7.11 for every point, against
// 1 / (dV (3/8)^3) = 37.9 for one of its points alone.
TEST(TaoLambda, DenseLineHasTheClosedFormAndIsFarBelowAnIsolatedPoint) {
  const auto fluid = ibm::testing::small_fluid({20, 12, 12}, true, true);
  const int n = 40;
  const double ds = 0.5;
  Eigen::Matrix3Xd X(3, n);
  for (int i = 0; i < n; ++i) X.col(i) << 0.13 + i * ds, 5.4, 6.2;
  ibm::LagrangianPoints line("line", X, Eigen::VectorXd::Constant(n, ds), 1.0);
  const Eigen::VectorXd lam = lambda_of(fluid, line);
  ibm::LagrangianPoints alone("alone", X.col(7), Eigen::VectorXd::Constant(1, ds), 1.0);
  const double isolated = lambda_of(fluid, alone)[0];
  EXPECT_NEAR(isolated, 1.0 / (ds * std::pow(3.0 / 8.0, 3)), 1e-11);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(lam[i], 64.0 / 9.0, 1e-11) << i;
  EXPECT_LT(lam.maxCoeff(), 0.2 * isolated);
}

TEST(DirectForce, IsTwoLambdaRhoTimesTheVelocityDeficit) {
  ibm::LagrangianPoints p("p", Eigen::Matrix3Xd::Zero(3, 2), Eigen::VectorXd::Ones(2));
  p.velocity.col(0) << 1, 2, 3;
  p.velocity.col(1) << 4, 5, 6;
  p.unforced.col(0) << 0.5, 2, 2;
  p.unforced.col(1) << 1, 1, 1;
  p.density << 1.1, 0.9;
  p.lambda << 2.0, 0.5;
  ibm::direct_force(p, 1.0);
  EXPECT_NEAR((p.force.col(0) - 2 * 2.0 * 1.1 * Eigen::Vector3d(0.5, 0, 1)).norm(), 0, 1e-15);
  EXPECT_NEAR((p.force.col(1) - 2 * 0.5 * 0.9 * Eigen::Vector3d(3, 4, 5)).norm(), 0, 1e-15);
}

namespace {

// One forcing of a fluid at rest towards U on a dense sphere; returns the RMS
// of |U(X) - U_desired| / |U_desired|, U(X) the interpolated forced velocity
// u = u* + f/(2 rho) (eq. 19).
double no_slip_residual(bool tao) {
  auto fluid = ibm::testing::small_fluid({24, 24, 24}, true, true);
  const double R = 5.0;
  const int n = int(std::round(4 * std::numbers::pi * R * R / (0.7 * 0.7)));  // spacing 0.7 dx
  auto sphere = ibm::sphere_points("sphere", n, R, {12.3, 11.7, 12.1});
  const Eigen::Vector3d U(0.01, 0.004, -0.002);
  sphere.velocity.colwise() = U;
  ibm::Coupling coupling(fluid, {tao});
  coupling.add_body(sphere);
  coupling.compute_forces();
  coupling.spread_forces();
  Eigen::Matrix3Xd Uf;
  coupling.interpolate_fluid_velocity(0, Uf);
  return std::sqrt((Uf.colwise() - U).colwise().squaredNorm().mean()) / U.norm();
}

}  // namespace

// Without lambda a dense surface of points with dV = dA dx under-shoots: for a
// plane the row sum of the interpolation-spreading matrix is sum phi^2 = 3/8
// along the normal, so the forced velocity covers 3/8 of the deficit, a
// residual of 5/8. Tao's lambda removes most of it.
TEST(TaoLambda, OneForcingEnforcesNoSlipMuchBetterWithLambda) {
  const double plain = no_slip_residual(false), corrected = no_slip_residual(true);
  EXPECT_NEAR(plain, 5.0 / 8.0, 0.1);
  EXPECT_LT(corrected, 0.1 * plain);
  std::printf("no-slip residual after one forcing: %.4f without lambda, %.4f with\n", plain, corrected);
}
