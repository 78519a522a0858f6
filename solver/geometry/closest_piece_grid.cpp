#include "geometry/closest_piece_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/curve.hpp"

namespace biofsi::geometry {

using Vec3 = Eigen::Vector3d;

ClosestPieceGrid::ClosestPieceGrid(const PiecewiseCurve& curve, const Eigen::AlignedBox3d& region, double cell)
    : lower_(region.min()), cell_(cell) {
  count_ = ((region.max() - region.min()) / cell).array().ceil().cast<int>().max(1);
  std::vector<Candidates> cells(static_cast<std::size_t>(count_.prod()));
  const double half_diagonal = 0.5 * std::sqrt(3.0) * cell;
  std::size_t n = 0;
  for (int z = 0; z < count_.z(); ++z)
    for (int y = 0; y < count_.y(); ++y)
      for (int x = 0; x < count_.x(); ++x) {
        const Vec3 centre = lower_ + cell * (Eigen::Array3d(x, y, z) + 0.5).matrix();
        cells[n] = tabulate(curve, centre, half_diagonal);
        if (cells[n].copies == 0) return;  // too many bits: leave the grid disabled
        ++n;
      }
  cells_ = std::move(cells);
}

// The copies a point of the cube can start its search from are floor(along) over the cube
// (along is linear, so its extremes are at the corners, widened for round-off); the search
// visits k0 - 1, k0, k0 + 1 of each.
ClosestPieceGrid::Candidates ClosestPieceGrid::tabulate(const PiecewiseCurve& curve, const Vec3& centre,
                                                        double half_diagonal) const {
  const int pieces = static_cast<int>(curve.pieces().size());
  Candidates c;
  if (curve.periodic()) {
    double low = INFINITY, high = -INFINITY;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 offset(corner & 1 ? 1.0 : -1.0, corner & 2 ? 1.0 : -1.0, corner & 4 ? 1.0 : -1.0);
      const double along = curve.copy_coordinate(centre + 0.5 * cell_ * offset);
      low = std::min(low, along), high = std::max(high, along);
    }
    c.first_copy = static_cast<int>(std::floor(low - 1e-9)) - 1;
    c.copies = static_cast<int>(std::floor(high + 1e-9)) + 1 - c.first_copy + 1;
  } else {
    c.first_copy = 0, c.copies = 1;
  }
  if (c.copies * pieces > 32) return {};
  std::vector<double> d(static_cast<std::size_t>(c.copies * pieces));
  for (int k = 0; k < c.copies; ++k)
    for (int i = 0; i < pieces; ++i)
      d[k * pieces + i] = curve.pieces()[i].closest(centre - double(c.first_copy + k) * curve.period(), false).distance;
  const double nearest = *std::min_element(d.begin(), d.end());
  const double reach = nearest + 2.0 * half_diagonal + 1e-9 * (1.0 + nearest);
  for (std::size_t b = 0; b < d.size(); ++b)
    if (d[b] <= reach) c.mask |= std::uint32_t{1} << b;
  return c;
}

const ClosestPieceGrid::Candidates* ClosestPieceGrid::at(const Vec3& x) const {
  const Eigen::Array3d u = (x - lower_).array() / cell_;
  if (!(u >= 0.0).all() || !(u < count_.cast<double>()).all()) return nullptr;  // NaN fails too
  const Eigen::Array3i i = u.floor().cast<int>().min(count_ - 1);
  return &cells_[static_cast<std::size_t>((i.z() * count_.y() + i.y()) * count_.x() + i.x())];
}

}  // namespace biofsi::geometry
