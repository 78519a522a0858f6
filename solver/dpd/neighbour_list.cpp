#include "dpd/neighbour_list.hpp"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "dpd/parallel.hpp"

namespace biofsi::dpd {

CellList::CellList(const Box& box, double radius, int reach) : reach_(reach) {
  if (!(radius > 0.0)) throw std::invalid_argument("dpd: cell-list radius must be > 0, got " + std::to_string(radius));
  if (reach < 1 || reach > 3)  // rows() holds at most 2 * 3 + 1 entries
    throw std::invalid_argument("dpd: cell-list reach = " + std::to_string(reach) +
                                " is outside the allowed range [1, 3]");
  for (int a = 0; a < 3; ++a) {
    if (box.periodic[a] && box.length[a] < 2.0 * radius) {
      std::ostringstream s;
      s << "dpd: periodic box length " << box.length[a] << " along axis " << a
        << " must be >= 2 (r_c + skin) = " << 2.0 * radius;
      throw std::invalid_argument(s.str());
    }
    n_[a] = std::max(1, static_cast<int>(box.length[a] * reach / radius));
    inverse_width_[a] = n_[a] / box.length[a];
  }
  start_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2] + 1, 0);
  periodic_ = box.periodic;
}

int CellList::cell_of(double x, double y, double z) const {
  // Clamping keeps particles that sit on or just beyond a non-periodic boundary in the
  // outermost cell; on periodic axes positions are already wrapped into [0, L).
  auto index = [&](double r, int a) { return std::clamp(static_cast<int>(r * inverse_width_[a]), 0, n_[a] - 1); };
  return (index(z, 2) * n_[1] + index(y, 1)) * n_[0] + index(x, 0);
}

void CellList::rows(int a, int c, std::array<int, 8>& out, int& count) const {
  count = 0;
  if (periodic_[a] && n_[a] <= 2 * reach_) {
    for (int k = 0; k < n_[a]; ++k) out[count++] = k;
    return;
  }
  for (int k = c - reach_; k <= c + reach_; ++k) {
    if (periodic_[a])
      out[count++] = (k + n_[a]) % n_[a];
    else if (k >= 0 && k < n_[a])
      out[count++] = k;
  }
}

void CellList::build(const Particles& p) {
  const std::size_t n = p.size();
  cell_.resize(n);
  std::fill(start_.begin(), start_.end(), 0u);
  for (std::size_t i = 0; i < n; ++i) {
    cell_[i] = cell_of(p.x[i], p.y[i], p.z[i]);
    ++start_[cell_[i] + 1];
  }
  std::partial_sum(start_.begin(), start_.end(), start_.begin());
  sorted_.resize(n);
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[fill_[cell_[i]]++] = static_cast<std::uint32_t>(i);
  xs_.resize(n), ys_.resize(n), zs_.resize(n);
  for (std::size_t k = 0; k < n; ++k) xs_[k] = p.x[sorted_[k]], ys_[k] = p.y[sorted_[k]], zs_[k] = p.z[sorted_[k]];
}

namespace {

// Squared minimum-image distances from (x, y, z) to the cell-ordered particles
// xs[0..n): a loop without branches, so it vectorises.
void squared_distances(const double* xs, const double* ys, const double* zs, std::size_t n, const Vec3& r,
                       const Box& box, double* d2) {
  const double Lx = box.length.x(), Ly = box.length.y(), Lz = box.length.z();
  const double ix = box.inverse_period(0), iy = box.inverse_period(1), iz = box.inverse_period(2);
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = periodic_image(r.x() - xs[k], Lx, ix), dy = periodic_image(r.y() - ys[k], Ly, iy),
                 dz = periodic_image(r.z() - zs[k], Lz, iz);
    d2[k] = dx * dx + dy * dy + dz * dz;
  }
}

}  // namespace

void NeighbourList::build(const Box& box, const CellList& cells, const Particles& p) {
  const std::size_t n = p.size();
  count_.resize(n);
  const double r2max = radius_ * radius_;
  const std::uint32_t* sorted = cells.sorted().data();
  constexpr std::uint32_t kChunk = 64;
  for (;;) {
    list_.resize(n * stride_);
    std::size_t needed = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(max : needed) if (use_threads(n))
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t m = 0;
      std::uint32_t* out = list_.data() + i * stride_;
      if (!p.frozen[i]) {
        const Vec3 r = p.position(i);
        double d2[kChunk];
        cells.for_each_range(r.x(), r.y(), r.z(), [&](std::uint32_t begin, std::uint32_t end) {
          for (std::uint32_t k0 = begin; k0 < end; k0 += kChunk) {
            const std::uint32_t len = std::min(kChunk, end - k0);
            squared_distances(cells.sorted_x().data() + k0, cells.sorted_y().data() + k0, cells.sorted_z().data() + k0,
                              len, r, box, d2);
            // Branch-free append: write every candidate, advance past near ones only.
            // Past the capacity only count, so the caller can widen the list.
            for (std::uint32_t k = 0; k < len; ++k) {
              const std::uint32_t j = sorted[k0 + k];
              if (m < stride_) out[m] = j;
              m += (d2[k] < r2max) & (j != i);
            }
          }
        });
      }
      count_[i] = static_cast<std::uint32_t>(m);
      for (std::size_t k = m; k < stride_ && k % kPadding != 0; ++k) out[k] = i;
      needed = std::max(needed, m);
    }
    if (needed <= stride_) return;
    // Too many neighbours somewhere: widen (keeping a multiple of kPadding) and redo.
    stride_ = (needed + needed / 4 + kPadding) / kPadding * kPadding;
  }
}

std::size_t NeighbourList::total_pairs() const { return std::accumulate(count_.begin(), count_.end(), std::size_t{0}); }

}  // namespace biofsi::dpd
