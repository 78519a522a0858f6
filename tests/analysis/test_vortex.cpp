// Vorticity and Q of fields whose answers are known: central and one-sided second-order
// differences are exact for fields up to quadratic, so these hold to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "analysis/vortex.hpp"

namespace biofsi::analysis {
namespace {

using Field = std::function<std::array<double, 3>(double, double, double)>;

GridVelocity sample(std::array<int, 3> n, std::array<bool, 3> periodic, const Field& f) {
  GridVelocity v;
  v.nodes = n, v.periodic = periodic;
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) {
        const auto u = f(x, y, z);
        for (int c = 0; c < 3; ++c) v.u[c].push_back(u[c]);
      }
  return v;
}

TEST(VortexFields, SolidBodyRotationHasQEqualOmegaSquaredAndVorticityTwiceOmega) {
  const double omega = 0.01;
  const auto v = sample({6, 7, 5}, {false, false, false}, [&](double x, double y, double) {
    return std::array<double, 3>{-omega * y, omega * x, 0.0};
  });
  const VortexFields f = vortex_fields(v);
  for (std::size_t k = 0; k < f.q.size(); ++k) {
    EXPECT_NEAR(f.q[k], omega * omega, 1e-18);
    EXPECT_NEAR(f.vorticity[2][k], 2.0 * omega, 1e-15);
    EXPECT_NEAR(f.vorticity[0][k], 0.0, 1e-15);
  }
}

TEST(VortexFields, PureStrainHasNegativeQAndNoVorticity) {
  const double a = 0.02;
  const auto v = sample({5, 5, 5}, {false, false, false}, [&](double x, double y, double) {
    return std::array<double, 3>{a * x, -a * y, 0.0};
  });
  const VortexFields f = vortex_fields(v);
  for (std::size_t k = 0; k < f.q.size(); ++k) {
    EXPECT_NEAR(f.q[k], -a * a, 1e-18);  // -(1/2)(a^2 + a^2)
    EXPECT_NEAR(f.vorticity[2][k], 0.0, 1e-15);
  }
}

TEST(VortexFields, WallBoundedShearHasZeroQAtTheWallsToo) {
  // Couette-Poiseuille u_x(z) = z (8 - z) / 100, periodic in x and y, walls at the z ends:
  // the one-sided differences at z = 0 and z = nz - 1 are exact for a quadratic.
  const auto v = sample({4, 3, 9}, {true, true, false}, [](double, double, double z) {
    return std::array<double, 3>{z * (8.0 - z) / 100.0, 0.0, 0.0};
  });
  const VortexFields f = vortex_fields(v);
  for (int z = 0; z < 9; ++z) {
    const std::size_t k = std::size_t(1 + 4 * (2 + 3 * z));
    EXPECT_NEAR(f.q[k], 0.0, 1e-18) << z;                                 // shear: |W| = |S|
    EXPECT_NEAR(f.vorticity[1][k], (8.0 - 2.0 * z) / 100.0, 1e-15) << z;  // d u_x / d z
  }
}

TEST(VortexFields, PeriodicAxesWrap) {
  // u_y = sin(2 pi x / n) on a periodic x axis: the central difference across the seam
  // equals the one in the middle of the period (same phase step).
  const int n = 8;
  const auto v = sample({n, 3, 3}, {true, true, true}, [&](double x, double, double) {
    return std::array<double, 3>{0.0, std::sin(2.0 * std::numbers::pi * x / n), 0.0};
  });
  const VortexFields f = vortex_fields(v);
  auto at = [&](int x) { return f.vorticity[2][std::size_t(x + n * (1 + 3 * 1))]; };
  const double exact = std::sin(2.0 * std::numbers::pi / n);  // (sin(k h) - sin(-k h)) / 2 at x = 0
  EXPECT_NEAR(at(0), exact, 1e-15);
  EXPECT_NEAR(at(n / 2), -exact, 1e-15);
}

TEST(VortexFields, RejectsTooFewNodesOnAWallBoundedAxis) {
  const auto v = sample({4, 4, 2}, {true, true, false}, [](double, double, double) {
    return std::array<double, 3>{0.0, 0.0, 0.0};
  });
  EXPECT_THROW(vortex_fields(v), std::invalid_argument);
}

}  // namespace
}  // namespace biofsi::analysis
