#pragma once
// Continuous collision of a moving point with a moving triangle (Provot 1997; Bridson,
// Fedkiw & Anderson 2002): over one interval, normalised to tau in [0, 1], the point p and the
// vertices a, b, c move linearly from their start to their end positions. The point lies in
// the triangle's plane where the coplanarity cubic
//   g(tau) = side * [(b - a) x (c - a)] . (p - a)
// vanishes; it crosses the triangle where g changes sign from + to - and the point is then
// on the triangle (barycentric test). `side` (+1 or -1) names the half-space, relative to the
// normal (b - a) x (c - a), the point must stay in; crossings back into it are no contact.
//
// Every crossing is found: the cubic is split at its critical points into monotone pieces,
// a piece whose value goes from > 0 to <= 0 holds exactly one root (bisection to round-off),
// and a piece that only touches the plane from the proper side (a grazing contact, a
// tangency that rounding could turn into two close roots) is a contact at its extremum when
// it comes within `plane_tolerance` of the plane. Roots at tau = 0 (a point starting on the
// plane, moving to the wrong side) and tau = 1 (ending on it) are contacts.
#include <Eigen/Core>

namespace biofsi::ctc {

struct SweptTriangle {
  Eigen::Vector3d a0, b0, c0;  // vertices at tau = 0
  Eigen::Vector3d a1, b1, c1;  // at tau = 1
};

struct SweptContact {
  double tau = 0;                                     // normalised time of the contact
  Eigen::Vector3d weights = Eigen::Vector3d::Zero();  // barycentric, of a, b, c
};

// Plane and on-triangle tolerances (lengths, r_c units): a point within plane_tolerance of
// the plane at a grazing extremum, and within on_triangle of the triangle (edges and vertices
// included) at a root, is a contact. Positions are O(100) r_c, so round-off is ~1e-14.
constexpr double plane_tolerance = 1e-10;
constexpr double on_triangle = 1e-9;

// The earliest contact of the point (p0 -> p1) with the triangle over tau in [0, 1]; false
// when the point does not reach the triangle from the `side` half-space.
bool earliest_contact(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const SweptTriangle& t, int side,
                      SweptContact& out);

}  // namespace biofsi::ctc
