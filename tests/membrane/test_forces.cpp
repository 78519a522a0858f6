// Every energy term: the analytic force equals minus the central-difference gradient of its
// energy on randomly perturbed meshes; total force and torque vanish (translation and
// rotation invariance); the reference (stress-free) state has zero force.
#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include <Eigen/Geometry>

#include "membrane/area_constraints.hpp"
#include "membrane/dihedral_bending.hpp"
#include "membrane/icosphere.hpp"
#include "membrane/membrane.hpp"
#include "membrane/red_cell.hpp"
#include "membrane/volume_constraint.hpp"
#include "membrane/wlc_pow.hpp"
#include "test_helpers.hpp"

using namespace biofsi::membrane;
using biofsi::membrane::test_support::finite_difference_forces;
using biofsi::membrane::test_support::forces_of;
using biofsi::membrane::test_support::perturbed;

namespace {

enum class Shape { sphere, red_cell };

TriangleMesh reference_mesh(Shape shape) { return shape == Shape::sphere ? icosphere(2, 4.5) : red_cell_mesh(2); }

// The terms with the Table 6.1 constants (and mu0 of F10); each is tested on its own.
// With prestressed: also bending with one theta0 for all pairs (F10's form), whose reference
// is not bending-free.
std::vector<std::unique_ptr<EnergyTerm>> every_term(const TriangleMesh& mesh, bool prestressed = true) {
  const MembraneParameters p;
  std::vector<std::unique_ptr<EnergyTerm>> terms;
  terms.push_back(std::make_unique<WlcPowSprings>(mesh, p.wlc));
  WlcPowParameters given_p = p.wlc;
  given_p.persistence_length = 0.01;  // one p for all springs (F10's uniform choice)
  terms.push_back(std::make_unique<WlcPowSprings>(mesh, given_p));
  terms.push_back(std::make_unique<DihedralBending>(mesh, p.bending_stiffness));
  if (prestressed) terms.push_back(std::make_unique<DihedralBending>(mesh, p.bending_stiffness, 0.1));
  terms.push_back(std::make_unique<GlobalAreaConstraint>(mesh, p.global_area_modulus));
  terms.push_back(std::make_unique<LocalAreaConstraint>(mesh, p.local_area_modulus));
  terms.push_back(std::make_unique<VolumeConstraint>(mesh, p.volume_modulus));
  return terms;
}

double mean_edge(const TriangleMesh& mesh) {
  double sum = 0.0;
  for (const auto& [i, j] : mesh.edges()) sum += (mesh.vertices().col(i) - mesh.vertices().col(j)).norm();
  return sum / static_cast<double>(mesh.edges().size());
}

class EveryTerm : public ::testing::TestWithParam<Shape> {};

}  // namespace

TEST_P(EveryTerm, ForceIsMinusTheGradientOfTheEnergy) {
  const TriangleMesh mesh = reference_mesh(GetParam());
  const double l0 = mean_edge(mesh);
  for (unsigned seed : {1u, 2u}) {
    const Eigen::Matrix3Xd x = perturbed(mesh.vertices(), 0.1 * l0, seed);
    for (const auto& term : every_term(mesh)) {
      const Eigen::Matrix3Xd analytic = forces_of(*term, x);
      const Eigen::Matrix3Xd numeric =
          finite_difference_forces([&](const Eigen::Matrix3Xd& y) { return term->energy(y); }, x, 1e-5 * l0);
      const double error = (analytic - numeric).norm() / analytic.norm();
      EXPECT_LT(error, 1e-6) << term->name() << " seed " << seed;
      EXPECT_GT(analytic.norm(), 0.0) << term->name();
    }
  }
}

