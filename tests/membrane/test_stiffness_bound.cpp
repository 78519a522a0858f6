// The springs' stiffness bound (WlcPowSprings::add_stiffness_bound), which chooses the
// membrane's integration sub-steps: d2U/dl2 against the central difference of the tension,
// and the per-vertex bound against the Gershgorin row sums of the Hessian taken by central
// differences of the forces, on a stretched mesh with springs up to l/l_max = 0.95; the same
// for the bending term (DihedralBending::add_stiffness_bound) on crumpled meshes.
#include <gtest/gtest.h>

#include "membrane/dihedral_bending.hpp"
#include "membrane/icosphere.hpp"
#include "membrane/membrane.hpp"
#include "membrane/parameters.hpp"
#include "membrane/wlc_pow.hpp"
#include "test_helpers.hpp"

using namespace biofsi::membrane;
using biofsi::membrane::test_support::finite_difference_hessian;
using biofsi::membrane::test_support::perturbed;
using biofsi::membrane::test_support::vertex_row_sums;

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
  const Eigen::VectorXd rows = vertex_row_sums(finite_difference_hessian(springs, x, 1e-7));
  double tightest = 1e300;
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    EXPECT_LE(rows[i], bound[i] * (1 + 1e-6)) << "vertex " << i;
    tightest = std::min(tightest, bound[i] / rows[i]);
  }
  // A bound, not a gross over-estimate: it sets the cost of every sub-step.
  EXPECT_LT(tightest, 4.0);
}

// Crumpled shapes of the kind a membrane pressed against the wall takes: the sphere squashed
// into a pancake (pairs folded at its rim), and each coordinate moved at random by up to 0.8,
// two thirds of an edge (flattened, nearly degenerate triangles; pairs bent by up to pi),
// four seeds each. Over 30 seeds, and with moves up to 2.0, the bound stayed >= 2.18 times
// the row sums: curvature_factor = 2 is a margin of 2, not a fit.
TEST(DihedralBendingStiffness, BoundsTheHessianRowSums) {
  const TriangleMesh mesh = icosphere(2, 4.5);
  const DihedralBending bending(mesh, 841.12);
  const Eigen::Matrix3Xd squash = Eigen::Vector3d(1.0, 1.0, 0.05).asDiagonal() * mesh.vertices();
  double tightest = 1e300;
  for (unsigned seed = 1; seed <= 4; ++seed)
    for (const Eigen::Matrix3Xd& x : {perturbed(mesh.vertices(), 0.8, seed), perturbed(squash, 0.3, seed)}) {
      Eigen::VectorXd bound = Eigen::VectorXd::Zero(x.cols());
      bending.add_stiffness_bound(x, bound);
      const Eigen::VectorXd rows = vertex_row_sums(finite_difference_hessian(bending, x, 1e-7));
      for (Eigen::Index i = 0; i < x.cols(); ++i) {
        EXPECT_LE(rows[i], bound[i] * (1 + 1e-6)) << "vertex " << i << ", seed " << seed;
        tightest = std::min(tightest, bound[i] / rows[i]);
      }
    }
  EXPECT_LT(tightest, 4.0);
}

// The membrane's bound (what chooses the CTC's sub-steps) is its springs' plus its bending's:
// on a crumpled mesh the bending pairs dominate it.
TEST(MembraneStiffness, SumsTheSpringsAndTheBending) {
  const TriangleMesh mesh = icosphere(2, 4.5);
  const MembraneParameters p;
  const Eigen::Matrix3Xd squash = Eigen::Vector3d(1.0, 1.0, 0.05).asDiagonal() * mesh.vertices();
  const Eigen::Matrix3Xd x = perturbed(squash, 0.3, 1);
  Eigen::VectorXd whole = Eigen::VectorXd::Zero(x.cols()), springs = whole, bending = whole;
  Membrane(mesh, p).add_stiffness_bound(x, whole);
  WlcPowSprings(mesh, p.wlc).add_stiffness_bound(x, springs);
  DihedralBending(mesh, p.bending_stiffness, p.spontaneous_angle).add_stiffness_bound(x, bending);
  for (Eigen::Index i = 0; i < x.cols(); ++i) EXPECT_NEAR(whole[i], springs[i] + bending[i], 1e-12 * whole[i]) << i;
  EXPECT_GT(bending.maxCoeff(), springs.maxCoeff());
}
