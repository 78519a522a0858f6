#include "dpd/walls.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace biofsi::dpd {

Vec3 WallGeometry::outward_normal(const Vec3& x) const {
  constexpr double h = 1e-6;
  Vec3 g;
  for (int a = 0; a < 3; ++a) {
    const Vec3 e = Vec3::Unit(a) * h;
    g[a] = (signed_distance(x + e) - signed_distance(x - e)) / (2.0 * h);
  }
  const double norm = g.norm();
  return norm > 0.0 ? Vec3(g / norm) : Vec3::Zero();
}

namespace {
void require_axis(int axis) {
  if (axis < 0 || axis > 2)
    throw std::invalid_argument("dpd: wall axis = " + std::to_string(axis) + " is outside the allowed range [0, 2]");
}
}  // namespace

PlanarWalls::PlanarWalls(int axis, double lower, double upper) : axis_(axis), lower_(lower), upper_(upper) {
  require_axis(axis);
  if (!(upper > lower))
    throw std::invalid_argument("dpd: PlanarWalls upper = " + std::to_string(upper) +
                                " must exceed lower = " + std::to_string(lower));
}

double PlanarWalls::signed_distance(const Vec3& x) const { return std::max(lower_ - x[axis_], x[axis_] - upper_); }

Vec3 PlanarWalls::outward_normal(const Vec3& x) const {
  const double middle = 0.5 * (lower_ + upper_);
  return Vec3::Unit(axis_) * (x[axis_] < middle ? -1.0 : 1.0);
}

StraightTube::StraightTube(int axis, const Vec3& point, double radius) : axis_(axis), point_(point), radius_(radius) {
  require_axis(axis);
  if (!(radius > 0.0))
    throw std::invalid_argument("dpd: tube radius = " + std::to_string(radius) +
                                " is outside the allowed range (0, inf)");
}

Vec3 StraightTube::radial(const Vec3& x) const {
  Vec3 d = x - point_;
  d[axis_] = 0.0;
  return d;
}

double StraightTube::signed_distance(const Vec3& x) const { return radial(x).norm() - radius_; }

Vec3 StraightTube::outward_normal(const Vec3& x) const {
  const Vec3 d = radial(x);
  const double r = d.norm();
  return r > 0.0 ? Vec3(d / r) : Vec3::Zero();
}

Particles fill_with_walls(const Particles& snapshot, const Vec3& snapshot_box, const Box& box,
                          const WallGeometry& geometry, double wall_thickness, int fluid_type, int wall_type) {
  std::array<int, 3> tiles{};
  for (int a = 0; a < 3; ++a) {
    const double ratio = box.length[a] / snapshot_box[a];
    tiles[a] = static_cast<int>(std::ceil(ratio - 1e-9));
    if (box.periodic[a] && std::abs(ratio - std::round(ratio)) > 1e-9) {
      std::ostringstream s;
      s << "dpd: periodic box length " << box.length[a] << " along axis " << a
        << " must be a multiple of the snapshot box length " << snapshot_box[a];
      throw std::invalid_argument(s.str());
    }
  }
  Particles out;
  for (int tz = 0; tz < tiles[2]; ++tz)
    for (int ty = 0; ty < tiles[1]; ++ty)
      for (int tx = 0; tx < tiles[0]; ++tx)
        for (std::size_t i = 0; i < snapshot.size(); ++i) {
          const Vec3 r = snapshot.position(i) + snapshot_box.cwiseProduct(Vec3(tx, ty, tz));
          if ((r.array() >= box.length.array()).any() || (r.array() < 0.0).any()) continue;
          const double phi = geometry.signed_distance(r);
          if (phi < 0.0)
            out.add(r, snapshot.velocity(i), fluid_type, false);
          else if (phi < wall_thickness)
            out.add(r, Vec3::Zero(), wall_type, true);
        }
  return out;
}

}  // namespace biofsi::dpd
