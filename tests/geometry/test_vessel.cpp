// The curved vessel of Fig. 6.1 (as chosen in solver/geometry/vessel.hpp) and its straight
// control: signed distance against closed forms on the straights and the arcs, C1 joints,
// equal centreline lengths, periodicity along y, bilateral symmetry, the normal as the
// gradient of the distance, the bounding box.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/vessel.hpp"

using namespace biofsi::geometry;

namespace {

const VesselLayout thesis{};  // D = 14, R1 = 28, R2 = 42, theta = pi/2, L_s = 30

Vec3 random_in_box(std::mt19937& rng, const Eigen::AlignedBox3d& box, double margin) {
  Vec3 x;
  for (int a = 0; a < 3; ++a)
    x[a] = std::uniform_real_distribution<double>(box.min()[a] - margin, box.max()[a] + margin)(rng);
  return x;
}

}  // namespace

TEST(Vessel, SignedDistanceOnTheStraightsIsTheCylinderDistance) {
  const Vessel v = curved_vessel(thesis);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    // Inlet straight (0 <= y <= 15) and the previous copy's outlet (-15 <= y < 0); within
    // 10 of the axis every arc is further than 15 away.
    const double y = 15.0 * u(rng), dx = 7.0 * u(rng), dz = 7.0 * u(rng);
    const Vec3 x(dx, y, 7.0 + dz);
    EXPECT_NEAR(v.signed_distance(x), std::hypot(dx, dz) - 7.0, 1e-12) << x.transpose();
    EXPECT_NEAR((v.flow_direction(x) - Vec3::UnitY()).norm(), 0.0, 1e-15);
  }
}

