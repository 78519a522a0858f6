// Receptor and ligand placement: vertex areas, systematic sampling with inclusion
// probability density * area, ligands uniform by area on a parametrised patch.
#include <gtest/gtest.h>

#include <cmath>

#include "adhesion/sites.hpp"

using namespace biofsi::adhesion;

namespace {

// n x n squares of side h in the plane z = 0, each split into two triangles.
struct Mesh {
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi triangles;
};
Mesh flat_mesh(int n, double h) {
  Mesh m{Eigen::Matrix3Xd(3, (n + 1) * (n + 1)), Eigen::Matrix3Xi(3, 2 * n * n)};
  auto id = [n](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.vertices.col(id(i, j)) = Eigen::Vector3d(i * h, j * h, 0);
  int t = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.triangles.col(t++) = Eigen::Vector3i(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.triangles.col(t++) = Eigen::Vector3i(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

SurfacePatch sphere(double radius) {
  return {[radius](double theta, double phi) {
            return Eigen::Vector3d(radius * std::sin(theta) * std::cos(phi), radius * std::sin(theta) * std::sin(phi),
                                   radius * std::cos(theta));
          },
          0.0, M_PI, 0.0, 2.0 * M_PI};
}

}  // namespace

TEST(AdhesionSites, VertexAreasSumToTheMeshArea) {
  const Mesh m = flat_mesh(20, 0.3);
  const Eigen::VectorXd a = vertex_areas(m.vertices, m.triangles);
  EXPECT_NEAR(a.sum(), 36.0, 1e-12);
  EXPECT_NEAR(a[0], 0.09 / 3.0, 1e-15);       // corner in two triangles of h^2/2
  EXPECT_NEAR(a[21 * 10 + 10], 0.09, 1e-15);  // interior vertex: six thirds of half squares
}

TEST(AdhesionSites, SystematicSampleCountIsFloorOrCeilOfTheExpectedNumber) {
  const Mesh m = flat_mesh(30, 0.3);  // area 81, vertex area 0.09 <= 1 / 4.63
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const std::vector<int> sites = receptor_sites(m.vertices, m.triangles, 4.63, seed);
    const double expected = 4.63 * 81.0;
    EXPECT_GE(static_cast<double>(sites.size()), std::floor(expected) - 1e-9);
    EXPECT_LE(static_cast<double>(sites.size()), std::ceil(expected) + 1e-9);
    EXPECT_TRUE(std::is_sorted(sites.begin(), sites.end()));
    EXPECT_TRUE(std::adjacent_find(sites.begin(), sites.end()) == sites.end());
  }
  EXPECT_EQ(receptor_sites(m.vertices, m.triangles, 4.63, 3), receptor_sites(m.vertices, m.triangles, 4.63, 3));
}

TEST(AdhesionSites, InclusionProbabilityIsDensityTimesArea) {
  // Unequal areas: 0.1, 0.2, ..., 0.9 repeated; density 1.
  Eigen::VectorXd areas(900);
  for (int i = 0; i < 900; ++i) areas[i] = 0.1 * (1 + i % 9);
  std::vector<int> hits(9, 0);
  const int seeds = 400;
  for (int seed = 1; seed <= seeds; ++seed)
    for (int i : systematic_sample(areas, 1.0, seed)) ++hits[i % 9];
  for (int c = 0; c < 9; ++c) {
    const double p = 0.1 * (1 + c), trials = 100.0 * seeds;
    EXPECT_NEAR(hits[c] / trials, p, 4.0 * std::sqrt(p * (1 - p) / trials) + 1e-12) << c;
  }
}

TEST(AdhesionSites, TooCoarseAMeshIsAnError) {
  const Mesh m = flat_mesh(5, 1.0);  // interior vertex area 1 > 1 / 4.63
  try {
    receptor_sites(m.vertices, m.triangles, 4.63, 1);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("density * area"), std::string::npos);
  }
  EXPECT_THROW(systematic_sample(Eigen::VectorXd::Ones(3), 0.0, 1), std::invalid_argument);
}

TEST(AdhesionSites, LigandsFromSamplesHaveTheRequestedDensity) {
  const Mesh m = flat_mesh(40, 0.25);
  const Eigen::VectorXd areas = vertex_areas(m.vertices, m.triangles);
  const Eigen::Matrix3Xd l = ligands_from_samples(m.vertices, areas, 1.73, 5);
  EXPECT_NEAR(static_cast<double>(l.cols()), 1.73 * 100.0, 1.0);
}

TEST(AdhesionSites, LigandsOnASphereAreUniformByArea) {
  const double R = 3.0;
  const SurfacePatch s = sphere(R);
  EXPECT_NEAR(patch_area(s), 4.0 * M_PI * R * R, 1e-3 * 4.0 * M_PI * R * R);
  const Eigen::Matrix3Xd l = ligands_on_patch(s, 20.0, 9);
  EXPECT_EQ(l.cols(), std::lround(20.0 * 4.0 * M_PI * R * R));
  for (int k = 0; k < l.cols(); ++k) EXPECT_NEAR(l.col(k).norm(), R, 1e-12);
  // Archimedes: z is uniform on [-R, R] for points uniform by area; a uniform (theta, phi)
  // sampler would crowd the poles instead.
  const int bins = 6;
  std::vector<int> count(bins, 0);
  for (int k = 0; k < l.cols(); ++k) ++count[std::min(bins - 1, static_cast<int>((l(2, k) + R) / (2 * R) * bins))];
  const double expected = static_cast<double>(l.cols()) / bins;
  for (int c : count) EXPECT_NEAR(c, expected, 4.0 * std::sqrt(expected));
  EXPECT_NEAR(l.rowwise().mean().norm(), 0.0, 4.0 * R / std::sqrt(3.0 * l.cols()));
}

TEST(AdhesionSites, BadPatchIsRejected) {
  SurfacePatch s = sphere(1.0);
  s.u_max = s.u_min;
  EXPECT_THROW(ligands_on_patch(s, 1.0, 1), std::invalid_argument);
  EXPECT_THROW(ligands_on_patch(sphere(1.0), -1.0, 1), std::invalid_argument);
}
