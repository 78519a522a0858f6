#include "dpd/pair_kernel.hpp"

#include <algorithm>
#include <cmath>

#include "core/pair_random.hpp"
#include "dpd/parallel.hpp"

namespace biofsi::dpd {

namespace {

// F_i over i's full neighbour list in two passes per chunk of the list. The distance pass
// gathers only the neighbours' positions and keeps (branch-free) the entries inside r_c:
// with the skin, more than half of the Verlet list lies beyond r_c (at n = 3, r_c = 1,
// skin 0.3, on average 4/3 pi n r^3 = 12.6 of 27.6 entries are inside), and those would
// cost the velocity gather, the pair hash, three square roots and a division each for an
// exact 0. The force pass evaluates eq. 78-81 on the kept pairs, four at a time (one AVX2
// register; Eigen vectorises sqrt, GCC would not vectorise std::sqrt without
// -fno-math-errno). Padding entries (the list's and the force pass's) are i itself with
// dx = 0, so they add exactly 0. The summation order is fixed by the list, not by the
// thread count.
constexpr int kForceLanes = 4;
constexpr std::uint32_t kChunk = 64;  // list entries per distance pass (a multiple of kPadding)
static_assert(kChunk % NeighbourList::kPadding == 0, "a chunk holds whole padded blocks");
using ForceLanes = Eigen::Array<double, kForceLanes, 1>;

// The pairs of one chunk inside r_c: separations r_i - r_j (minimum image) and j.
struct NearPairs {
  double dx[kChunk + kForceLanes], dy[kChunk + kForceLanes], dz[kChunk + kForceLanes];
  double r2[kChunk + kForceLanes];
  std::uint32_t j[kChunk + kForceLanes];
  std::uint32_t count = 0;
};

// Distance pass over list entries [0, len) of nb, len a multiple of kPadding: separations
// of the whole chunk in one loop (the compiler vectorises it with gathers; filling vector
// lanes one by one instead stalls on store forwarding), then the branch-free append.
void keep_near(std::size_t i, const std::uint32_t* nb, std::uint32_t len, const PairLoopInput& in, NearPairs& near) {
  const double xi = in.x[i], yi = in.y[i], zi = in.z[i], rc2 = in.rc * in.rc;
  const double Lx = in.Lx, Ly = in.Ly, Lz = in.Lz, ix = in.ix, iy = in.iy, iz = in.iz;
  const double *x = in.x, *y = in.y, *z = in.z;
  double dx[kChunk], dy[kChunk], dz[kChunk], r2[kChunk];
  for (std::uint32_t k = 0; k < len; ++k) {
    const std::uint32_t j = nb[k];
    const double sx = periodic_image(xi - x[j], Lx, ix), sy = periodic_image(yi - y[j], Ly, iy),
                 sz = periodic_image(zi - z[j], Lz, iz);
    dx[k] = sx, dy[k] = sy, dz[k] = sz, r2[k] = sx * sx + sy * sy + sz * sz;
  }
  std::uint32_t m = 0;
  for (std::uint32_t k = 0; k < len; ++k) {
    const std::uint32_t j = nb[k];
    near.j[m] = j, near.dx[m] = dx[k], near.dy[m] = dy[k], near.dz[m] = dz[k], near.r2[m] = r2[k];
    m += (r2[k] < rc2) & (j != i);
  }
  near.count = m;
  for (std::uint32_t k = m; k % kForceLanes != 0; ++k)  // pad with i itself (adds 0)
    near.j[k] = static_cast<std::uint32_t>(i), near.dx[k] = near.dy[k] = near.dz[k] = near.r2[k] = 0.0;
}

// Force pass: sum of F_ij r_hat_ij over the kept pairs, added to (fx, fy, fz).
template <class Weight>
void add_near_forces(std::size_t i, const NearPairs& near, const PairLoopInput& in, Weight weight, ForceLanes& fx,
                     ForceLanes& fy, ForceLanes& fz) {
  const PairCoefficients* row = in.coefficients + in.type[i] * in.types;
  const double vxi = in.vx[i], vyi = in.vy[i], vzi = in.vz[i];
  const std::uint32_t idi = in.id[i];
  const double tiny = 1e-12 * in.rc;  // keeps 1/r finite for a padding entry (r = 0)
  for (std::uint32_t k0 = 0; k0 < near.count; k0 += kForceLanes) {
    ForceLanes dvx, dvy, dvz, random, a, gamma, sigma;
    for (int l = 0; l < kForceLanes; ++l) {
      const std::uint32_t j = near.j[k0 + l];
      const PairCoefficients& c = row[in.type[j]];
      dvx[l] = vxi - in.vx[j], dvy[l] = vyi - in.vy[j], dvz[l] = vzi - in.vz[j];
      random[l] = core::pair_random(idi, in.id[j], in.key);
      a[l] = c.a, gamma[l] = c.gamma, sigma[l] = c.sigma_over_sqrt_dt;
    }
    const auto dx = Eigen::Map<const ForceLanes>(near.dx + k0);
    const auto dy = Eigen::Map<const ForceLanes>(near.dy + k0);
    const auto dz = Eigen::Map<const ForceLanes>(near.dz + k0);
    const ForceLanes r = Eigen::Map<const ForceLanes>(near.r2 + k0).max(tiny * tiny).sqrt();
    const ForceLanes inverse_r = r.inverse();
    const ForceLanes q = (1.0 - r * in.inverse_rc).max(0.0);
    const ForceLanes rv = (dx * dvx + dy * dvy + dz * dvz) * inverse_r;
    const ForceLanes f = pair_force_magnitude<ForceLanes>(q, rv, random, a, gamma, sigma, weight) * inverse_r;
    fx += f * dx, fy += f * dy, fz += f * dz;
  }
}

template <class Weight>
Vec3 force_on(std::size_t i, const PairLoopInput& in, const NeighbourList& list, Weight weight) {
  const std::uint32_t* nb = list.neighbours(i);
  const std::uint32_t count = list.padded_count(i);
  ForceLanes fx = ForceLanes::Zero(), fy = ForceLanes::Zero(), fz = ForceLanes::Zero();
  NearPairs near;
  for (std::uint32_t k0 = 0; k0 < count; k0 += kChunk) {
    keep_near(i, nb + k0, std::min(kChunk, count - k0), in, near);
    add_near_forces(i, near, in, weight, fx, fy, fz);
  }
  return {fx.sum(), fy.sum(), fz.sum()};
}

template <class Weight>
void loop(const PairLoopInput& in, const NeighbourList& list, double* fx, double* fy, double* fz, Weight weight) {
#pragma omp parallel for schedule(dynamic, 256) if (use_threads(in.n))
  for (std::size_t i = 0; i < in.n; ++i) {
    const Vec3 f = list.count(i) ? force_on(i, in, list, weight) : Vec3::Zero();
    fx[i] = f.x(), fy[i] = f.y(), fz[i] = f.z();
  }
}

}  // namespace

void pair_force_loop(const PairLoopInput& in, const NeighbourList& list, double s, double* fx, double* fy, double* fz) {
  if (s == 0.5)
    loop(in, list, fx, fy, fz, WeightHalf{});
  else if (s == 2.0)
    loop(in, list, fx, fy, fz, WeightGrootWarren{});
  else
    loop(in, list, fx, fy, fz, WeightGeneral{0.5 * s});
}

}  // namespace biofsi::dpd
