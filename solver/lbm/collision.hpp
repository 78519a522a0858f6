#pragma once
// One cell's collision: moments with the half-force velocity (eq. 19), the
// local relaxation time (Newtonian or power-law, eq. 108-113), and the BGK
// (eq. 8-9, 17-18) or MRT (eq. 20-24) update with Guo forcing.
// Everything the inner loop does not need is removed at compile time.
#include <algorithm>
#include <array>
#include <cmath>

#include "lattice/d3q19.hpp"
#include "lattice/equilibrium.hpp"
#include "lattice/mrt.hpp"
#include "lattice/sparse_terms.hpp"
#include "lbm/model.hpp"
#include "lbm/pack.hpp"
#include "lbm/power_law_tau.hpp"

namespace biofsi::lbm {

using lattice::Q;

template <Collision C, Forcing F, Viscosity V>
struct Variant {
  static constexpr Collision collision = C;
  static constexpr Forcing forcing = F;
  static constexpr Viscosity viscosity = V;
  static constexpr bool forced = F != Forcing::none;
};

// The nine pairs (i, opposite i) of moving directions, by their first member.
inline constexpr std::array<int, 9> pair_first = [] {
  std::array<int, 9> first{};
  int k = 0;
  for (int i = 1; i < Q; ++i)
    if (i < lattice::opposite[i]) first[std::size_t(k++)] = i;
  return first;
}();

struct CellMoments {
  double rho;
  double u[3];  // half-force corrected velocity (eq. 19)
};

// Density and half-force velocity of one cell, or of a pack of cells
// (T = Pack<W>, pack.hpp).
template <class T>
struct Moments {
  T rho, ux, uy, uz;
};

// Moments (eq. 19) with f_i read through get(i), a T. Summed over the pairs
// (i, opposite i), f_i + f_o into rho and f_i - f_o into j, in two interleaved
// partial sums: a single running sum is a chain of dependent adds, whose
// latency bounded the kernel.
template <bool forced, class T, class Get>
[[gnu::always_inline]] inline Moments<T> moments_of(Get get, const T& Fx, const T& Fy, const T& Fz) {
  T rho[2] = {get(0), T{}}, jx[2]{}, jy[2]{}, jz[2]{};
#pragma GCC unroll 9
  for (int k = 0; k < 9; ++k) {
    const int i = pair_first[std::size_t(k)], h = k % 2;
    const T fi = get(i), fo = get(lattice::opposite[i]);
    const T sum = fi + fo, difference = fi - fo;
    rho[h] += sum;
    lattice::add_term(jx[h], lattice::c[i][0], difference);
    lattice::add_term(jy[h], lattice::c[i][1], difference);
    lattice::add_term(jz[h], lattice::c[i][2], difference);
  }
  T Jx = jx[0] + jx[1], Jy = jy[0] + jy[1], Jz = jz[0] + jz[1];
  if constexpr (forced) {
    Jx += 0.5 * Fx;
    Jy += 0.5 * Fy;
    Jz += 0.5 * Fz;
  }
  const T r = rho[0] + rho[1];
  const T inv = 1.0 / r;
  return {r, Jx * inv, Jy * inv, Jz * inv};
}

template <bool forced>
inline CellMoments cell_moments(const double* f, const double* force) {
  const auto get = [&](int i) { return f[i]; };
  const Moments<double> m = forced ? moments_of<true, double>(get, force[0], force[1], force[2])
                                   : moments_of<false, double>(get, 0.0, 0.0, 0.0);
  return {m.rho, {m.ux, m.uy, m.uz}};
}

// The MRT and power-law collisions work on a block of W cells at once,
// f[i][w], each row read as one Pack<W> (W = native_pack_width in the bulk
// sweep). W = 1 is the single-cell form: the tail of a row, and collide_cell.
template <int W>
struct Block {
  double f[Q][W];
  double force[3][W];
};

template <int W>
struct BlockMoments {
  double rho[W], ux[W], uy[W], uz[W];
};

// The forcing-corrected non-equilibrium second moment (eq. 112/113; INTERPRETATIONS.md: LBM:
// strain rate and stress with a body force) of
// a cell or a pack of cells (T), f_i read through get(i):
// Pi = sum_i c_i c_i (f_i - f_i^eq) + (u F + F u)/2 = -2 rho cs2 tau S,
// returned as its traceless part, xx yy zz xy yz xz.
template <bool forced, class T, class Get>
[[gnu::always_inline]] inline void noneq_stress(Get get, const Moments<T>& m, const T& Fx, const T& Fy, const T& Fz,
                                                T pi[6]) {
  const T ux = m.ux, uy = m.uy, uz = m.uz, rho = m.rho;
  const T uu = 1.5 * (ux * ux + uy * uy + uz * uz);
  for (int k = 0; k < 6; ++k) pi[k] = T{};
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) {
    const auto& c = lattice::c[i];
    const T cu = lattice::dot_c(i, ux, uy, uz);
    const T fneq = get(i) - lattice::w[i] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - uu);
    lattice::add_term(pi[0], c[0] * c[0], fneq);
    lattice::add_term(pi[1], c[1] * c[1], fneq);
    lattice::add_term(pi[2], c[2] * c[2], fneq);
    lattice::add_term(pi[3], c[0] * c[1], fneq);
    lattice::add_term(pi[4], c[1] * c[2], fneq);
    lattice::add_term(pi[5], c[0] * c[2], fneq);
  }
  if constexpr (forced) {
    pi[0] += ux * Fx, pi[1] += uy * Fy, pi[2] += uz * Fz;
    pi[3] += 0.5 * (ux * Fy + uy * Fx);
    pi[4] += 0.5 * (uy * Fz + uz * Fy);
    pi[5] += 0.5 * (ux * Fz + uz * Fx);
  }
  const T trace = (pi[0] + pi[1] + pi[2]) / 3.0;
  pi[0] -= trace, pi[1] -= trace, pi[2] -= trace;
}

