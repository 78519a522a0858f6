// The D3Q19 descriptor against its defining properties and the thesis matrix.
#include <gtest/gtest.h>

#include "lattice/d3q19.hpp"
#include "lattice/equilibrium.hpp"
#include "lattice/mrt.hpp"

using namespace biofsi::lattice;

TEST(D3Q19, WeightsSumToOneAndSecondMomentIsIsotropic) {
  double sum = 0;
  for (int i = 0; i < Q; ++i) sum += w[i];
  EXPECT_DOUBLE_EQ(sum, 1.0);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double m = 0;
      for (int i = 0; i < Q; ++i) m += w[i] * c[i][a] * c[i][b];
      EXPECT_NEAR(m, a == b ? cs2 : 0.0, 1e-15) << a << b;
    }
}

TEST(D3Q19, OddMomentsVanishAndFourthMomentIsIsotropic) {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int g = 0; g < 3; ++g) {
        double m1 = 0, m3 = 0;
        for (int i = 0; i < Q; ++i) {
          m1 += w[i] * c[i][a];
          m3 += w[i] * c[i][a] * c[i][b] * c[i][g];
        }
        EXPECT_NEAR(m1, 0, 1e-15);
        EXPECT_NEAR(m3, 0, 1e-15);
        for (int d = 0; d < 3; ++d) {
          double m4 = 0;
          for (int i = 0; i < Q; ++i) m4 += w[i] * c[i][a] * c[i][b] * c[i][g] * c[i][d];
          const double iso = cs2 * cs2 * ((a == b) * (g == d) + (a == g) * (b == d) + (a == d) * (b == g));
          EXPECT_NEAR(m4, iso, 1e-15) << a << b << g << d;
        }
      }
}

TEST(D3Q19, OppositeAndMirror) {
  for (int i = 0; i < Q; ++i) {
    for (int a = 0; a < 3; ++a) EXPECT_EQ(c[opposite[i]][a], -c[i][a]);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(c[mirror[a][i]][a], -c[i][a]);
      EXPECT_EQ(c[mirror[a][i]][(a + 1) % 3], c[i][(a + 1) % 3]);
    }
  }
}

// The matrix printed in the thesis after eq. 22 (rows in d'Humieres' order; INTERPRETATIONS.md:
// LBM: MRT moment order and velocity order).
static const int thesis_M[19][19] = {
    {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1},
    {-30, -11, -11, -11, -11, -11, -11, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8},
    {12, -4, -4, -4, -4, -4, -4, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1},
    {0, 1, -1, 0, 0, 0, 0, 1, -1, 1, -1, 1, -1, 1, -1, 0, 0, 0, 0},
    {0, -4, 4, 0, 0, 0, 0, 1, -1, 1, -1, 1, -1, 1, -1, 0, 0, 0, 0},
    {0, 0, 0, 1, -1, 0, 0, 1, 1, -1, -1, 0, 0, 0, 0, 1, -1, 1, -1},
    {0, 0, 0, -4, 4, 0, 0, 1, 1, -1, -1, 0, 0, 0, 0, 1, -1, 1, -1},
    {0, 0, 0, 0, 0, 1, -1, 0, 0, 0, 0, 1, 1, -1, -1, 1, 1, -1, -1},
    {0, 0, 0, 0, 0, -4, 4, 0, 0, 0, 0, 1, 1, -1, -1, 1, 1, -1, -1},
    {0, 2, 2, -1, -1, -1, -1, 1, 1, 1, 1, 1, 1, 1, 1, -2, -2, -2, -2},
    {0, -4, -4, 2, 2, 2, 2, 1, 1, 1, 1, 1, 1, 1, 1, -2, -2, -2, -2},
    {0, 0, 0, 1, 1, -1, -1, 1, 1, 1, 1, -1, -1, -1, -1, 0, 0, 0, 0},
    {0, 0, 0, -2, -2, 2, 2, 1, 1, 1, 1, -1, -1, -1, -1, 0, 0, 0, 0},
    {0, 0, 0, 0, 0, 0, 0, 1, -1, -1, 1, 0, 0, 0, 0, 0, 0, 0, 0},
    {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, -1, -1, 1},
    {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, -1, -1, 1, 0, 0, 0, 0},
    {0, 0, 0, 0, 0, 0, 0, 1, -1, 1, -1, -1, 1, -1, 1, 0, 0, 0, 0},
    {0, 0, 0, 0, 0, 0, 0, -1, -1, 1, 1, 0, 0, 0, 0, 1, -1, 1, -1},
    {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, -1, -1, -1, -1, 1, 1},
};

TEST(Mrt, MatrixEqualsTheThesisMatrix) {
  for (int r = 0; r < Q; ++r)
    for (int i = 0; i < Q; ++i) EXPECT_EQ(M[r][i], thesis_M[r][i]) << "row " << r << " col " << i;
}

TEST(Mrt, InverseTimesMatrixIsIdentity) {
  for (int r = 0; r < Q; ++r)
    for (int k = 0; k < Q; ++k) {
      double s = 0;
      for (int i = 0; i < Q; ++i) s += M[r][i] * M_inverse[i][k];
      EXPECT_NEAR(s, r == k ? 1.0 : 0.0, 1e-14);
    }
}

TEST(Equilibrium, MomentsAreDensityMomentumAndMomentumFlux) {
  const double rho = 1.07;
  const Vec3 u{0.03, -0.02, 0.05};
  const auto f = equilibrium(rho, u);
  EXPECT_NEAR(density(f), rho, 1e-15);
  const auto j = momentum(f);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(j[a], rho * u[a], 1e-15);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double P = 0;
      for (int i = 0; i < Q; ++i) P += c[i][a] * c[i][b] * f[i];
      EXPECT_NEAR(P, rho * cs2 * (a == b) + rho * u[a] * u[b], 1e-15);
    }
}
