// The cell-list neighbour search against brute force, open and periodic.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "adhesion/ligand_grid.hpp"

using namespace biofsi::adhesion;

namespace {

Eigen::Matrix3Xd random_points(int n, const Vec3& lo, const Vec3& hi, unsigned seed) {
  std::mt19937 rng(seed);
  Eigen::Matrix3Xd x(3, n);
  for (int k = 0; k < n; ++k)
    for (int a = 0; a < 3; ++a) x(a, k) = std::uniform_real_distribution<double>(lo[a], hi[a])(rng);
  return x;
}

std::vector<int> brute_force(const LigandGrid& g, const Vec3& x) {
  std::vector<int> out;
  for (int i = 0; i < g.ligands().cols(); ++i)
    if (g.separation(x, g.ligands().col(i)).norm() < g.radius()) out.push_back(i);
  return out;
}

std::vector<int> grid_search(const LigandGrid& g, const Vec3& x) {
  std::vector<int> out;
  g.for_each_within(x, [&](int i, const Vec3& d, double l) {
    EXPECT_NEAR(d.norm(), l, 1e-15);
    out.push_back(i);
  });
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(LigandGrid, FindsExactlyTheLigandsWithinTheRadius) {
  for (const Vec3& periods : {Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(3, 2.5, 0.45)}) {
    const Eigen::Matrix3Xd ligands = random_points(3000, Vec3(0, 0, 0), Vec3(3, 2.5, 0.45), 1);
    const LigandGrid g(ligands, 0.2, periods);
    // Queries inside, near and beyond the ligands' extent (images for periodic axes).
    const Eigen::Matrix3Xd queries = random_points(2000, Vec3(-1, -1, -1), Vec3(4, 3.5, 1.5), 2);
    long found = 0;
    for (int q = 0; q < queries.cols(); ++q) {
      const std::vector<int> a = grid_search(g, queries.col(q)), b = brute_force(g, queries.col(q));
      EXPECT_EQ(a, b) << "query " << queries.col(q).transpose() << " periods " << periods.transpose();
      found += a.size();
    }
    EXPECT_GT(found, 1000);
  }
}

TEST(LigandGrid, PeriodShorterThanTwoRadiiIsRejected) {
  const Eigen::Matrix3Xd ligands = Eigen::Matrix3Xd::Zero(3, 1);
  EXPECT_THROW(LigandGrid(ligands, 0.2, Vec3(0.3, 0, 0)), std::invalid_argument);
  EXPECT_THROW(LigandGrid(ligands, 0.0), std::invalid_argument);
}
