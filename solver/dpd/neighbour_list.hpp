#pragma once
// Cell lists (cells >= the list radius) and a Verlet neighbour list built from them.
// The list is "full": each mobile particle holds all its neighbours (both halves of every
// pair), so each particle's force is summed by one thread in a fixed order and trajectories
// are bitwise independent of the thread count (no atomics, no per-thread force buffers).
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "dpd/box.hpp"
#include "dpd/particles.hpp"

namespace biofsi::dpd {

class CellList {
public:
  // Cells of at least radius / reach, so everything within `radius` of a particle lies in
  // the (2 reach + 1)^3 cells around its own. reach = 2 scans ~40% fewer candidates, but in
  // ranges of ~4 particles, and built the n = 3 list ~30% slower than reach = 1 here.
  // Throws when a periodic axis is shorter than 2 * radius (an image would be counted twice).
  CellList(const Box& box, double radius, int reach = 1);

  // Counting sort of the particles into cells (stable: ascending index inside a cell).
  void build(const Particles& p);

  int cell_count() const { return static_cast<int>(start_.size()) - 1; }
  int cell_of(double x, double y, double z) const;
  // Index range of a cell in sorted() and in the cell-ordered position copies.
  std::uint32_t begin(int cell) const { return start_[cell]; }
  std::uint32_t end(int cell) const { return start_[cell + 1]; }
  // Calls f(begin, end) for the particle ranges (indices into sorted()) of the distinct cells
  // within `reach` cells of the cell holding (x, y, z): one contiguous range per row of
  // cells along x (two where a periodic row wraps), 9 ranges of 3 cells in the bulk.
  template <class F>
  void for_each_range(double x, double y, double z, F f) const;
  // All particle indices ordered by cell: the permutation that sorts particles spatially.
  const std::vector<std::uint32_t>& sorted() const { return sorted_; }
  // Positions in cell order (sorted_x()[k] = x[sorted()[k]]): the list build reads them
  // contiguously.
  const std::vector<double>& sorted_x() const { return xs_; }
  const std::vector<double>& sorted_y() const { return ys_; }
  const std::vector<double>& sorted_z() const { return zs_; }

private:
  // The rows along axis a within reach of cell c: all of them once when they would repeat.
  void rows(int a, int c, std::array<int, 8>& out, int& count) const;
  int reach_;
  std::array<int, 3> n_{};
  std::array<bool, 3> periodic_{};
  Vec3 inverse_width_;
  std::vector<int> cell_;  // per particle
  std::vector<std::uint32_t> start_, sorted_, fill_;
  std::vector<double> xs_, ys_, zs_;
};

template <class F>
void CellList::for_each_range(double x, double y, double z, F f) const {
  const std::array<double, 3> r{x, y, z};
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) c[a] = std::clamp(static_cast<int>(r[a] * inverse_width_[a]), 0, n_[a] - 1);
  std::array<int, 8> ys{}, zs{};
  int ny = 0, nz = 0;
  rows(1, c[1], ys, ny);
  rows(2, c[2], zs, nz);
  const int nx = n_[0], lo = c[0] - reach_, hi = c[0] + reach_;
  for (int kz = 0; kz < nz; ++kz)
    for (int ky = 0; ky < ny; ++ky) {
      const int row = (zs[kz] * n_[1] + ys[ky]) * nx;
      auto run = [&](int first, int last) { f(start_[row + first], start_[row + last + 1]); };
      if (periodic_[0] && nx <= 2 * reach_ + 1) {
        run(0, nx - 1);
      } else if (!periodic_[0]) {
        run(std::max(lo, 0), std::min(hi, nx - 1));
      } else if (lo < 0) {
        run(lo + nx, nx - 1), run(0, hi);
      } else if (hi >= nx) {
        run(lo, nx - 1), run(0, hi - nx);
      } else {
        run(lo, hi);
      }
    }
}

class NeighbourList {
public:
  // Lists are padded to a multiple of kPadding entries with the particle's own index, so
  // the pair kernel works on full blocks; a self entry has r = 0 and contributes nothing.
  static constexpr std::uint32_t kPadding = 8;

  explicit NeighbourList(double radius) : radius_(radius) {}

  // Every particle j != i with |r_ij| < radius for every mobile i (frozen particles get no
  // list: they are not integrated). OpenMP parallel over i.
  void build(const Box& box, const CellList& cells, const Particles& p);

  double radius() const { return radius_; }
  std::uint32_t count(std::size_t i) const { return count_[i]; }  // true neighbours
  std::uint32_t padded_count(std::size_t i) const { return (count_[i] + kPadding - 1) / kPadding * kPadding; }
  const std::uint32_t* neighbours(std::size_t i) const { return list_.data() + i * stride_; }
  std::size_t total_pairs() const;  // sum of counts (each pair counted from both sides)

private:
  double radius_;
  std::size_t stride_ = 48;  // a multiple of kPadding; grows when a particle needs more
  std::vector<std::uint32_t> count_, list_;
};

}  // namespace biofsi::dpd