TEST(Vessel, ArcCentresFollowTheLayout) {
  // theta = pi/2: quarter circle up, half circle over the top, quarter circle down.
  const Vessel v = curved_vessel(thesis);
  const auto& p = v.centreline().pieces();
  ASSERT_EQ(p.size(), 5u);
  const double Ls = 30, R1 = 28, R2 = 42, z0 = 7;
  EXPECT_NEAR((p[1].centre() - Vec3(0, Ls, z0 + R1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p[2].centre() - Vec3(0, Ls + R1 + R2, z0 + R1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p[3].centre() - Vec3(0, Ls + 2 * R1 + 2 * R2, z0 + R1)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(p[1].radius(), R1);
  EXPECT_DOUBLE_EQ(p[2].radius(), R2);
  EXPECT_DOUBLE_EQ(p[3].radius(), R1);
  EXPECT_NEAR((p[4].end() - Vec3(0, 2 * Ls + 2 * R1 + 2 * R2, z0)).norm(), 0.0, 1e-12);
}

TEST(Vessel, SignedDistanceInTheBendsIsTheTorusDistance) {
  for (double theta : {M_PI / 2.0, M_PI / 3.0, 0.2}) {
    VesselLayout layout = thesis;
    layout.bend_angle = theta;
    const Vessel v = curved_vessel(layout);
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int arc = 1; arc <= 3; ++arc) {
      const CurvePiece& piece = v.centreline().pieces()[arc];
      const double R = piece.radius();
      for (int k = 0; k < 500; ++k) {
        // A point in the normal plane of an interior arc point, within 9 of the centreline.
        const double t = piece.length() * (0.05 + 0.9 * u(rng));
        const Vec3 radial = (piece.point(t) - piece.centre()) / R;
        const double rho = R + 9.0 * (2.0 * u(rng) - 1.0), xi = 6.0 * (2.0 * u(rng) - 1.0);
        const Vec3 x = piece.centre() + rho * radial + xi * Vec3::UnitX();
        EXPECT_NEAR(v.signed_distance(x), std::hypot(rho - R, xi) - 7.0, 1e-11);
        // Azimuthal flow direction: normal to the radial direction and to the bend axis.
        const Vec3 f = v.flow_direction(x);
        EXPECT_NEAR(f.norm(), 1.0, 1e-14);
        EXPECT_NEAR(f.dot(radial), 0.0, 1e-12);
        EXPECT_NEAR(f.x(), 0.0, 1e-14);
      }
    }
  }
}

TEST(Vessel, TangentAndPositionAreContinuousAtTheJoints) {
  for (double theta : {M_PI / 2.0, 1.0}) {
    VesselLayout layout = thesis;
    layout.bend_angle = theta;
    const Vessel v = curved_vessel(layout);
    const PiecewiseCurve& c = v.centreline();
    EXPECT_LT(c.max_tangent_jump(), 1e-12);
    EXPECT_LT(c.max_position_jump(), 1e-12);
    // Independently of the pieces' own formulas: one-sided difference quotients of the
    // position agree on both sides of each joint (including the periodic seam s = 0).
    const double h = 1e-5;
    for (int j = 0; j <= static_cast<int>(c.pieces().size()); ++j) {
      const double s = c.piece_start(j);
      const Vec3 left = (c.point(s) - c.point(s - h)) / h;
      const Vec3 right = (c.point(s + h) - c.point(s)) / h;
      EXPECT_LT((left - right).norm(), 1e-5) << "joint " << j;
      EXPECT_LT((right - c.tangent(s)).norm(), 1e-5);
    }
    EXPECT_NEAR((c.tangent(0.0) - Vec3::UnitY()).norm(), 0.0, 1e-15);
    EXPECT_NEAR((c.tangent(std::nextafter(c.length(), 0.0)) - Vec3::UnitY()).norm(), 0.0, 1e-12);
  }
}

TEST(Vessel, CurvedAndStraightCentrelinesHaveTheSameLength) {
  const Vessel curved = curved_vessel(thesis), straight = straight_vessel(thesis);
  // Polyline length of the sampled curve: converges as O(h^2) to the true arclength.
  const int n = 200000;
  double polyline = 0.0;
  for (int k = 0; k < n; ++k) {
    const double s0 = curved.centreline_length() * k / n;
    const double s1 = curved.centreline_length() * (k + 1) / n;
    polyline += (curved.centreline().point(s1) - curved.centreline().point(s0)).norm();
  }
  const double expected = 2.0 * 30.0 + M_PI * (28.0 + 42.0);
  EXPECT_NEAR(polyline, expected, 1e-6);
  EXPECT_NEAR(curved.centreline_length(), expected, 1e-12);
  EXPECT_NEAR(straight.centreline_length(), curved.centreline_length(), 1e-12);
  EXPECT_NEAR(straight.period_length(), straight.centreline_length(), 1e-12);
  EXPECT_NEAR(curved.period_length(), 2.0 * 30.0 + 2.0 * (28.0 + 42.0), 1e-12);
}

TEST(Vessel, IsPeriodicAlongY) {
  for (const Vessel& v : {curved_vessel(thesis), straight_vessel(thesis)}) {
    const double P = v.period_length();
    std::mt19937 rng(3);
    for (int k = 0; k < 1000; ++k) {
      const Vec3 x = random_in_box(rng, v.bounding_box(), 5.0);
      for (int copies : {-2, -1, 1, 3}) {
        const Vec3 shifted = x + copies * P * Vec3::UnitY();
        EXPECT_NEAR(v.signed_distance(shifted), v.signed_distance(x), 1e-10);
        EXPECT_NEAR((v.flow_direction(shifted) - v.flow_direction(x)).norm(), 0.0, 1e-9);
      }
    }
    const PiecewiseCurve& c = v.centreline();
    for (double s : {0.0, 12.3, 100.0, 250.0})
      EXPECT_NEAR((c.point(s + c.length()) - c.point(s) - P * Vec3::UnitY()).norm(), 0.0, 1e-10);
  }
}

TEST(Vessel, IsBilaterallySymmetric) {
  const Vessel v = curved_vessel(thesis);
  const double mid = 0.5 * v.period_length();
  std::mt19937 rng(4);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 x = random_in_box(rng, v.bounding_box(), 3.0);
    const Vec3 mirrored(x.x(), 2.0 * mid - x.y(), x.z());
    EXPECT_NEAR(v.signed_distance(mirrored), v.signed_distance(x), 1e-10);
    const Vec3 lateral(-x.x(), x.y(), x.z());  // the x = 0 plane is a symmetry plane too
    EXPECT_NEAR(v.signed_distance(lateral), v.signed_distance(x), 1e-10);
  }
}

TEST(Vessel, OutwardNormalIsTheUnitGradientOfTheDistance) {
  for (const Vessel& v : {curved_vessel(thesis), straight_vessel(thesis)}) {
    std::mt19937 rng(5);
    const double h = 1e-6;
    int tested = 0;
    while (tested < 500) {
      const Vec3 x = random_in_box(rng, v.bounding_box(), 2.0);
      const double phi = v.signed_distance(x);
      if (phi < -6.5 || phi > 2.0) continue;  // away from the centreline, where phi has a kink
      Vec3 grad;
      for (int a = 0; a < 3; ++a)
        grad[a] = (v.signed_distance(x + h * Vec3::Unit(a)) - v.signed_distance(x - h * Vec3::Unit(a))) / (2.0 * h);
      EXPECT_NEAR(grad.norm(), 1.0, 1e-6);  // eikonal: a true distance function
      EXPECT_LT((grad - v.outward_normal(x)).norm(), 1e-6);
      ++tested;
    }
  }
}

TEST(Vessel, WallPointsLieOnTheWall) {
  const Vessel v = curved_vessel(thesis);
  for (double s = 0.0; s < v.centreline_length(); s += 3.7)
    for (double phi = 0.0; phi < 2.0 * M_PI; phi += 0.5)
      EXPECT_NEAR(v.signed_distance(v.wall_point(s, phi)), 0.0, 1e-10);
}

TEST(Vessel, BoundingBoxIsTheExactExtentOfOnePeriod) {
  const Vessel v = curved_vessel(thesis);
  const Eigen::AlignedBox3d box = v.bounding_box();
  // Hump top: the inlet axis at z = 7 plus R1 + R2, plus the tube radius.
  EXPECT_NEAR(box.min().x(), -7.0, 1e-12);
  EXPECT_NEAR(box.max().x(), 7.0, 1e-12);
  EXPECT_NEAR(box.min().y(), 0.0, 1e-12);
  EXPECT_NEAR(box.max().y(), 200.0, 1e-12);
  EXPECT_NEAR(box.min().z(), 0.0, 1e-12);
  EXPECT_NEAR(box.max().z(), 7.0 + 28.0 + 42.0 + 7.0, 1e-12);
  // Every wall point of the period is inside, and the extremes are reached.
  double top = -INFINITY, bottom = INFINITY;
  for (double s = 0.0; s < v.centreline_length(); s += 0.1)
    for (double phi = 0.0; phi < 2.0 * M_PI; phi += 0.05) {
      const Vec3 w = v.wall_point(s, phi);
      EXPECT_TRUE(box.exteriorDistance(w) < 1e-9) << w.transpose();
      top = std::max(top, w.z()), bottom = std::min(bottom, w.z());
    }
  EXPECT_NEAR(top, box.max().z(), 1e-2);
  EXPECT_NEAR(bottom, box.min().z(), 1e-2);
}

TEST(Vessel, StraightControlIsACylinderAlongY) {
  const Vessel v = straight_vessel(thesis);
  std::mt19937 rng(6);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 x = random_in_box(rng, v.bounding_box(), 4.0);
    EXPECT_NEAR(v.signed_distance(x), std::hypot(x.x(), x.z() - 7.0) - 7.0, 1e-12);
  }
}

TEST(Vessel, BadLayoutsAreRejectedWithTheFieldName) {
  auto message = [](VesselLayout layout) {
    try {
      curved_vessel(layout);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  VesselLayout l = thesis;
  l.bend_angle = 2.0;
  EXPECT_NE(message(l).find("bend_angle"), std::string::npos);
  l = thesis;
  l.outer_bend_radius = 6.0;
  EXPECT_NE(message(l).find("outer_bend_radius"), std::string::npos);
  l = thesis;
  l.straight_length = -1.0;
  EXPECT_NE(message(l).find("straight_length"), std::string::npos);
  l = thesis;
  l.diameter = 0.0;
  EXPECT_NE(message(l).find("diameter"), std::string::npos);
}
