// The springs' stiffness bound (WlcPowSprings::add_stiffness_bound), which chooses the
// membrane's integration sub-steps: d2U/dl2 against the central difference of the tension,
// and the per-vertex bound against the Gershgorin row sums of the Hessian taken by central
// differences of the forces, on a stretched mesh with springs up to l/l_max = 0.95.
#include <gtest/gtest.h>

#include "membrane/icosphere.hpp"
#include "membrane/parameters.hpp"
#include "membrane/wlc_pow.hpp"
#include "test_helpers.hpp"

using namespace biofsi::membrane;
using biofsi::membrane::test_support::forces_of;
using biofsi::membrane::test_support::perturbed;

TEST(WlcPowStiffness, IsTheDerivativeOfTheTension) {
  const double l_max = 1.0, p = 0.01, k_p = 0.002, m = 2.0, kBT = 1.0, h = 1e-6;
  for (double x : {0.3, 0.5, 0.8, 0.95, 0.99}) {
    const double fd =
        (wlc_pow_tension(x + h, l_max, p, k_p, m, kBT) - wlc_pow_tension(x - h, l_max, p, k_p, m, kBT)) / (2 * h);
    EXPECT_NEAR(wlc_pow_stiffness(x, l_max, p, k_p, m, kBT), fd, 1e-6 * std::abs(fd)) << x;
  }
}

TEST(WlcPowStiffness, BoundsTheHessianRowSums) {
  const TriangleMesh mesh = icosphere(2, 4.5);
  const WlcPowSprings springs(mesh, MembraneParameters{}.wlc);
  // Inflated by 1.9 (x = 0.45 -> 0.86) and perturbed: springs from x ~ 0.75 to ~ 0.95.
  const Eigen::Matrix3Xd x = perturbed(1.9 * mesh.vertices(), 0.05, 3);
  ASSERT_GT(springs.largest_extension(x), 0.9);
  ASSERT_LT(springs.largest_extension(x), 0.99);
  Eigen::VectorXd bound = Eigen::VectorXd::Zero(x.cols());
  springs.add_stiffness_bound(x, bound);
  // Hessian columns by central differences of the forces; row sums per vertex.
  const double h = 1e-7;
  const Eigen::Index n = x.size();
  Eigen::MatrixXd H(n, n);
  Eigen::Matrix3Xd y = x;
  for (Eigen::Index c = 0; c < n; ++c) {
    const double saved = y.data()[c];
    y.data()[c] = saved + h;
    const Eigen::Matrix3Xd up = forces_of(springs, y);
    y.data()[c] = saved - h;
    const Eigen::Matrix3Xd down = forces_of(springs, y);
    y.data()[c] = saved;
    const Eigen::Matrix3Xd difference = up - down;
    H.col(c) = -Eigen::Map<const Eigen::VectorXd>(difference.data(), n) / (2 * h);
  }
  double tightest = 1e300;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    const double row = H.middleRows(3 * i, 3).cwiseAbs().rowwise().sum().maxCoeff();
    EXPECT_LE(row, bound[i] * (1 + 1e-6)) << "vertex " << i;
    tightest = std::min(tightest, bound[i] / row);
  }
  // A bound, not a gross over-estimate: it sets the cost of every sub-step.
  EXPECT_LT(tightest, 4.0);
}
