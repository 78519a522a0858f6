#include "lbm/lattice_storage.hpp"

#include <stdexcept>
#include <string>

namespace biofsi::lbm {

LatticeStorage::LatticeStorage(Extent e) : extent_(e) {
  if (e.nx < 1 || e.ny < 1 || e.nz < 1)
    throw std::invalid_argument("lattice extent " + std::to_string(e.nx) + "x" + std::to_string(e.ny) + "x" +
                                std::to_string(e.nz) + " must be at least 1 cell in every direction");
  sx_ = e.nx + 2;
  sy_ = e.ny + 2;
  padded_ = sx_ * sy_ * (e.nz + 2);
  for (int i = 0; i < Q; ++i) offset_[i] = lattice::c[i][0] + sx_ * (lattice::c[i][1] + sy_ * lattice::c[i][2]);
  data_.assign(std::size_t(Q) * padded_, 0.0);
}

}  // namespace biofsi::lbm