// The same for a single cell given as populations, moments and force.
template <bool forced>
inline void corrected_noneq_stress(const double* f, const CellMoments& m, const double* force, double pi[6]) {
  const Moments<double> md{m.rho, m.u[0], m.u[1], m.u[2]};
  noneq_stress<forced, double>([&](int i) { return f[i]; }, md, forced ? force[0] : 0.0, forced ? force[1] : 0.0,
                               forced ? force[2] : 0.0, pi);
}

// sqrt(2 Pi:Pi) / (2 rho cs2): the shear rate times tau, since gammadot =
// sqrt(2 S:S) and S = -Pi/(2 rho cs2 tau) (eq. 109-112).
inline double shear_rate_times_tau(const double pi[6], double rho) {
  const double pp =
      pi[0] * pi[0] + pi[1] * pi[1] + pi[2] * pi[2] + 2.0 * (pi[3] * pi[3] + pi[4] * pi[4] + pi[5] * pi[5]);
  return std::sqrt(2.0 * pp) / (2.0 * rho * lattice::cs2);
}

// The rows of a block as packs: force component a (zero where the variant
// has no force), and the moments.
template <bool forced, int W>
[[gnu::always_inline]] inline Pack<W> force_pack(const Block<W>& b, int a) {
  if constexpr (forced)
    return load_pack<W>(b.force[a]);
  else
    return Pack<W>{};
}

template <int W>
[[gnu::always_inline]] inline Moments<Pack<W>> moments_pack(const BlockMoments<W>& m) {
  return {load_pack<W>(m.rho), load_pack<W>(m.ux), load_pack<W>(m.uy), load_pack<W>(m.uz)};
}

template <bool forced, int W>
inline BlockMoments<W> block_moments(const Block<W>& b) {
  using P = Pack<W>;
  const auto get = [&](int i) { return load_pack<W>(b.f[i]); };
  const Moments<P> m =
      moments_of<forced, P>(get, force_pack<forced>(b, 0), force_pack<forced>(b, 1), force_pack<forced>(b, 2));
  BlockMoments<W> bm;
  store_pack<W>(bm.rho, m.rho), store_pack<W>(bm.ux, m.ux);
  store_pack<W>(bm.uy, m.uy), store_pack<W>(bm.uz, m.uz);
  return bm;
}

