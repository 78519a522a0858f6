#pragma once
// The microvessels of thesis chapter 6: a circular tube of diameter D around a periodic
// centreline. Fig. 6.1 (the curved vessel) is missing from the thesis (INTERPRETATIONS.md:
// Vessel: centreline of Fig. 6.1); the text gives D = 14, three bends of centreline radii
// R1 = 28, R2 = 42, R1 = 28, bilaterally symmetric, periodic along y, body force along the
// centreline ("azimuthal" in the bends).
//
// Our choice of the curved centreline (all lengths in DPD units = micrometres, Table 6.1):
//   * it lies in the y-z plane (x = 0); y is the periodic flow direction, z is "vertical"
//     (the CTC's "vertical position" that chapter 6 plots against time is then the height
//     reached in the bends);
//   * pieces: straight L_s along +y | arc R1 turning up by theta | arc R2 turning down by
//     2 theta | arc R1 turning up by theta | straight L_s along +y. The heading goes
//     0 -> theta -> -theta -> 0, so the centreline is C1 at every joint and starts and ends
//     along +y (the periodic seam is C1 too); the piece sequence read backwards is the
//     mirror image, so the vessel is symmetric about the plane y = y0 + P/2;
//   * theta = pi/2 (default): the bends are quarter, half and quarter circles, a hump of
//     height R1 + R2 = 70 above the inlet axis, the largest turning for which the centreline
//     never runs backwards in y (needed for the periodic box, see PiecewiseCurve::closest);
//   * L_s = 30 (default): the combined straight between the last bend and the periodic copy
//     of the first one is 2 L_s = 60 > 6 cell diameters (Table 6.1, d_c = 9) and > 4 D, so a
//     CTC released in it starts well away from the bends' disturbance of the flow;
//   * the origin O is on the lower wall of the inlet at its start, so the inlet axis is at
//     (0, y, D/2) and the release height H0 = 7 of Table 6.1 is the axis; one period is
//     0 <= y < P = 2 L_s + 2 (R1 + R2) sin theta = 200.
//   Centreline length of one period: L_c = 2 L_s + 2 theta (R1 + R2) = 60 + 70 pi = 279.91.
// The straight control vessel (thesis 6.2: "the CTC needs to travel the same distance") is
// the same tube around a straight centreline of length L_c along y, periodic with P = L_c.
//
// signed_distance = |x - c(x)| - D/2 with c(x) the closest centreline point (over the
// periodic copies). This is the exact distance to the tube wall outside the tube, and inside
// too because D/2 < R1, R2 (the inner wall of a bend does not fold) and distinct parts of the
// centreline are further apart than D.
//
// Cost of a query: closed-form closest points on the 5 pieces of 3 periodic copies, or on
// the one or two that can be nearest after index_closest_points().
//
// Vessel has the signatures of dpd::WallGeometry (solver/dpd/walls.hpp: signed_distance,
// outward_normal, phi < 0 in the fluid); geometry must not depend on dpd, so the adapter
// (a WallGeometry holding a Vessel and forwarding both calls) belongs in solver/dpd.
#include <Eigen/Geometry>
#include <cmath>

#include "geometry/curve.hpp"

namespace biofsi::geometry {

class Vessel {
public:
  // `plane_normal`: unit normal of the plane containing the centreline (the wall angle of
  // wall_point is measured from plane_normal x tangent).
  Vessel(PiecewiseCurve centreline, double diameter, const Vec3& plane_normal);

  double signed_distance(const Vec3& x) const;  // < 0 inside (fluid), > 0 in the wall
  Vec3 outward_normal(const Vec3& x) const;     // unit grad of signed_distance
  // Unit direction of the driving body force at x: the centreline tangent at the closest
  // centreline point (along y in the straights, azimuthal about the bend axis in the bends).
  Vec3 flow_direction(const Vec3& x) const;
  ClosestPoint closest(const Vec3& x, bool with_arclength = true) const {
    return centreline_.closest(x, with_arclength);
  }
  // Tabulates the centreline pieces that can be nearest (PiecewiseCurve::index_closest_pieces)
  // over the tube's bounding box grown by `margin`, in cubes of `cell`: the same answers, for
  // the per-particle queries of a DPD step.
  void index_closest_points(double margin = 2.0, double cell = 1.0);

  // Point on the wall at centreline arclength s and angle phi around the centreline.
  Vec3 wall_point(double s, double phi) const;
  // Unit normal of the centreline plane and the in-plane normal at s (plane_normal x t).
  const Vec3& plane_normal() const { return plane_normal_; }
  Vec3 in_plane_normal(double s) const;

  const PiecewiseCurve& centreline() const { return centreline_; }
  double diameter() const { return 2.0 * radius_; }
  double radius() const { return radius_; }
  double centreline_length() const { return centreline_.length(); }
  double period_length() const { return centreline_.period().norm(); }  // along y
  // The tube over one period: exact extent across the flow, [y0, y0 + P] along y.
  Eigen::AlignedBox3d bounding_box() const;

private:
  PiecewiseCurve centreline_;
  double radius_;
  Vec3 plane_normal_;
};

struct VesselLayout {
  double diameter = 14.0;                  // D, Table 6.1
  double outer_bend_radius = 28.0;         // R1, Table 6.1 (first and third bend)
  double middle_bend_radius = 42.0;        // R2, Table 6.1 (second bend)
  double bend_angle = M_PI / 2.0;          // theta, our choice (see above), in (0, pi/2]
  double straight_length = 30.0;           // L_s, our choice (see above), >= 0
  Vec3 inlet_start = Vec3(0.0, 0.0, 7.0);  // centreline start; default puts O on the lower wall

  void validate() const;  // throws std::invalid_argument naming the bad field
  double centreline_length() const;
  double curved_period() const;
};

// The curved vessel of Fig. 6.1 as chosen above.
Vessel curved_vessel(const VesselLayout& layout = {});
// The straight control vessel: same diameter and centreline length, periodic along y.
Vessel straight_vessel(const VesselLayout& layout = {});

}  // namespace biofsi::geometry
