#include "geometry/vessel.hpp"

#include "core/checks.hpp"

#include <algorithm>
#include <stdexcept>

namespace biofsi::geometry {

namespace {

void require(bool ok, std::string_view field, double value, std::string_view range) {
  require_in_range(ok, "geometry", field, value, range);
}

// Unit normal to t in the y-z plane, on the left (+90 degrees) of the heading.
Vec3 left_of(const Vec3& t) { return Vec3(0.0, -t.z(), t.y()); }

}  // namespace

Vessel::Vessel(PiecewiseCurve centreline, double diameter, const Vec3& plane_normal)
    : centreline_(std::move(centreline)), radius_(0.5 * diameter), plane_normal_(plane_normal.normalized()) {
  require(diameter > 0.0 && std::isfinite(diameter), "vessel diameter", diameter, "(0, inf)");
  for (const CurvePiece& p : centreline_.pieces())
    require(!p.is_arc() || p.radius() > radius_, "bend radius", p.radius(),
            "(D/2, inf): the inner wall of a bend would fold");
  const Vec3& period = centreline_.period();
  if (centreline_.periodic() && !(period.y() > 0.0 && period.y() == period.norm()))
    throw std::invalid_argument("geometry: a periodic vessel must repeat along +y");
}

double Vessel::signed_distance(const Vec3& x) const { return closest(x, false).distance - radius_; }

Vec3 Vessel::outward_normal(const Vec3& x) const {
  const ClosestPoint c = closest(x, false);
  // On the centreline itself every direction is a gradient; any unit vector will do.
  if (c.distance == 0.0) return in_plane_normal(closest(x).s);
  return (x - c.point) / c.distance;
}

Vec3 Vessel::flow_direction(const Vec3& x) const { return closest(x, false).tangent; }

void Vessel::index_closest_points(double margin, double cell) {
  const Eigen::AlignedBox3d box = bounding_box();
  centreline_.index_closest_pieces(Eigen::AlignedBox3d(box.min().array() - margin, box.max().array() + margin), cell);
}

Vec3 Vessel::in_plane_normal(double s) const { return plane_normal_.cross(centreline_.tangent(s)).normalized(); }

Vec3 Vessel::wall_point(double s, double phi) const {
  return centreline_.point(s) + radius_ * (std::cos(phi) * in_plane_normal(s) + std::sin(phi) * plane_normal_);
}

Eigen::AlignedBox3d Vessel::bounding_box() const {
  // The tube is the centreline dilated by a ball of radius D/2, so its extent along any
  // direction d is max over the centreline of d.p, plus D/2.
  Vec3 lo, hi;
  for (int a = 0; a < 3; ++a) {
    double up = -INFINITY, down = -INFINITY;
    for (const CurvePiece& p : centreline_.pieces()) {
      up = std::max(up, p.support(Vec3::Unit(a)));
      down = std::max(down, p.support(-Vec3::Unit(a)));
    }
    hi[a] = up + radius_;
    lo[a] = -down - radius_;
  }
  // Along the period the tube continues into its copies: one period is the box's extent.
  if (centreline_.periodic()) {
    lo.y() = centreline_.point(0.0).y();
    hi.y() = lo.y() + period_length();
  }
  return {lo, hi};
}

void VesselLayout::validate() const {
  require(diameter > 0.0 && std::isfinite(diameter), "VesselLayout.diameter", diameter, "(0, inf)");
  require(outer_bend_radius > 0.5 * diameter, "VesselLayout.outer_bend_radius (R1)", outer_bend_radius, "(D/2, inf)");
  require(middle_bend_radius > 0.5 * diameter, "VesselLayout.middle_bend_radius (R2)", middle_bend_radius,
          "(D/2, inf)");
  require(bend_angle > 0.0 && bend_angle <= M_PI / 2.0, "VesselLayout.bend_angle", bend_angle, "(0, pi/2]");
  require(straight_length >= 0.0 && std::isfinite(straight_length), "VesselLayout.straight_length", straight_length,
          "[0, inf)");
}

double VesselLayout::centreline_length() const {
  return 2.0 * straight_length + 2.0 * bend_angle * (outer_bend_radius + middle_bend_radius);
}

double VesselLayout::curved_period() const {
  return 2.0 * straight_length + 2.0 * (outer_bend_radius + middle_bend_radius) * std::sin(bend_angle);
}

Vessel curved_vessel(const VesselLayout& layout) {
  layout.validate();
  const double theta = layout.bend_angle;
  const Vec3 ey = Vec3::UnitY();
  const Vec3 up(0.0, std::cos(theta), std::sin(theta));     // heading +theta
  const Vec3 down(0.0, std::cos(theta), -std::sin(theta));  // heading -theta
  std::vector<CurvePiece> pieces;
  pieces.push_back(CurvePiece::straight(layout.inlet_start, ey, layout.straight_length));
  pieces.push_back(CurvePiece::arc(pieces.back().end(), ey, left_of(ey), layout.outer_bend_radius, theta));
  pieces.push_back(CurvePiece::arc(pieces.back().end(), up, -left_of(up), layout.middle_bend_radius, 2.0 * theta));
  pieces.push_back(CurvePiece::arc(pieces.back().end(), down, left_of(down), layout.outer_bend_radius, theta));
  pieces.push_back(CurvePiece::straight(pieces.back().end(), ey, layout.straight_length));
  return Vessel(PiecewiseCurve(std::move(pieces), layout.curved_period() * ey), layout.diameter, Vec3::UnitX());
}

Vessel straight_vessel(const VesselLayout& layout) {
  layout.validate();
  const double length = layout.centreline_length();
  std::vector<CurvePiece> pieces{CurvePiece::straight(layout.inlet_start, Vec3::UnitY(), length)};
  return Vessel(PiecewiseCurve(std::move(pieces), length * Vec3::UnitY()), layout.diameter, Vec3::UnitX());
}

}  // namespace biofsi::geometry
