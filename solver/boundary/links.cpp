#include "boundary/links.hpp"

#include <optional>

namespace biofsi::boundary {

using lattice::c;
using lattice::Q;

namespace {

struct Resolved {
  int x[3];       // source node of the previous step's outgoing population
  int direction;  // its direction
  double increment;
};

// Where the population entering node x along c_i comes from; nullopt if it
// crosses an on-node face (rebuilt there) or stays inside the box.
std::optional<Resolved> resolve(const int x[3], int i, const int n[3], const FaceConditions& faces) {
  int s[3];
  Face crossed[3];
  int ncrossed = 0;
  for (int a = 0; a < 3; ++a) {
    s[a] = x[a] - c[i][a];
    if (s[a] < 0 || s[a] >= n[a]) crossed[ncrossed++] = Face(2 * a + (s[a] >= n[a] ? 1 : 0));
  }
  if (ncrossed == 0) return std::nullopt;
  for (int k = 0; k < ncrossed; ++k)
    if (!is_link_type(faces[int(crossed[k])].type)) return std::nullopt;
  for (int k = 0; k < ncrossed; ++k) {
    const FaceCondition& fc = faces[int(crossed[k])];
    if (fc.type != Type::bounce_back) continue;
    const auto& U = fc.velocity;
    const double cu = c[i][0] * U[0] + c[i][1] * U[1] + c[i][2] * U[2];
    return Resolved{{x[0], x[1], x[2]}, lattice::opposite[i], 2.0 * lattice::w[i] * fc.density * cu / lattice::cs2};
  }
  int j = i;
  for (int k = 0; k < ncrossed; ++k) {
    const int a = axis_of(crossed[k]);
    if (faces[int(crossed[k])].type == Type::symmetry) {
      s[a] = x[a];
      j = lattice::mirror[a][j];
    } else {
      s[a] = (s[a] + n[a]) % n[a];
    }
  }
  return Resolved{{s[0], s[1], s[2]}, j, 0.0};
}

}  // namespace

LinkLists build_links(const lbm::LatticeStorage& st, const FaceConditions& faces) {
  check_consistent(faces);
  const auto& e = st.extent();
  const int n[3] = {e.nx, e.ny, e.nz};
  LinkLists lists;
  for (int z = 0; z < e.nz; ++z)
    for (int y = 0; y < e.ny; ++y)
      for (int x = 0; x < e.nx; ++x) {
        const bool surface = x == 0 || y == 0 || z == 0 || x == e.nx - 1 || y == e.ny - 1 || z == e.nz - 1;
        if (!surface) continue;
        const int p[3] = {x, y, z};
        for (int i = 1; i < Q; ++i) {
          const auto r = resolve(p, i, n, faces);
          if (!r) continue;
          const auto dst = st.index(x, y, z), src = st.index(r->x[0], r->x[1], r->x[2]);
          // The source is what the previous step (parity 1 - p) wrote.
          for (int parity = 0; parity < 2; ++parity)
            lists.parity[parity].push_back(
                {st.incoming_index(dst, i, parity), st.outgoing_index(src, r->direction, 1 - parity), r->increment});
        }
      }
  return lists;
}

}  // namespace biofsi::boundary
