// Supports, interpolation (eq. 63/65) and spreading (eq. 62): weights, wrap
// and clip, exact adjoints, exactness on linear fields, force balance.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "ibm/delta.hpp"
#include "ibm/support.hpp"
#include "ibm/transfer.hpp"
#include "ibm_test_setups.hpp"

using namespace biofsi;
using ibm::FieldRef;
using ibm::FieldView;
using ibm::Support;

namespace {

Support support_of(const flow::Fluid& fluid, const Eigen::Matrix3Xd& X, double h = 1.0) {
  Support s;
  s.build(ibm::grid_of(fluid), X, h);
  return s;
}

double weight_sum(const Support& s, Eigen::Index p) {
  double w = 0;
  for (std::size_t k = s.begin(p); k < s.end(p); ++k) w += s.weight(k);
  return w;
}

// Three padded fields: interior cells from f(x, y, z, axis), ghosts NaN so
// that any read of a ghost shows up in the result.
std::array<std::vector<double>, 3> field(const flow::Fluid& fluid, const std::function<double(int, int, int, int)>& f) {
  const auto& st = fluid.storage();
  const auto& e = fluid.extent();
  std::array<std::vector<double>, 3> u;
  for (int a = 0; a < 3; ++a) {
    u[a].assign(std::size_t(st.padded_cells()), std::numeric_limits<double>::quiet_NaN());
    for (int z = 0; z < e.nz; ++z)
      for (int y = 0; y < e.ny; ++y)
        for (int x = 0; x < e.nx; ++x) u[a][std::size_t(st.index(x, y, z))] = f(x, y, z, a);
  }
  return u;
}

FieldView view(const std::array<std::vector<double>, 3>& u) { return {u[0].data(), u[1].data(), u[2].data()}; }

}  // namespace

TEST(Support, GenericPointCovers64CellsWithUnitWeight) {
  const auto fluid = ibm::testing::small_fluid({12, 12, 12});
  Eigen::Matrix3Xd X(3, 2);
  X << 5.3, 6.0, 5.7, 6.0, 4.1, 6.0;  // second point sits on a node: phi(+-2) = 0
  const Support s = support_of(fluid, X);
  EXPECT_EQ(s.end(0) - s.begin(0), 64u);
  EXPECT_EQ(s.end(1) - s.begin(1), 27u);
  EXPECT_NEAR(weight_sum(s, 0), 1.0, 1e-14);
  EXPECT_NEAR(weight_sum(s, 1), 1.0, 1e-14);
  const Support wide = support_of(fluid, X.col(0), 2.0);
  EXPECT_EQ(wide.end(0), 8u * 8u * 8u);
}

TEST(Support, PeriodicAxesWrapAndWalledAxesClip) {
  const auto fluid = ibm::testing::small_fluid({10, 10, 10});  // x, y periodic, z walls
  Eigen::Matrix3Xd X(3, 1);
  X << 0.4, 9.8, 0.3;
  const Support s = support_of(fluid, X);
  const auto& st = fluid.storage();
  bool wrapped_x = false, wrapped_y = false;
  for (std::size_t k = s.begin(0); k < s.end(0); ++k) {
    wrapped_x = wrapped_x || s.cell(k) == st.index(9, 9, 0);
    wrapped_y = wrapped_y || s.cell(k) == st.index(0, 1, 0);
    for (int z : {-1, 10})  // never a ghost along the walled axis
      for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x) ASSERT_NE(s.cell(k), st.index(x, y, z));
  }
  EXPECT_TRUE(wrapped_x);
  EXPECT_TRUE(wrapped_y);
  // Clipped at the wall (z = -1/2): phi(-1.3) + phi(-2.3) are lost along z.
  EXPECT_NEAR(weight_sum(s, 0), 1.0 - ibm::phi4(-1.3), 1e-14);
  X(2, 0) = -0.6;
  EXPECT_THROW(support_of(fluid, X), std::invalid_argument);
}

// sum_X U(X).F(X) dV = sum_x u(x).f(x) dx^3 for random u and F: spreading is
// the adjoint of interpolation, also across the periodic wrap and the clip.
TEST(Transfer, SpreadingIsTheExactAdjointOfInterpolation) {
  const auto fluid = ibm::testing::small_fluid({11, 9, 10}, false);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> r(-1, 1);
  const auto u = field(fluid, [&](int, int, int, int) { return r(gen); });
  for (double h : {1.0, 1.7}) {
    auto pts = ibm::testing::random_points(40, {-1, 0, 0}, {12, 8, 9}, 11, h);
    const Support s = support_of(fluid, pts.position, h);
    Eigen::Matrix3Xd U;
    ibm::interpolate(s, view(u), U);
    auto f = field(fluid, [](int, int, int, int) { return 0.0; });
    ibm::spread(s, pts.force, pts.volume, FieldRef{f[0].data(), f[1].data(), f[2].data()});
    double lagrangian = 0, eulerian = 0, scale = 0;
    for (Eigen::Index p = 0; p < pts.size(); ++p) lagrangian += U.col(p).dot(pts.force.col(p)) * pts.volume[p];
    const auto& e = fluid.extent();
    for (int a = 0; a < 3; ++a)
      for (int z = 0; z < e.nz; ++z)
        for (int y = 0; y < e.ny; ++y)
          for (int x = 0; x < e.nx; ++x) {
            const auto c = std::size_t(fluid.storage().index(x, y, z));
            eulerian += u[a][c] * f[a][c];
            scale += std::abs(u[a][c] * f[a][c]);
          }
    EXPECT_TRUE(std::isfinite(lagrangian));  // no ghost (NaN) was read
    EXPECT_NEAR(lagrangian, eulerian, 1e-13 * scale) << "h = " << h;
    // Ghosts are never written: they still hold NaN.
    EXPECT_TRUE(std::isnan(f[0][std::size_t(fluid.storage().index(-1, 3, 3))]));
    EXPECT_TRUE(std::isnan(f[2][std::size_t(fluid.storage().index(3, 3, 10))]));
  }
}

