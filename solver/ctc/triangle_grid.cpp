#include "ctc/triangle_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace biofsi::ctc {

TriangleGrid::TriangleGrid(double cell_side) : side_(cell_side) {
  if (!(cell_side > 0)) throw std::invalid_argument("TriangleGrid: cell side must be > 0");
}

TriangleGrid::Cell TriangleGrid::cell_of(const Eigen::Vector3d& x) const {
  return {static_cast<long>(std::floor(x.x() / side_)), static_cast<long>(std::floor(x.y() / side_)),
          static_cast<long>(std::floor(x.z() / side_))};
}

// 21 bits per axis, offset so that negative cells map to distinct keys.
std::uint64_t TriangleGrid::key(long i, long j, long k) {
  const auto b = [](long c) { return static_cast<std::uint64_t>(c + (1L << 20)) & 0x1FFFFF; };
  return (b(i) << 42) | (b(j) << 21) | b(k);
}

void TriangleGrid::build(const std::vector<Eigen::Vector3d>& lower, const std::vector<Eigen::Vector3d>& upper) {
  buckets_.clear();
  for (int t = 0; t < static_cast<int>(lower.size()); ++t) {
    const Cell lo = cell_of(lower[t]), hi = cell_of(upper[t]);
    for (long i = lo[0]; i <= hi[0]; ++i)
      for (long j = lo[1]; j <= hi[1]; ++j)
        for (long k = lo[2]; k <= hi[2]; ++k) buckets_.emplace_back(key(i, j, k), t);
  }
  std::sort(buckets_.begin(), buckets_.end());
}

void TriangleGrid::overlapping(const Eigen::Vector3d& lo_x, const Eigen::Vector3d& hi_x, std::vector<int>& out) const {
  out.clear();
  const Cell lo = cell_of(lo_x), hi = cell_of(hi_x);
  for (long i = lo[0]; i <= hi[0]; ++i)
    for (long j = lo[1]; j <= hi[1]; ++j)
      for (long k = lo[2]; k <= hi[2]; ++k) {
        const std::uint64_t cell = key(i, j, k);
        auto it = std::lower_bound(buckets_.begin(), buckets_.end(), std::make_pair(cell, -1));
        for (; it != buckets_.end() && it->first == cell; ++it) out.push_back(it->second);
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace biofsi::ctc
