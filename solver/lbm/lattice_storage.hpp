#pragma once
// Population storage: structure of arrays, one padded array per direction,
// streamed in place with the AA pattern (Bailey et al. 2009): an even step
// reads and writes only the cell's own slots (writing f*_i into slot opp(i));
// an odd step reads from and writes to the neighbours. One lattice instead of
// two halves the memory and the traffic (304 B per cell update in double).
// A ghost layer one cell thick surrounds the domain: boundary links (periodic,
// bounce-back, symmetry) are copies between ghost and interior slots.
#include <array>
#include <cstddef>
#include <vector>

#include "core/huge_page_allocator.hpp"
#include "lattice/d3q19.hpp"

namespace biofsi::lbm {

using lattice::Q;

struct Extent {
  int nx = 0, ny = 0, nz = 0;
  long cells() const { return long(nx) * ny * nz; }
};

class LatticeStorage {
public:
  explicit LatticeStorage(Extent e);

  const Extent& extent() const { return extent_; }
  // Linear index of cell (x, y, z); -1 and n are the ghost layers.
  std::ptrdiff_t index(int x, int y, int z) const { return (std::ptrdiff_t(z + 1) * sy_ + (y + 1)) * sx_ + (x + 1); }
  std::ptrdiff_t padded_cells() const { return padded_; }
  // Linear offset of one step along c_i.
  std::ptrdiff_t offset(int i) const { return offset_[i]; }

  double* slot(int i) { return data_.data() + std::size_t(i) * padded_; }
  const double* slot(int i) const { return data_.data() + std::size_t(i) * padded_; }

  // Where the incoming (pre-collision) population i of cell n is read in a
  // step of the given parity, and where its post-collision population i is
  // written, as flat indices into the storage. Even: own slots; odd: the
  // neighbours' slots. Each slot is read and written by one cell per step.
  std::ptrdiff_t incoming_index(std::ptrdiff_t n, int i, int parity) const {
    return parity == 0 ? i * padded_ + n : lattice::opposite[i] * padded_ + n - offset_[i];
  }
  std::ptrdiff_t outgoing_index(std::ptrdiff_t n, int i, int parity) const {
    return parity == 0 ? lattice::opposite[i] * padded_ + n : i * padded_ + n + offset_[i];
  }
  double& at(std::ptrdiff_t flat) { return data_[std::size_t(flat)]; }
  double* data() { return data_.data(); }
  const double* data() const { return data_.data(); }
  double at(std::ptrdiff_t flat) const { return data_[std::size_t(flat)]; }

  bool inside(int x, int y, int z) const {
    return x >= 0 && y >= 0 && z >= 0 && x < extent_.nx && y < extent_.ny && z < extent_.nz;
  }

private:
  Extent extent_;
  std::ptrdiff_t sx_, sy_, padded_;
  std::array<std::ptrdiff_t, Q> offset_;
  std::vector<double, core::HugePageAllocator<double>> data_;  // 2 MiB pages: 19 streams, few TLB misses
};

}  // namespace biofsi::lbm
