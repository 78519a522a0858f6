#include "geometry/curve.hpp"

#include "geometry/closest_piece_grid.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/format.hpp"

namespace biofsi::geometry {

namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("geometry: " + message);
}

}  // namespace

CurvePiece CurvePiece::straight(const Vec3& start, const Vec3& direction, double length) {
  require(length >= 0.0 && std::isfinite(length),
          "straight segment length = " + core::significant(length, 6) + " is outside [0, inf)");
  require(direction.norm() > 0.0, "straight segment direction must be non-zero");
  CurvePiece p;
  p.origin_ = start;
  p.e1_ = direction.normalized();
  p.e2_ = Vec3::Zero();
  p.length_ = length;
  p.set_bounds();
  return p;
}

CurvePiece CurvePiece::arc(const Vec3& start, const Vec3& start_tangent, const Vec3& towards_centre, double radius,
                           double angle) {
  require(radius > 0.0 && std::isfinite(radius),
          "arc radius = " + core::significant(radius, 6) + " is outside (0, inf)");
  require(angle > 0.0 && angle <= M_PI, "arc angle = " + core::significant(angle, 6) + " is outside (0, pi]");
  const Vec3 t = start_tangent.normalized();
  const Vec3 n = towards_centre.normalized();
  require(std::abs(t.dot(n)) < 1e-12, "arc: towards_centre must be normal to the tangent");
  CurvePiece p;
  p.origin_ = start + radius * n;
  p.e1_ = -n;  // from the centre to the start point
  p.e2_ = t;
  p.radius_ = radius;
  p.length_ = radius * angle;
  p.sin_angle_ = std::sin(angle), p.cos_angle_ = std::cos(angle);
  p.set_bounds();
  return p;
}

// Centred on the middle of the piece; for an arc of angle <= pi every point is within the
// chord from the middle to an end.
void CurvePiece::set_bounds() {
  end_point_ = point(length_);
  end_tangent_ = tangent(length_);
  bound_centre_ = point(0.5 * length_);
  bound_radius_ = std::max((point(0.0) - bound_centre_).norm(), (point(length_) - bound_centre_).norm());
}

Vec3 CurvePiece::point(double t) const {
  if (!is_arc()) return origin_ + t * e1_;
  const double phi = t / radius_;
  return origin_ + radius_ * (std::cos(phi) * e1_ + std::sin(phi) * e2_);
}

Vec3 CurvePiece::tangent(double t) const {
  if (!is_arc()) return e1_;
  const double phi = t / radius_;
  return -std::sin(phi) * e1_ + std::cos(phi) * e2_;
}

ClosestPoint CurvePiece::closest(const Vec3& x, bool with_arclength) const {
  ClosestPoint c;
  if (!is_arc()) {
    const double t = std::clamp((x - origin_).dot(e1_), 0.0, length_);
    c.s = t;
    c.point = origin_ + t * e1_;
    c.tangent = e1_;
  } else {
    // |x - p(phi)|^2 = |q_normal|^2 + |q_plane|^2 + R^2 - 2 R |q_plane| cos(phi - phi_q):
    // the nearest phi is phi_q if it lies on the arc, otherwise the nearer end. phi_q lies
    // in [0, angle] (angle <= pi) when sin(phi_q) >= 0 and sin(angle - phi_q) >= 0, which
    // needs no trigonometry; on the arc's axis (a = b = 0) every point is nearest: take t = 0.
    const Vec3 q = x - origin_;
    const double a = q.dot(e1_), b = q.dot(e2_), r = std::hypot(a, b);
    if (r > 0.0 && b >= 0.0 && a * sin_angle_ - b * cos_angle_ >= 0.0) {
      const Vec3 radial = (a * e1_ + b * e2_) / r;
      c.point = origin_ + radius_ * radial;
      c.tangent = (-b * e1_ + a * e2_) / r;
      if (with_arclength) c.s = radius_ * std::atan2(b, a);
    } else {
      const Vec3 p0 = origin_ + radius_ * e1_;
      const bool first = (x - p0).squaredNorm() <= (x - end_point_).squaredNorm();
      c.point = first ? p0 : end_point_;
      c.tangent = first ? e2_ : end_tangent_;
      c.s = first ? 0.0 : length_;
    }
  }
  c.distance = (x - c.point).norm();
  return c;
}

double CurvePiece::arclength_of(const Vec3& p) const {
  if (!is_arc()) return std::clamp((p - origin_).dot(e1_), 0.0, length_);
  const Vec3 q = p - origin_;
  return std::clamp(radius_ * std::atan2(q.dot(e2_), q.dot(e1_)), 0.0, length_);
}

double CurvePiece::support(const Vec3& d) const {
  double best = std::max(d.dot(point(0.0)), d.dot(point(length_)));
  if (is_arc()) {
    const double phi = std::atan2(d.dot(e2_), d.dot(e1_));
    if (phi >= 0.0 && phi <= length_ / radius_) best = std::max(best, d.dot(point(phi * radius_)));
  }
  return best;
}

