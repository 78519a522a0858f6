// Continuous collision of a moving point with a moving triangle: contacts through the face,
// an edge and a vertex at the analytic time and place, a grazing touch of the plane (an
// exact double root of the coplanarity cubic), a root at the very end of the step, no
// contact for a crossing back into the proper side, and every crossing that dense sampling
// of the motion finds in random cases.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "ctc/membrane_surface.hpp"
#include "ctc/swept_triangle.hpp"

using namespace biofsi::ctc;
using Vec3 = Eigen::Vector3d;

namespace {

// The unit right triangle in z = 0 moved along +z by rise over the step.
SweptTriangle rising_triangle(double rise) {
  const Vec3 up(0, 0, rise);
  return {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), up, Vec3(1, 0, 0) + up, Vec3(0, 1, 0) + up};
}

}  // namespace

// The point falls from z = 0.5 to z = -2 while the triangle rises by 0.3: they meet at
// 0.5 - 2.5 tau = 0.3 tau, tau = 0.5 / 2.8, wherever on the triangle the point is aimed.
TEST(SweptTriangle, FastPointMeetsTheFaceAnEdgeAndAVertexAtTheAnalyticTime) {
  const SweptTriangle t = rising_triangle(0.3);
  const std::pair<Vec3, Vec3> aims[] = {{Vec3(0.25, 0.25, 0), Vec3(0.5, 0.25, 0.25)},  // face
                                        {Vec3(0.5, 0.5, 0), Vec3(0, 0.5, 0.5)},        // edge bc
                                        {Vec3(1, 0, 0), Vec3(0, 1, 0)}};               // vertex b
  for (const auto& [xy, weights] : aims) {
    SweptContact c;
    ASSERT_TRUE(earliest_contact(xy + Vec3(0, 0, 0.5), xy + Vec3(0, 0, -2.0), t, 1, c)) << xy.transpose();
    EXPECT_NEAR(c.tau, 0.5 / 2.8, 1e-14);
    EXPECT_NEAR((c.weights - weights).norm(), 0.0, 1e-12);
  }
  // Just outside the vertex (by 1e-6, far beyond on_triangle): the point passes by.
  SweptContact c;
  EXPECT_FALSE(earliest_contact(Vec3(1 + 1e-6, 0, 0.5), Vec3(1 + 1e-6, 0, -2.0), t, 1, c));
}

TEST(SweptTriangle, NoContactWhenCrossingBackIntoItsSide) {
  SweptContact c;
  EXPECT_FALSE(earliest_contact(Vec3(0.25, 0.25, -0.5), Vec3(0.25, 0.25, 0.5), rising_triangle(0.0), 1, c));
  EXPECT_TRUE(earliest_contact(Vec3(0.25, 0.25, -0.5), Vec3(0.25, 0.25, 0.5), rising_triangle(0.0), -1, c));
  EXPECT_NEAR(c.tau, 0.5, 1e-15);
}

// The point ends exactly on the triangle: the root at tau = 1 is a contact.
TEST(SweptTriangle, RootAtTheEndOfTheStep) {
  SweptContact c;
  ASSERT_TRUE(earliest_contact(Vec3(0.2, 0.3, 0.4), Vec3(0.2, 0.3, 0.1), rising_triangle(0.1), 1, c));
  EXPECT_NEAR(c.tau, 1.0, 1e-15);  // the last tau before the crossing
  EXPECT_NEAR((c.weights - Vec3(0.5, 0.2, 0.3)).norm(), 0.0, 1e-12);
}

