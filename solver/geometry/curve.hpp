#pragma once
// A space curve made of straight segments and circular arcs, parametrised by arclength s,
// optionally repeated periodically by a translation (the vessel centreline of thesis
// Fig. 6.1, periodic along y). Every query is exact (closed form per piece), no sampling.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

namespace biofsi::geometry {

class ClosestPieceGrid;

using Vec3 = Eigen::Vector3d;

// The point of a curve nearest to a query point x.
struct ClosestPoint {
  double s = 0.0;         // arclength of the closest point (unwrapped for periodic curves)
  Vec3 point;             // the closest point itself (the periodic image nearest to x)
  Vec3 tangent;           // unit tangent there
  double distance = 0.0;  // |x - point|
  int piece = -1;         // index of the piece it lies on
};

// One straight segment or circular arc; local arclength t in [0, length()].
class CurvePiece {
public:
  static CurvePiece straight(const Vec3& start, const Vec3& direction, double length);
  // Arc of the given radius and turning angle in (0, pi] starting at `start` with unit
  // tangent `start_tangent`, turning towards `towards_centre` (a unit vector normal to the
  // tangent that points from the start to the centre of curvature).
  static CurvePiece arc(const Vec3& start, const Vec3& start_tangent, const Vec3& towards_centre, double radius,
                        double angle);

  bool is_arc() const { return radius_ > 0.0; }
  double length() const { return length_; }
  double radius() const { return radius_; }  // 0 for a straight segment
  double curvature() const { return is_arc() ? 1.0 / radius_ : 0.0; }
  const Vec3& centre() const { return origin_; }  // centre of curvature (arcs only)
  Vec3 point(double t) const;
  Vec3 tangent(double t) const;
  Vec3 start() const { return point(0.0); }
  Vec3 end() const { return point(length_); }
  // Closest point on this piece; s is the local arclength t (with_arclength = false leaves
  // s at 0 and saves an atan2: the distance queries of the DPD walls need no s).
  ClosestPoint closest(const Vec3& x, bool with_arclength = true) const;
  // Local arclength t of a point on this piece.
  double arclength_of(const Vec3& point_on_piece) const;
  // A sphere containing the piece, for pruning closest-point searches.
  const Vec3& bounding_centre() const { return bound_centre_; }
  double bounding_radius() const { return bound_radius_; }
  // Largest value of direction . p over the piece (used for exact bounding boxes).
  double support(const Vec3& direction) const;

private:
  CurvePiece() = default;
  Vec3 origin_;   // straight: start point; arc: centre of curvature
  Vec3 e1_, e2_;  // straight: e1 = direction; arc: p(phi) = c + R (cos phi e1 + sin phi e2)
  double radius_ = 0.0;
  double length_ = 0.0;
  double sin_angle_ = 0.0, cos_angle_ = 1.0;     // arcs: of the turning angle
  Vec3 bound_centre_, end_point_, end_tangent_;  // the last two cached: closest() needs no trigonometry
  double bound_radius_ = 0.0;
  void set_bounds();
};

// Pieces joined end to end; `period` is the translation that maps the start of the curve
// to its end (zero for an open curve). With a period, the curve is the infinite periodic
// chain of copies shifted by k * period, and arclength s may be any real number.
class PiecewiseCurve {
public:
  PiecewiseCurve(std::vector<CurvePiece> pieces, const Vec3& period = Vec3::Zero());

  double length() const { return offsets_.back(); }  // of one period
  const Vec3& period() const { return period_; }
  bool periodic() const { return period_.squaredNorm() > 0.0; }
  const std::vector<CurvePiece>& pieces() const { return pieces_; }
  // Arclength at which piece i starts (i = pieces().size() gives length()).
  double piece_start(int i) const { return offsets_[i]; }

  Vec3 point(double s) const;
  Vec3 tangent(double s) const;
  double curvature(double s) const;
  // with_arclength = false leaves s at 0 (one atan2 less: distance and tangent queries).
  ClosestPoint closest(const Vec3& x, bool with_arclength = true) const;
  // Tabulates which pieces can be nearest over `region` in cubes of `cell`
  // (closest_piece_grid.hpp): closest() then visits only those, with the same answer to the
  // last bit. Copies of the curve share the table.
  void index_closest_pieces(const Eigen::AlignedBox3d& region, double cell);
  // Where x lies along the period, in periods from the curve's start (periodic curves):
  // closest() starts from copy floor(copy_coordinate(x)).
  double copy_coordinate(const Vec3& x) const;

  // Largest change |t(s_j^+) - t(s_j^-)| and |p(s_j^+) - p(s_j^-)| over the joints
  // (including the periodic seam): zero for a C1 curve.
  double max_tangent_jump() const;
  double max_position_jump() const;

private:
  struct Local {
    int piece;
    double t;
    Vec3 shift;
  };
  Local locate(double s) const;
  // Without s (best.s = 0), pruned by the pieces' bounding spheres against `bound`, over
  // the pieces whose bit is set in `pieces`.
  ClosestPoint closest_in_one_copy(const Vec3& x, double bound, std::uint32_t pieces = ~std::uint32_t{0}) const;

  std::vector<CurvePiece> pieces_;
  std::vector<double> offsets_;
  Vec3 period_;
  std::shared_ptr<const ClosestPieceGrid> grid_;
};

}  // namespace biofsi::geometry