TEST(Transfer, InterpolationOfALinearFieldIsExact) {
  const auto fluid = ibm::testing::small_fluid({14, 14, 14}, false);
  const Eigen::Matrix3d B = (Eigen::Matrix3d() << 0.3, -0.1, 0.2, 0.05, 0.7, -0.4, 0.1, 0.2, -0.3).finished();
  const Eigen::Vector3d c(0.5, -1.0, 2.0);
  const auto u =
      field(fluid, [&](int x, int y, int z, int a) { return c[a] + B.row(a).dot(Eigen::Vector3d(x, y, z)); });
  // Away from the walls (2 cells): the full support is inside.
  const auto pts = ibm::testing::random_points(50, {2, 2, 2}, {11, 11, 11}, 5);
  const Support s = support_of(fluid, pts.position);
  Eigen::Matrix3Xd U;
  ibm::interpolate(s, view(u), U);
  for (Eigen::Index p = 0; p < pts.size(); ++p) {
    const Eigen::Vector3d exact = c + B * pts.position.col(p);
    EXPECT_NEAR((U.col(p) - exact).norm(), 0.0, 1e-13) << p;
  }
}

// sum_x f(x) dx^3 = sum_X F(X) dV (periodic axes, and away from walls).
TEST(Transfer, SpreadForceBalancesTheLagrangianForces) {
  const auto fluid = ibm::testing::small_fluid({10, 10, 12});
  auto pts = ibm::testing::random_points(30, {-2, -2, 2}, {12, 12, 9}, 9);
  const Support s = support_of(fluid, pts.position);
  auto f = field(fluid, [](int, int, int, int) { return 0.0; });
  ibm::spread(s, pts.force, pts.volume, FieldRef{f[0].data(), f[1].data(), f[2].data()});
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  const auto& e = fluid.extent();
  for (int a = 0; a < 3; ++a)
    for (int z = 0; z < e.nz; ++z)
      for (int y = 0; y < e.ny; ++y)
        for (int x = 0; x < e.nx; ++x) total[a] += f[a][std::size_t(fluid.storage().index(x, y, z))];
  EXPECT_NEAR((total - pts.total_force()).norm(), 0.0, 1e-13 * pts.force.cwiseAbs().sum());
}

// U* of an equilibrium fluid is its velocity field: a linear u and rho are
// interpolated exactly.
TEST(Transfer, UnforcedVelocityOfALinearEquilibriumIsExact) {
  auto fluid = ibm::testing::small_fluid({12, 12, 12}, false);
  const Eigen::Vector3d u0(0.01, -0.02, 0.005), grad(0.001, 0.002, -0.0015);
  fluid.initialize([&](int x, int y, int z, double& rho, lattice::Vec3& u) {
    const double s = grad.dot(Eigen::Vector3d(x, y, z));
    rho = 1.0 + 0.5 * s;
    u = {u0[0] + s, u0[1] - s, u0[2] + 2 * s};
  });
  const auto pts = ibm::testing::random_points(20, {2, 2, 2}, {9, 9, 9}, 2);
  const Support s = support_of(fluid, pts.position);
  Eigen::Matrix3Xd U;
  Eigen::VectorXd rho;
  ibm::interpolate_unforced(fluid, s, U, rho);
  for (Eigen::Index p = 0; p < pts.size(); ++p) {
    const double sp = grad.dot(pts.position.col(p));
    EXPECT_NEAR(rho[p], 1.0 + 0.5 * sp, 1e-13);
    EXPECT_NEAR((U.col(p) - Eigen::Vector3d(u0[0] + sp, u0[1] - sp, u0[2] + 2 * sp)).norm(), 0.0, 1e-13);
  }
}

// The forced velocity is u* + f/(2 rho) (eq. 19): a fluid at rest with a
// uniform force field g interpolates to g / (2 rho) at any point.
TEST(Transfer, ForcedVelocityAddsHalfTheForceOverRho) {
  auto fluid = ibm::testing::small_fluid({10, 10, 10}, true, true);
  fluid.initialize_uniform(1.25, {0.01, 0, 0});
  const Eigen::Vector3d g(2e-4, -1e-4, 3e-4);
  const auto& e = fluid.extent();
  for (int a = 0; a < 3; ++a)
    for (int z = 0; z < e.nz; ++z)
      for (int y = 0; y < e.ny; ++y)
        for (int x = 0; x < e.nx; ++x) fluid.force_field(a)[std::size_t(fluid.storage().index(x, y, z))] = g[a];
  const auto pts = ibm::testing::random_points(10, {0, 0, 0}, {10, 10, 10}, 8);
  const Support s = support_of(fluid, pts.position);
  Eigen::Matrix3Xd U;
  ibm::interpolate_velocity(fluid, s, U);
  for (Eigen::Index p = 0; p < pts.size(); ++p)
    EXPECT_NEAR((U.col(p) - Eigen::Vector3d(0.01, 0, 0) - g / (2 * 1.25)).norm(), 0.0, 1e-15);
}
