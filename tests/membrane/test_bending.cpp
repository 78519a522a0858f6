// The bending term against small-angle theory: a sphere triangulated into N_e edges of length
// l stores sum k_b (1 - cos theta) ~ N_e k_b theta^2 / 2 with theta = l / (sqrt3 R) (the
// distance of neighbouring triangle centroids over R), which is 4 pi k_b / sqrt3 for any
// resolution; and a uniform theta0 equal to the sphere's angle removes most of it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "membrane/dihedral_angle.hpp"
#include "membrane/dihedral_bending.hpp"
#include "membrane/icosphere.hpp"

using namespace biofsi::membrane;

TEST(DihedralBending, SphereEnergyMatchesSmallAngleTheory) {
  const double k_b = 2.5, theory = 4.0 * std::numbers::pi * k_b / std::sqrt(3.0);
  for (int level : {2, 3, 4}) {
    const TriangleMesh sphere = icosphere(level, 3.0);
    const DihedralBending flat_reference(sphere, k_b, 0.0);
    // The icosphere's triangles are not all equilateral: 3.5% above the ideal value.
    EXPECT_NEAR(flat_reference.energy(sphere.vertices()) / theory, 1.0, 0.05) << level;
    // Its reference is stress-free with theta0 per pair, not with theta0 = 0: the energy is
    // round-off, k_b (1 - cos^2 - sin^2) of a few ulp per pair.
    const double pairs = static_cast<double>(sphere.dihedrals().size());
    EXPECT_NEAR(DihedralBending(sphere, k_b).energy(sphere.vertices()), 0.0, 1e-15 * k_b * pairs) << level;
  }
}

TEST(DihedralBending, UniformSpontaneousAngleOfTheSphere) {
  const TriangleMesh sphere = icosphere(3, 1.0);
  const auto& x = sphere.vertices();
  double mean = 0.0;
  for (const auto& [a, b, c, d] : sphere.dihedrals()) mean += dihedral_angle(x.col(a), x.col(b), x.col(c), x.col(d));
  mean /= static_cast<double>(sphere.dihedrals().size());
  const double ideal = std::sqrt(8.0 * std::numbers::pi / (3.0 * std::sqrt(3.0) * (sphere.vertex_count() - 2)));
  EXPECT_NEAR(mean / ideal, 1.0, 0.02);  // theta = l/(sqrt3 R), l^2 = 8 pi R^2/(sqrt3 (N_v - 2))
  const double with_mean = DihedralBending(sphere, 1.0, mean).energy(x);
  const double with_zero = DihedralBending(sphere, 1.0, 0.0).energy(x);
  EXPECT_LT(with_mean, 0.05 * with_zero);
  EXPECT_THROW(DihedralBending(sphere, -1.0), std::invalid_argument);
}