// Local tau of every cell of a block. Power-law: the forcing-corrected
// non-equilibrium stress (vectorised over the block), then the tabulated solve.
template <class Var, int W>
inline void block_tau(const Block<W>& b, const BlockMoments<W>& m, const CollisionParams& p,
                      const PowerLawTau& power_law_tau, double tau[W]) {
  if constexpr (Var::viscosity == Viscosity::newtonian) {
    for (int w = 0; w < W; ++w) tau[w] = p.tau;
  } else {
    constexpr bool forced = Var::forced;
    Pack<W> pi_pack[6];
    noneq_stress<forced, Pack<W>>([&](int i) { return load_pack<W>(b.f[i]); }, moments_pack(m),
                                  force_pack<forced>(b, 0), force_pack<forced>(b, 1), force_pack<forced>(b, 2),
                                  pi_pack);
    double pi[6][W], P[W];
    for (int k = 0; k < 6; ++k) store_pack<W>(pi[k], pi_pack[k]);
    for (int w = 0; w < W; ++w) {
      const double pi_w[6] = {pi[0][w], pi[1][w], pi[2][w], pi[3][w], pi[4][w], pi[5][w]};
      P[w] = shear_rate_times_tau(pi_w, m.rho[w]);
    }
    for (int w = 0; w < W; ++w) tau[w] = power_law_tau(P[w]);
  }
}

// BGK with Guo forcing (eq. 17-18) of one cell or a pack of cells (T):
// f_i <- f_i - (f_i - f_i^eq)/tau + (1 - 1/(2 tau)) w_i [3(c_i - u) + 9 (c_i.u) c_i].F
// f_i is read through get(i) and the result written through put(i, value).
// A pair (i, opposite i) is read before either member is written, so put may
// overwrite the slot get reads for the opposite direction: the AA pattern's
// in-place update (lattice_storage.hpp). The pair also shares the even part of
// f^eq: f^eq_(i, opp i) = w_i rho (1 + 4.5 (c_i.u)^2 - 1.5 u.u) +- 3 w_i rho c_i.u.
template <bool forced, class T, class Get, class Put>
[[gnu::always_inline]] inline void bgk_update(Get get, Put put, const Moments<T>& m, const T& omega, const T& Fx,
                                              const T& Fy, const T& Fz) {
  const T ux = m.ux, uy = m.uy, uz = m.uz, rho = m.rho;
  const T uu = 1.5 * (ux * ux + uy * uy + uz * uz);
  T uF{}, guo{};
  if constexpr (forced) {
    uF = ux * Fx + uy * Fy + uz * Fz;
    guo = 1.0 - 0.5 * omega;
  }
  {
    const T f0 = get(0);
    T out = f0 + omega * (lattice::w[0] * rho * (1.0 - uu) - f0);
    if constexpr (forced) out -= guo * (lattice::w[0] * 3.0) * uF;
    put(0, out);
  }
#pragma GCC unroll 9
  for (int k = 0; k < 9; ++k) {
    const int i = pair_first[std::size_t(k)], o = lattice::opposite[i];
    const T fi = get(i), fo = get(o);
    const T cu = lattice::dot_c(i, ux, uy, uz);
    const T w_rho = lattice::w[i] * rho;
    const T even = w_rho * (1.0 + 4.5 * cu * cu - uu);
    const T odd = w_rho * (3.0 * cu);
    T out_i = fi + omega * (even + odd - fi);
    T out_o = fo + omega * (even - odd - fo);
    if constexpr (forced) {
      const T cF = lattice::dot_c(i, Fx, Fy, Fz);
      const T guo_w = guo * lattice::w[i];
      const T force_even = guo_w * (9.0 * cu * cF - 3.0 * uF);
      const T force_odd = guo_w * (3.0 * cF);
      out_i += force_even + force_odd;
      out_o += force_even - force_odd;
    }
    put(i, out_i);
    put(o, out_o);
  }
}

// BGK on a block of cells with their local tau.
template <bool forced, int W>
[[gnu::always_inline]] inline void collide_bgk(Block<W>& b, const BlockMoments<W>& m, const double tau[W]) {
  using P = Pack<W>;
  bgk_update<forced, P>([&](int i) { return load_pack<W>(b.f[i]); },
                        [&](int i, const P& v) { store_pack<W>(b.f[i], v); }, moments_pack(m), 1.0 / load_pack<W>(tau),
                        force_pack<forced>(b, 0), force_pack<forced>(b, 1), force_pack<forced>(b, 2));
}

