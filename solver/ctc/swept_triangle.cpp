#include "ctc/swept_triangle.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "ctc/membrane_surface.hpp"

namespace biofsi::ctc {

namespace {

using Vec3 = Eigen::Vector3d;

struct Cubic {
  double c0, c1, c2, c3;
  double operator()(double t) const { return ((c3 * t + c2) * t + c1) * t + c0; }
  double slope(double t) const { return (3.0 * c3 * t + 2.0 * c2) * t + c1; }
};

// g(tau) with every vector taken from vertex a (small numbers, small round-off): the cross
// product of two linear edges is quadratic, its dot with a linear offset cubic. Also the
// largest |(b - a) x (c - a)| at the ends, which turns g into a distance from the plane.
Cubic coplanarity(const Vec3& p0, const Vec3& p1, const SweptTriangle& t, int side, double& area2) {
  const Vec3 e1 = t.b0 - t.a0, e2 = t.c0 - t.a0, q = p0 - t.a0;
  const Vec3 d1 = (t.b1 - t.a1) - e1, d2 = (t.c1 - t.a1) - e2, dq = (p1 - t.a1) - q;
  const Vec3 A0 = e1.cross(e2), A1 = e1.cross(d2) + d1.cross(e2), A2 = d1.cross(d2);
  area2 = std::max(A0.norm(), (A0 + A1 + A2).norm());
  const double s = side;
  return {s * A0.dot(q), s * (A0.dot(dq) + A1.dot(q)), s * (A1.dot(dq) + A2.dot(q)), s * A2.dot(dq)};
}

// The ends and the critical points of g inside (0, 1), in increasing order; returns the count.
int breakpoints(const Cubic& g, double out[4]) {
  int n = 0;
  out[n++] = 0.0;
  const double a = 3.0 * g.c3, b = 2.0 * g.c2, c = g.c1;  // g' = a t^2 + b t + c
  double r[2];
  int m = 0;
  if (a == 0.0) {
    if (b != 0.0) r[m++] = -c / b;
  } else {
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));  // no cancellation
      r[m++] = q / a;
      if (q != 0.0) r[m++] = c / q;
    }
  }
  if (m == 2 && r[1] < r[0]) std::swap(r[0], r[1]);
  for (int k = 0; k < m; ++k)
    if (r[k] > out[n - 1] && r[k] < 1.0) out[n++] = r[k];
  out[n++] = 1.0;
  return n;
}

// The root of g in [lo, hi], where g(lo) > 0 >= g(hi) and g is monotone: the last tau
// before the crossing, to round-off.
double bisect(const Cubic& g, double lo, double hi) {
  for (int k = 0; k < 200 && hi - lo > 0.0; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (g(mid) > 0.0 ? lo : hi) = mid;
  }
  return lo;
}

// Whether the point is on the triangle at tau (within on_triangle), and where.
bool on_triangle_at(double tau, const Vec3& p0, const Vec3& p1, const SweptTriangle& t, SweptContact& out) {
  const auto at = [tau](const Vec3& x0, const Vec3& x1) -> Vec3 { return x0 + tau * (x1 - x0); };
  Vec3 w;
  const Vec3 p = at(p0, p1);
  const Vec3 q = closest_point_on_triangle(p, at(t.a0, t.a1), at(t.b0, t.b1), at(t.c0, t.c1), w);
  if ((p - q).squaredNorm() > on_triangle * on_triangle) return false;
  out.tau = tau, out.weights = w;
  return true;
}

}  // namespace

bool earliest_contact(const Vec3& p0, const Vec3& p1, const SweptTriangle& t, int side, SweptContact& out) {
  double area2 = 0.0;
  const Cubic g = coplanarity(p0, p1, t, side, area2);
  const double tol = plane_tolerance * area2;
  // On the plane at the start and moving to the wrong side (a point left on it).
  if (std::abs(g(0.0)) <= tol && g.slope(0.0) < 0.0 && on_triangle_at(0.0, p0, p1, t, out)) return true;
  double tau[4];
  const int n = breakpoints(g, tau);
  double g_lo = g(tau[0]);
  for (int k = 0; k + 1 < n; ++k) {
    const double g_hi = g(tau[k + 1]);
    if (g_lo > 0.0 && g_hi <= 0.0) {
      if (on_triangle_at(bisect(g, tau[k], tau[k + 1]), p0, p1, t, out)) return true;
    } else if (k + 2 < n && g_hi > 0.0 && g_hi <= tol) {  // grazing at an interior extremum
      if (on_triangle_at(tau[k + 1], p0, p1, t, out)) return true;
    }
    g_lo = g_hi;
  }
  return false;
}

}  // namespace biofsi::ctc
