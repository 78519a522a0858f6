// The tabulated candidate pieces (geometry/closest_piece_grid.hpp) change no closest-point
// answer: with and without the table, every field of PiecewiseCurve::closest is the same to
// the last bit, at random points over the tube's box grown past the table's region, and at
// points near every joint and the periodic seam, where two pieces are nearly as near.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "geometry/vessel.hpp"

using namespace biofsi::geometry;

namespace {

void expect_same(const ClosestPoint& a, const ClosestPoint& b, const Vec3& x) {
  ASSERT_EQ(a.piece, b.piece) << "at " << x.transpose();
  EXPECT_EQ(a.distance, b.distance) << "at " << x.transpose();
  EXPECT_EQ(a.s, b.s) << "at " << x.transpose();
  EXPECT_TRUE(a.point == b.point && a.tangent == b.tangent) << "at " << x.transpose();
}

// Points: uniform over the box grown by 3 (the table covers it grown by 2), and within 0.5 of
// each joint.
std::vector<Vec3> probes(const Vessel& v, int count) {
  std::mt19937_64 rng(20261219);
  const Eigen::AlignedBox3d box = v.bounding_box();
  std::uniform_real_distribution<double> unit(0.0, 1.0), near(-0.5, 0.5);
  std::vector<Vec3> points;
  const Vec3 lo = box.min().array() - 3.0, span = box.max() - box.min() + Vec3::Constant(6.0);
  for (int n = 0; n < count; ++n) points.push_back(lo + span.cwiseProduct(Vec3(unit(rng), unit(rng), unit(rng))));
  for (const CurvePiece& p : v.centreline().pieces())
    for (int n = 0; n < 200; ++n) points.push_back(p.start() + Vec3(near(rng), near(rng), near(rng)));
  return points;
}

void check(Vessel plain, int count) {
  Vessel indexed = plain;
  indexed.index_closest_points();
  for (const Vec3& x : probes(plain, count)) {
    expect_same(plain.closest(x, false), indexed.closest(x, false), x);
    expect_same(plain.closest(x, true), indexed.closest(x, true), x);
    EXPECT_EQ(plain.flow_direction(x), indexed.flow_direction(x));
    EXPECT_EQ(plain.signed_distance(x), indexed.signed_distance(x));
  }
}

}  // namespace

TEST(ClosestPieceGrid, CurvedThesisVesselAnswersAsTheFullSearch) { check(curved_vessel(VesselLayout{}), 20000); }

TEST(ClosestPieceGrid, SharpSmallCurvedVesselAnswersAsTheFullSearch) {
  VesselLayout small;  // the ctc tests' small vessel, bends of 0.2 rad
  small.diameter = 8.0, small.outer_bend_radius = small.middle_bend_radius = 5.0;
  small.bend_angle = 0.2, small.straight_length = 5.0;
  check(curved_vessel(small), 20000);
}

TEST(ClosestPieceGrid, StraightVesselAnswersAsTheFullSearch) { check(straight_vessel(VesselLayout{}), 5000); }