// MRT with forcing (eq. 20-24): f <- f + M^-1 [ -S (m - m^eq) + (I - S/2) M Fbar ].
// m^eq uses 1/rho (INTERPRETATIONS.md: LBM: MRT equilibria use the local density), so MRT
// with every rate 1/tau is BGK exactly.
template <bool forced, int W>
[[gnu::always_inline]] inline void collide_mrt(Block<W>& b, const BlockMoments<W>& cm, const double tau[W],
                                               const CollisionParams& p) {
  using lattice::M;
  using lattice::M_inverse;
  using P = Pack<W>;
  using lattice::even_row;
  using lattice::pair_first;
  // m = M f over the sums and differences of opposite populations (lattice/mrt.hpp:
  // pair_first), with only the nonzero entries of M (lattice/sparse_terms.hpp).
  const P rest = load_pack<W>(b.f[0]);
  P sum[9], dif[9];
#pragma GCC unroll 9
  for (int k = 0; k < 9; ++k) {
    const P a = load_pack<W>(b.f[pair_first[k]]), o = load_pack<W>(b.f[lattice::opposite[pair_first[k]]]);
    sum[k] = a + o;
    dif[k] = a - o;
  }
  P dm[Q];
#pragma GCC unroll 19
  for (int r = 0; r < Q; ++r) {
    P s{};
    if (even_row[r]) lattice::add_term(s, M[r][0], rest);
#pragma GCC unroll 9
    for (int k = 0; k < 9; ++k) lattice::add_term(s, M[r][pair_first[k]], even_row[r] ? sum[k] : dif[k]);
    dm[r] = s;
  }
  // Rates per cell: s_nu = 1/tau; "magic" relaxes every odd non-conserved
  // moment (q and m) at the rate that makes Lambda = 3/16, as a TRT would,
  // so the bounce-back wall is exactly half-way for any tau.
  const P tau_p = load_pack<W>(tau);
  const P sn = 1.0 / tau_p;
  P sq = broadcast<W>(p.mrt.s_q), sm = broadcast<W>(p.mrt.s_m);
  if (p.mrt_magic) sq = sm = lattice::MrtRates::magic_s_q(tau_p);
  const double s_e = p.mrt.s_e, s_eps = p.mrt.s_eps, s_pi = p.mrt.s_pi;
  const Moments<P> mp = moments_pack(cm);
  const P rho = mp.rho, ux = mp.ux, uy = mp.uy, uz = mp.uz;
  const P jx = rho * ux, jy = rho * uy, jz = rho * uz;
  const P ir = 1.0 / rho;
  const P jj = (jx * jx + jy * jy + jz * jz) * ir;
  const P pxx3 = (2.0 * jx * jx - jy * jy - jz * jz) * ir;
  const P pww = (jy * jy - jz * jz) * ir;
  // -S (m - m^eq), row by row (m^eq with 1/rho, eq. 22).
  dm[0] = P{};
  dm[1] = -s_e * (dm[1] - (-11.0 * rho + 19.0 * jj));
  dm[2] = -s_eps * (dm[2] - (3.0 * rho - 5.5 * jj));
  dm[3] = -(dm[3] - jx);
  dm[4] = -sq * (dm[4] + 2.0 / 3 * jx);
  dm[5] = -(dm[5] - jy);
  dm[6] = -sq * (dm[6] + 2.0 / 3 * jy);
  dm[7] = -(dm[7] - jz);
  dm[8] = -sq * (dm[8] + 2.0 / 3 * jz);
  dm[9] = -sn * (dm[9] - pxx3);
  dm[10] = -s_pi * (dm[10] + 0.5 * pxx3);
  dm[11] = -sn * (dm[11] - pww);
  dm[12] = -s_pi * (dm[12] + 0.5 * pww);
  dm[13] = -sn * (dm[13] - jx * jy * ir);
  dm[14] = -sn * (dm[14] - jy * jz * ir);
  dm[15] = -sn * (dm[15] - jx * jz * ir);
  dm[16] = -sm * dm[16];
  dm[17] = -sm * dm[17];
  dm[18] = -sm * dm[18];
  if constexpr (forced) {
    // + (I - S/2) M Fbar, M Fbar in moment space (eq. 20/24; INTERPRETATIONS.md: LBM: MRT
    // forcing in moment space).
    const P Fx = force_pack<forced>(b, 0), Fy = force_pack<forced>(b, 1), Fz = force_pack<forced>(b, 2);
    const P uF = ux * Fx + uy * Fy + uz * Fz;
    const P p3 = 2.0 * (2.0 * ux * Fx - uy * Fy - uz * Fz);
    const P pw = 2.0 * (uy * Fy - uz * Fz);
    dm[1] += (1 - 0.5 * s_e) * 38 * uF;
    dm[2] += (1 - 0.5 * s_eps) * -11 * uF;
    dm[3] += 0.5 * Fx;
    dm[4] += (1.0 - 0.5 * sq) * (-2.0 / 3 * Fx);
    dm[5] += 0.5 * Fy;
    dm[6] += (1.0 - 0.5 * sq) * (-2.0 / 3 * Fy);
    dm[7] += 0.5 * Fz;
    dm[8] += (1.0 - 0.5 * sq) * (-2.0 / 3 * Fz);
    dm[9] += (1.0 - 0.5 * sn) * p3;
    dm[10] += (1 - 0.5 * s_pi) * (-0.5 * p3);
    dm[11] += (1.0 - 0.5 * sn) * pw;
    dm[12] += (1 - 0.5 * s_pi) * (-0.5 * pw);
    dm[13] += (1.0 - 0.5 * sn) * (ux * Fy + uy * Fx);
    dm[14] += (1.0 - 0.5 * sn) * (uy * Fz + uz * Fy);
    dm[15] += (1.0 - 0.5 * sn) * (ux * Fz + uz * Fx);
  }
  // f += M^-1 dm: the rest population from the even moments; each pair from the even
  // part E and the odd part O of column i, f_i += E + O, f_-i += E - O.
  {
    P d{};
#pragma GCC unroll 19
    for (int r = 0; r < Q; ++r)
      if (even_row[r]) lattice::add_term(d, M_inverse[0][r], dm[r]);
    store_pack<W>(b.f[0], rest + d);
  }
#pragma GCC unroll 9
  for (int k = 0; k < 9; ++k) {
    const int i = pair_first[k], o = lattice::opposite[i];
    P e{}, d{};
#pragma GCC unroll 19
    for (int r = 0; r < Q; ++r) lattice::add_term(even_row[r] ? e : d, M_inverse[i][r], dm[r]);
    store_pack<W>(b.f[i], load_pack<W>(b.f[i]) + (e + d));
    store_pack<W>(b.f[o], load_pack<W>(b.f[o]) + (e - d));
  }
}