TEST_P(EveryTerm, TotalForceAndTorqueVanish) {
  const TriangleMesh mesh = reference_mesh(GetParam());
  const Eigen::Matrix3Xd x = perturbed(mesh.vertices(), 0.1 * mean_edge(mesh), 3);
  // About a point away from the cell too: the torque of forces that sum to zero is the
  // same about every point.
  const Eigen::Vector3d origin(2.0, -1.0, 3.0);
  for (const auto& term : every_term(mesh)) {
    const Eigen::Matrix3Xd f = forces_of(*term, x);
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
    double scale = 0.0, torque_scale = 0.0;
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      force += f.col(i);
      const Eigen::Vector3d r = x.col(i) - origin;
      torque += r.cross(f.col(i));
      scale += f.col(i).norm();
      torque_scale += r.norm() * f.col(i).norm();
    }
    EXPECT_LT(force.norm(), 1e-11 * scale) << term->name();
    EXPECT_LT(torque.norm(), 1e-11 * torque_scale) << term->name();
  }
}

TEST_P(EveryTerm, ReferenceStateIsStressFree) {
  const TriangleMesh mesh = reference_mesh(GetParam());
  const double l0 = mean_edge(mesh);
  const MembraneParameters p;
  // A force scale: one spring stretched by 1% (k ~ (4/sqrt3) mu0).
  const double scale = p.wlc.shear_modulus * l0 * 0.01;
  for (const auto& term : every_term(mesh, false)) {
    const Eigen::Matrix3Xd f = forces_of(*term, mesh.vertices());
    EXPECT_LT(f.colwise().norm().maxCoeff(), 1e-9 * scale) << term->name();
  }
  // ... and a perturbed state is not (the check above can fail).
  const Eigen::Matrix3Xd x = perturbed(mesh.vertices(), 0.01 * l0, 4);
  const Membrane membrane(mesh, p);
  Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, x.cols());
  membrane.add_forces(x, f);
  EXPECT_GT(f.colwise().norm().maxCoeff(), scale);
}

INSTANTIATE_TEST_SUITE_P(Membrane, EveryTerm, ::testing::Values(Shape::sphere, Shape::red_cell),
                         [](const ::testing::TestParamInfo<Shape>& info) {
                           return info.param == Shape::sphere ? "sphere" : "red_cell";
                         });

TEST(Membrane, SumsTheSwitchedOnTerms) {
  const TriangleMesh mesh = icosphere(1, 4.5);
  const Eigen::Matrix3Xd x = perturbed(mesh.vertices(), 0.2, 5);
  MembraneParameters p;
  const Membrane all(mesh, p);
  EXPECT_EQ(all.terms().size(), 5u);
  double sum = 0.0;
  for (const auto& e : all.energies(x)) sum += e.energy;
  EXPECT_NEAR(all.energy(x), sum, 1e-9 * std::abs(sum));
  p.springs = p.global_area = p.local_area = false;
  const Membrane two(mesh, p);
  ASSERT_EQ(two.terms().size(), 2u);
  const double bending = DihedralBending(mesh, p.bending_stiffness).energy(x);
  const double volume = VolumeConstraint(mesh, p.volume_modulus).energy(x);
  EXPECT_NEAR(two.energy(x), bending + volume, 1e-9 * (bending + volume));
  Eigen::Matrix3Xd wrong(3, 5);
  EXPECT_THROW(two.add_forces(x, wrong), std::invalid_argument);
}

TEST(Membrane, RejectsBadParameters) {
  const TriangleMesh mesh = icosphere(1, 1.0);
  MembraneParameters p;
  p.wlc.x0 = 1.0;
  EXPECT_THROW(Membrane(mesh, p), std::invalid_argument);
  p = MembraneParameters{};
  p.volume_modulus = -1.0;
  EXPECT_THROW(Membrane(mesh, p), std::invalid_argument);
  p = MembraneParameters{};
  p.wlc.persistence_length = 0.0;
  EXPECT_THROW(Membrane(mesh, p), std::invalid_argument);
  p.springs = false;  // the spring parameters do not matter then
  EXPECT_NO_THROW(Membrane(mesh, p));
}

TEST(WlcPowSprings, OverstretchedSpringIsAnError) {
  const TriangleMesh mesh = icosphere(1, 1.0);
  const WlcPowSprings springs(mesh, WlcPowParameters{});
  const Eigen::Matrix3Xd x = 3.0 * mesh.vertices();  // l = 3 l0 > l_max = 2.2 l0
  EXPECT_GT(springs.largest_extension(x), 1.0);
  EXPECT_THROW(springs.energy(x), std::domain_error);
}
