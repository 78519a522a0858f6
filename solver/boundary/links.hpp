#pragma once
// Link boundary conditions as precomputed copy lists. Before a step of parity
// p, every incoming population of a boundary node whose source lies outside
// the box is set from the outgoing population of the previous step that the
// condition maps onto it:
//   periodic:    f_in(x, i) = f_out(wrap(x - c_i), i)                   (eq. 25-26)
//   bounce-back: f_in(x, i) = f_out(x, opp i) + 2 w_i rho_w c_i.U_w/cs2  (eq. 27-28)
//   symmetry:    f_in(x, i) = f_out(x - c_i + c_i,n n, mirror_n(i))      (eq. 30)
// An edge or corner link crossing several faces takes bounce-back first, then
// symmetry (mirror) and periodic (wrap) on the remaining axes. Links crossing
// an on-node face are left to that face's reconstruction.
#include <cstddef>
#include <vector>

#include "boundary/faces.hpp"
#include "lbm/lattice_storage.hpp"

namespace biofsi::boundary {

struct Link {
  std::ptrdiff_t destination;  // flat index into the storage (slot * padded + cell)
  std::ptrdiff_t source;
  double increment;  // the moving-wall term of eq. 28, else 0
};

struct LinkLists {
  std::vector<Link> parity[2];
};

LinkLists build_links(const lbm::LatticeStorage& storage, const FaceConditions& faces);

inline void apply_links(lbm::LatticeStorage& storage, const std::vector<Link>& links) {
  double* data = &storage.at(0);
  const std::ptrdiff_t n = std::ptrdiff_t(links.size());
  if (n <= 8192) {  // no OpenMP region at all for small lists (see flow/fluid.cpp)
    for (std::ptrdiff_t k = 0; k < n; ++k) data[links[k].destination] = data[links[k].source] + links[k].increment;
    return;
  }
#pragma omp parallel for
  for (std::ptrdiff_t k = 0; k < n; ++k) data[links[k].destination] = data[links[k].source] + links[k].increment;
}

}  // namespace biofsi::boundary