// The whole update of one variant on a block: f holds the incoming
// (post-streaming) populations on entry and the post-collision ones on exit.
// power_law_tau is p.power_law's table (read by power-law variants only).
template <class Var, int W>
inline void collide_block(Block<W>& b, const CollisionParams& p, const PowerLawTau& power_law_tau) {
  const BlockMoments<W> m = block_moments<Var::forced>(b);
  double tau[W];
  block_tau<Var>(b, m, p, power_law_tau, tau);
  // One branch per model of lbm/model.hpp's table.
  if constexpr (Var::collision == Collision::bgk)
    collide_bgk<Var::forced>(b, m, tau);
  else if constexpr (Var::collision == Collision::mrt)
    collide_mrt<Var::forced>(b, m, tau, p);
  else
    static_assert(Var::collision == Collision::bgk, "collide_block: no update for this collision model");
}

// Single-cell form.
template <class Var>
inline void collide_cell(double* f, const double* force, const CollisionParams& p, const PowerLawTau& power_law_tau) {
  Block<1> b;
  for (int i = 0; i < Q; ++i) b.f[i][0] = f[i];
  for (int a = 0; a < 3; ++a) b.force[a][0] = Var::forced ? force[a] : 0.0;
  collide_block<Var>(b, p, power_law_tau);
  for (int i = 0; i < Q; ++i) f[i] = b.f[i][0];
}

}  // namespace biofsi::lbm