PiecewiseCurve::PiecewiseCurve(std::vector<CurvePiece> pieces, const Vec3& period)
    : pieces_(std::move(pieces)), period_(period) {
  require(!pieces_.empty(), "a piecewise curve needs at least one piece");
  offsets_.push_back(0.0);
  for (const CurvePiece& p : pieces_) offsets_.push_back(offsets_.back() + p.length());
  require(length() > 0.0, "a piecewise curve must have positive length");
}

PiecewiseCurve::Local PiecewiseCurve::locate(double s) const {
  Vec3 shift = Vec3::Zero();
  if (periodic()) {
    const double copies = std::floor(s / length());
    s -= copies * length();
    shift = copies * period_;
  } else {
    s = std::clamp(s, 0.0, length());
  }
  const auto it = std::upper_bound(offsets_.begin(), offsets_.end(), s);
  const int piece = std::clamp(static_cast<int>(it - offsets_.begin()) - 1, 0, static_cast<int>(pieces_.size()) - 1);
  return {piece, s - offsets_[piece], shift};
}

Vec3 PiecewiseCurve::point(double s) const {
  const Local l = locate(s);
  return pieces_[l.piece].point(l.t) + l.shift;
}

Vec3 PiecewiseCurve::tangent(double s) const {
  const Local l = locate(s);
  return pieces_[l.piece].tangent(l.t);
}

double PiecewiseCurve::curvature(double s) const { return pieces_[locate(s).piece].curvature(); }

ClosestPoint PiecewiseCurve::closest_in_one_copy(const Vec3& x, double bound, std::uint32_t pieces) const {
  ClosestPoint best;
  best.distance = bound;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    if (!(pieces >> i & 1u)) continue;  // never the nearest here (closest_piece_grid.hpp)
    const CurvePiece& p = pieces_[i];
    const double reach = best.distance + p.bounding_radius();
    if ((x - p.bounding_centre()).squaredNorm() > reach * reach) continue;  // cannot be nearer
    const ClosestPoint c = p.closest(x, false);
    if (c.distance < best.distance) {
      best = c;
      best.piece = static_cast<int>(i);
    }
  }
  return best;
}

ClosestPoint PiecewiseCurve::closest(const Vec3& x, bool with_arclength) const {
  ClosestPoint best;
  double shift = 0.0;  // copy index of best
  if (!periodic()) {
    const ClosestPieceGrid::Candidates* table = grid_ ? grid_->at(x) : nullptr;
    best = closest_in_one_copy(x, INFINITY, table ? table->mask : ~std::uint32_t{0});
  } else {
    // Copies k-1, k, k+1 around the copy whose slab along the period contains x suffice when
    // each copy stays inside its slab (true for the vessels here: y never decreases along the
    // centreline); a point of copy k+2 shifted back by one period is always nearer to x.
    // Copy k first: its result prunes most pieces of the other two.
    const double k0 = std::floor(copy_coordinate(x));
    const ClosestPieceGrid::Candidates* table = grid_ ? grid_->at(x) : nullptr;
    // The table's bits of copy k (all pieces where the table does not cover k0 - 1 .. k0 + 1).
    const int n = static_cast<int>(pieces_.size());
    const bool covered = table && k0 - 1.0 >= table->first_copy && k0 + 1.0 < table->first_copy + table->copies;
    const auto pieces_of = [&](double k) {
      if (!covered) return ~std::uint32_t{0};
      return (table->mask >> ((static_cast<int>(k) - table->first_copy) * n)) & ((std::uint32_t{1} << n) - 1u);
    };
    best.distance = INFINITY;
    for (double k : {k0, k0 - 1.0, k0 + 1.0}) {
      const ClosestPoint c = closest_in_one_copy(x - k * period_, best.distance, pieces_of(k));
      if (c.piece >= 0 && c.distance < best.distance) best = c, best.point += k * period_, shift = k;
    }
  }
  if (!with_arclength) return best;
  const CurvePiece& p = pieces_[best.piece];
  best.s = p.arclength_of(best.point - shift * period_) + offsets_[best.piece] + shift * length();
  return best;
}

double PiecewiseCurve::copy_coordinate(const Vec3& x) const {
  return (x - pieces_.front().start()).dot(period_) / period_.squaredNorm();
}

void PiecewiseCurve::index_closest_pieces(const Eigen::AlignedBox3d& region, double cell) {
  grid_.reset();  // the table is built with the full search
  auto grid = std::make_shared<const ClosestPieceGrid>(*this, region, cell);
  if (grid->enabled()) grid_ = std::move(grid);
}

double PiecewiseCurve::max_tangent_jump() const {
  double jump = 0.0;
  for (std::size_t i = 1; i < pieces_.size(); ++i)
    jump = std::max(jump, (pieces_[i].tangent(0.0) - pieces_[i - 1].tangent(pieces_[i - 1].length())).norm());
  if (periodic())
    jump = std::max(jump, (pieces_.front().tangent(0.0) - pieces_.back().tangent(pieces_.back().length())).norm());
  return jump;
}

double PiecewiseCurve::max_position_jump() const {
  double jump = 0.0;
  for (std::size_t i = 1; i < pieces_.size(); ++i)
    jump = std::max(jump, (pieces_[i].start() - pieces_[i - 1].end()).norm());
  if (periodic()) jump = std::max(jump, (pieces_.front().start() + period_ - pieces_.back().end()).norm());
  return jump;
}

}  // namespace biofsi::geometry
