// FIRE finds the minimum of an anisotropic quadratic bowl (known answer), and brings a
// perturbed membrane back to its reference shape.
#include <gtest/gtest.h>

#include <cmath>

#include "membrane/fire.hpp"
#include "membrane/geometry.hpp"
#include "membrane/icosphere.hpp"
#include "membrane/membrane.hpp"
#include "test_helpers.hpp"

using namespace biofsi::membrane;

TEST(Fire, MinimisesAQuadraticBowl) {
  // E = sum_k c_k (x_k - t_k)^2 / 2 with curvatures from 1 to 1000.
  const int n = 10;
  Eigen::Matrix3Xd target = Eigen::Matrix3Xd::Random(3, n), curvature(3, n);
  for (Eigen::Index k = 0; k < curvature.size(); ++k)
    curvature.data()[k] = std::pow(1000.0, double(k) / double(curvature.size() - 1));
  const ForceField bowl = [&](const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& f) {
    f = -curvature.cwiseProduct(x - target);
    return 0.5 * (curvature.cwiseProduct((x - target).cwiseAbs2())).sum();
  };
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, n);
  const double lambda = largest_curvature(bowl, x, 200);
  EXPECT_NEAR(lambda, 1000.0, 10.0);
  FireOptions options;
  options.dt_max = 1.0 / std::sqrt(lambda);
  options.dt_start = 0.1 * options.dt_max;
  options.max_move = 0.1;
  options.force_tolerance = 1e-8;
  const FireResult result = fire_minimise(bowl, x, options);
  EXPECT_TRUE(result.converged);
  EXPECT_LT((x - target).cwiseAbs().maxCoeff(), 2e-8);
  EXPECT_LT(result.steps, 20000);
  options.dt_max = -1.0;
  EXPECT_THROW(fire_minimise(bowl, x, options), std::invalid_argument);
}

TEST(Fire, PerturbedCellRelaxesToItsReference) {
  const TriangleMesh mesh = icosphere(1, 4.5);
  MembraneParameters p;
  const Membrane membrane(mesh, p);
  Eigen::Matrix3Xd x = test_support::perturbed(mesh.vertices(), 0.2, 9);
  const ForceField field = [&](const Eigen::Matrix3Xd& y, Eigen::Matrix3Xd& f) {
    f.setZero(3, y.cols());
    return membrane.add_forces(y, f);
  };
  FireOptions options;
  options.dt_max = 1.0 / std::sqrt(largest_curvature(field, x));
  options.dt_start = 0.1 * options.dt_max;
  options.max_move = 0.05;
  options.force_tolerance = 1e-6;
  const FireResult result = fire_minimise(field, x, options);
  ASSERT_TRUE(result.converged) << result.steps << " steps, max force " << result.max_force;
  const double A0 = surface_area(mesh.vertices(), mesh), V0 = enclosed_volume(mesh.vertices(), mesh);
  EXPECT_NEAR(surface_area(x, mesh) / A0, 1.0, 1e-8);
  EXPECT_NEAR(enclosed_volume(x, mesh) / V0, 1.0, 1e-8);
  for (const auto& [i, j] : mesh.edges())  // congruent to the reference
    EXPECT_NEAR((x.col(i) - x.col(j)).norm(), (mesh.vertices().col(i) - mesh.vertices().col(j)).norm(), 1e-6);
}
