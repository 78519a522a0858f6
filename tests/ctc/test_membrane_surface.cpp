// The membrane as an impermeable surface: closest points against brute-force sampling, and
// the inside/outside test of a triangulated sphere against the exact sphere away from it.
#include <gtest/gtest.h>

#include <random>

#include "ctc/membrane_surface.hpp"
#include "membrane/icosphere.hpp"

using namespace biofsi::ctc;

TEST(ClosestPointOnTriangle, MatchesDenseSampling) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const Vec3 p = 2.0 * Vec3(u(rng), u(rng), u(rng));
    Vec3 w;
    const Vec3 q = closest_point_on_triangle(p, a, b, c, w);
    EXPECT_NEAR(w.sum(), 1.0, 1e-12);
    EXPECT_GE(w.minCoeff(), -1e-12);
    EXPECT_NEAR((w[0] * a + w[1] * b + w[2] * c - q).norm(), 0.0, 1e-12);
    double best = INFINITY;  // dense barycentric grid: no point of the triangle is nearer
    const int n = 200;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const double s = double(i) / n, t = double(j) / n;
        best = std::min(best, (p - ((1 - s - t) * a + s * b + t * c)).norm());
      }
    EXPECT_LE((p - q).norm(), best + 1e-12);
    EXPECT_GE((p - q).norm(), best - 2e-2 * (b - a).norm());
  }
}

TEST(MembraneSurface, SidesOfASphereAndTheSurfaceVelocity) {
  const double R = 4.5;
  const Vec3 centre(1.0, 2.0, 3.0);
  const auto mesh = biofsi::membrane::icosphere(4, R, centre);
  MembraneSurface s(mesh, 1.0);
  const Eigen::Matrix3Xd v = Eigen::Vector3d(0.5, -1.0, 2.0).replicate(1, mesh.vertex_count());
  s.update(mesh.vertices(), v);
  EXPECT_NEAR(s.centroid().x(), centre.x(), 1e-12);
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  // The flat triangles lie inside the sphere by at most R (1 - cos(edge/2R)) ~ 0.01: test
  // points further than 0.05 from it.
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 dir = Vec3(g(rng), g(rng), g(rng)).normalized();
    const double r = std::uniform_real_distribution<double>(0.0, 2.0 * R)(rng);
    if (std::abs(r - R) < 0.05) continue;
    const Vec3 x = centre + r * dir;
    EXPECT_EQ(s.inside(x), r < R) << "r = " << r;
    SurfacePoint p;
    if (s.nearest(x, p)) {
      EXPECT_NEAR(p.distance, r - R, 0.02);
      EXPECT_GT(p.normal.dot(dir), 0.99);
      EXPECT_NEAR((p.velocity - v.col(0)).norm(), 0.0, 1e-12);
    } else {
      EXPECT_GT(std::abs(r - R), 0.9);  // nothing within reach = 1
    }
  }
}

// A flattened cell (an ellipsoid with semi-axes 4.5, 4.5, 2): points inside but further than
// reach from the membrane and further from the centroid than its inner radius are still
// inside (the failure of a centroid-distance fallback).
TEST(MembraneSurface, InsideAFlattenedCellFarFromItsMembrane) {
  const auto sphere = biofsi::membrane::icosphere(4, 1.0);
  Eigen::Matrix3Xd x = sphere.vertices();
  x.row(0) *= 4.5, x.row(1) *= 4.5, x.row(2) *= 2.0;
  MembraneSurface s(sphere, 1.0);
  s.update(x, Eigen::Matrix3Xd::Zero(3, x.cols()));
  EXPECT_NEAR(s.inner_radius(), 2.0, 1e-9);
  for (double r : {3.0, 3.2, 3.4}) {
    const Vec3 p(r, 0.0, 0.0);  // inner radius 2 < r, membrane 4.5 - r >= 1.1 > reach away
    SurfacePoint q;
    EXPECT_FALSE(s.nearest(p, q));
    EXPECT_TRUE(s.inside(p)) << r;
    EXPECT_FALSE(s.inside(Vec3(0.0, 0.0, 3.2)));  // outside above the flat face
  }
}
