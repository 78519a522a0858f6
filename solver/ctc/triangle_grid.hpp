#pragma once
// Triangles bucketed by their bounding boxes into cubic cells of one side (sorted keys, as
// adhesion::LigandGrid): a query box returns every triangle whose box overlaps it (and the
// others that share a cell with it), each once.
// Shared by the closest-point queries and the ray parity of MembraneSurface and by the swept
// triangles of MembraneSweep.
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace biofsi::ctc {

class TriangleGrid {
public:
  explicit TriangleGrid(double cell_side);

  // Box k (lower and upper corner) of triangle k; replaces the previous contents.
  void build(const std::vector<Eigen::Vector3d>& lower, const std::vector<Eigen::Vector3d>& upper);
  // The triangles whose boxes share a cell with [lo, hi], sorted and without repeats, into out.
  void overlapping(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::vector<int>& out) const;
  double cell_side() const { return side_; }

private:
  using Cell = std::array<long, 3>;
  Cell cell_of(const Eigen::Vector3d& x) const;
  static std::uint64_t key(long i, long j, long k);

  double side_;
  std::vector<std::pair<std::uint64_t, int>> buckets_;  // (cell key, triangle), sorted
};

}  // namespace biofsi::ctc