// a and b fixed, c = (0, 1, tau) tilting the plane, the point from (0.25, 0.75, 0.25) moving
// by (0, -1, -0.25): g(tau) = (tau - 1/2)^2, a touch of the plane at tau = 1/2 at (0.25,
// 0.25, 0.125), inside the triangle. Shifted down by d, the point crosses the plane twice
// (contact at the first root, 1/2 - sqrt(d)); shifted up by 1e-6 it passes clear of it.
TEST(SweptTriangle, GrazingTouchOfThePlane) {
  const SweptTriangle t{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 1)};
  const Vec3 p0(0.25, 0.75, 0.25), step(0, -1, -0.25);
  SweptContact c;
  ASSERT_TRUE(earliest_contact(p0, p0 + step, t, 1, c));
  EXPECT_NEAR(c.tau, 0.5, 1e-7);  // a double root: g ~ (tau - 1/2)^2 <= tol within sqrt(tol)
  const Vec3 down(0, 0, -1e-6);   // g(tau) = (tau - 1/2)^2 - 1e-6
  ASSERT_TRUE(earliest_contact(p0 + down, p0 + step + down, t, 1, c));
  EXPECT_NEAR(c.tau, 0.5 - 1e-3, 1e-9);
  EXPECT_FALSE(earliest_contact(p0 - down, p0 + step - down, t, 1, c));
}

// Random triangles and paths (each vertex moving by up to 1.5 edges, the point aimed through
// the triangle's middle, missing it by up to one edge): every crossing of the triangle from
// the + side that 5000 samples of the motion show is found, no later than the sampled one
// by more than a sample, and every contact reported is on the triangle.
TEST(SweptTriangle, FindsEveryCrossingThatDenseSamplingFinds) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto random = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  int crossings = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const SweptTriangle t{random(), random(), random(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    SweptTriangle m = t;
    m.a1 = t.a0 + 1.5 * random(), m.b1 = t.b0 + 1.5 * random(), m.c1 = t.c0 + 1.5 * random();
    const Vec3 p0 = random(), middle = (m.a0 + m.b0 + m.c0 + m.a1 + m.b1 + m.c1) / 6.0;
    const Vec3 p1 = 2.0 * middle - p0 + random();
    const int n = 5000;
    double sampled = -1;
    for (int k = 0; k < n && sampled < 0; ++k) {
      const auto state = [&](double tau, Vec3& p, Vec3& a, Vec3& b, Vec3& c) {
        p = p0 + tau * (p1 - p0), a = m.a0 + tau * (m.a1 - m.a0), b = m.b0 + tau * (m.b1 - m.b0);
        c = m.c0 + tau * (m.c1 - m.c0);
      };
      Vec3 p, a, b, c, q, a2, b2, c2;
      state(double(k) / n, p, a, b, c);
      state(double(k + 1) / n, q, a2, b2, c2);
      const double g0 = (b - a).cross(c - a).dot(p - a), g1 = (b2 - a2).cross(c2 - a2).dot(q - a2);
      if (!(g0 > 0 && g1 <= 0)) continue;
      Vec3 w;  // the crossing point of this sample interval, on the triangle there
      const double s = g0 / (g0 - g1);
      const Vec3 x = p + s * (q - p);
      closest_point_on_triangle(x, a + s * (a2 - a), b + s * (b2 - b), c + s * (c2 - c), w);
      if (w.minCoeff() > 1e-3) sampled = (k + s) / n;  // clearly inside: no tolerance question
    }
    SweptContact contact;
    const bool found = earliest_contact(p0, p1, m, 1, contact);
    if (sampled >= 0) {
      ++crossings;
      ASSERT_TRUE(found) << "trial " << trial;
      EXPECT_LE(contact.tau, sampled + 1.0 / n) << "trial " << trial;
    }
    if (found) {  // the reported contact is on the triangle and on its plane
      const double tau = contact.tau;
      const Vec3 p = p0 + tau * (p1 - p0), a = m.a0 + tau * (m.a1 - m.a0), b = m.b0 + tau * (m.b1 - m.b0),
                 c = m.c0 + tau * (m.c1 - m.c0);
      const Vec3 on = contact.weights[0] * a + contact.weights[1] * b + contact.weights[2] * c;
      EXPECT_LT((p - on).norm(), 2 * on_triangle) << "trial " << trial;
    }
  }
  EXPECT_GT(crossings, 100);  // the test saw enough crossings to mean something
}
