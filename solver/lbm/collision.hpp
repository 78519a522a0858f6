#pragma once
// One cell's collision: moments with the half-force velocity (eq. 19), the
// local relaxation time (Newtonian or power-law, eq. 108-113), and the BGK
// (eq. 8-9, 17-18) or MRT (eq. 20-24) update with Guo forcing.
// Everything the inner loop does not need is removed at compile time.
#include <algorithm>
#include <cmath>

#include "lattice/d3q19.hpp"
#include "lattice/equilibrium.hpp"
#include "lattice/mrt.hpp"
#include "lbm/model.hpp"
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

struct CellMoments {
  double rho;
  double u[3];  // half-force corrected velocity (eq. 19)
};

template <bool forced>
inline CellMoments cell_moments(const double* f, const double* force) {
  double rho = 0, jx = 0, jy = 0, jz = 0;
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) {
    rho += f[i];
    jx += lattice::c[i][0] * f[i];
    jy += lattice::c[i][1] * f[i];
    jz += lattice::c[i][2] * f[i];
  }
  if constexpr (forced) {
    jx += 0.5 * force[0];
    jy += 0.5 * force[1];
    jz += 0.5 * force[2];
  }
  const double inv = 1.0 / rho;
  return {rho, {jx * inv, jy * inv, jz * inv}};
}

// The collisions below work on a block of W cells at once, f[i][w]: every
// inner loop runs over w, so the compiler vectorises across cells (W = 8
// doubles fill an AVX-512 register). W = 1 is the single-cell form used by
// boundary nodes and analysis.
template <int W>
struct Block {
  double f[Q][W];
  double force[3][W];
};

template <int W>
struct BlockMoments {
  double rho[W], ux[W], uy[W], uz[W];
};

// The forcing-corrected non-equilibrium second moment (ERRATA eq. 112/113) of
// cell w of a block: Pi = sum_i c_i c_i (f_i - f_i^eq) + (u F + F u)/2
// = -2 rho cs2 tau S, returned as its traceless part, xx yy zz xy yz xz.
template <bool forced, int W>
[[gnu::always_inline]] inline void noneq_stress_of(const Block<W>& b, const BlockMoments<W>& m,
                                                   int w, double pi[6]) {
  const double ux = m.ux[w], uy = m.uy[w], uz = m.uz[w], rho = m.rho[w];
  const double uu = 1.5 * (ux * ux + uy * uy + uz * uz);
  for (int k = 0; k < 6; ++k) pi[k] = 0;
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) {
    const auto& c = lattice::c[i];
    const double cu = c[0] * ux + c[1] * uy + c[2] * uz;
    const double fneq = b.f[i][w] - lattice::w[i] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - uu);
    pi[0] += c[0] * c[0] * fneq;
    pi[1] += c[1] * c[1] * fneq;
    pi[2] += c[2] * c[2] * fneq;
    pi[3] += c[0] * c[1] * fneq;
    pi[4] += c[1] * c[2] * fneq;
    pi[5] += c[0] * c[2] * fneq;
  }
  if constexpr (forced) {
    const double Fx = b.force[0][w], Fy = b.force[1][w], Fz = b.force[2][w];
    pi[0] += ux * Fx, pi[1] += uy * Fy, pi[2] += uz * Fz;
    pi[3] += 0.5 * (ux * Fy + uy * Fx);
    pi[4] += 0.5 * (uy * Fz + uz * Fy);
    pi[5] += 0.5 * (ux * Fz + uz * Fx);
  }
  const double trace = (pi[0] + pi[1] + pi[2]) / 3.0;
  pi[0] -= trace, pi[1] -= trace, pi[2] -= trace;
}

// The same for a single cell given as populations, moments and force.
template <bool forced>
inline void corrected_noneq_stress(const double* f, const CellMoments& m, const double* force,
                                   double pi[6]) {
  Block<1> b;
  for (int i = 0; i < Q; ++i) b.f[i][0] = f[i];
  for (int a = 0; a < 3; ++a) b.force[a][0] = forced ? force[a] : 0.0;
  const BlockMoments<1> bm{{m.rho}, {m.u[0]}, {m.u[1]}, {m.u[2]}};
  noneq_stress_of<forced>(b, bm, 0, pi);
}

// sqrt(2 Pi:Pi) / (2 rho cs2): the shear rate times tau, since gammadot =
// sqrt(2 S:S) and S = -Pi/(2 rho cs2 tau) (eq. 109-112).
inline double shear_rate_times_tau(const double pi[6], double rho) {
  const double pp = pi[0] * pi[0] + pi[1] * pi[1] + pi[2] * pi[2] +
                    2.0 * (pi[3] * pi[3] + pi[4] * pi[4] + pi[5] * pi[5]);
  return std::sqrt(2.0 * pp) / (2.0 * rho * lattice::cs2);
}

template <bool forced, int W>
inline BlockMoments<W> block_moments(const Block<W>& b) {
  BlockMoments<W> m;
#pragma omp simd
  for (int w = 0; w < W; ++w) {
    double rho = 0, jx = 0, jy = 0, jz = 0;
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) {
      rho += b.f[i][w];
      jx += lattice::c[i][0] * b.f[i][w];
      jy += lattice::c[i][1] * b.f[i][w];
      jz += lattice::c[i][2] * b.f[i][w];
    }
    if constexpr (forced) {
      jx += 0.5 * b.force[0][w];
      jy += 0.5 * b.force[1][w];
      jz += 0.5 * b.force[2][w];
    }
    const double inv = 1.0 / rho;
    m.rho[w] = rho, m.ux[w] = jx * inv, m.uy[w] = jy * inv, m.uz[w] = jz * inv;
  }
  return m;
}

// Local tau of every cell of a block. Power-law: the forcing-corrected
// non-equilibrium stress (vectorised over the block), then the tabulated solve.
template <class Var, int W>
inline void block_tau(const Block<W>& b, const BlockMoments<W>& m, const CollisionParams& p,
                      const PowerLawTau& power_law_tau, double tau[W]) {
  if constexpr (Var::viscosity == Viscosity::newtonian) {
    for (int w = 0; w < W; ++w) tau[w] = p.tau;
  } else {
    double P[W];
#pragma omp simd
    for (int w = 0; w < W; ++w) {
      double pi[6];
      noneq_stress_of<Var::forced>(b, m, w, pi);
      P[w] = shear_rate_times_tau(pi, m.rho[w]);
    }
    for (int w = 0; w < W; ++w) tau[w] = power_law_tau(P[w]);
  }
}

// BGK with Guo forcing (eq. 17-18):
// f_i <- f_i - (f_i - f_i^eq)/tau + (1 - 1/(2 tau)) w_i [3(c_i - u) + 9 (c_i.u) c_i].F
template <bool forced, int W>
[[gnu::always_inline]] inline void collide_bgk(Block<W>& b, const BlockMoments<W>& m, const double tau[W]) {
#pragma omp simd
  for (int w = 0; w < W; ++w) {
    const double omega = 1.0 / tau[w];
    const double ux = m.ux[w], uy = m.uy[w], uz = m.uz[w], rho = m.rho[w];
    const double uu = 1.5 * (ux * ux + uy * uy + uz * uz);
    double uF = 0, Fx = 0, Fy = 0, Fz = 0;
    if constexpr (forced) {
      Fx = b.force[0][w], Fy = b.force[1][w], Fz = b.force[2][w];
      uF = ux * Fx + uy * Fy + uz * Fz;
    }
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) {
      const auto& c = lattice::c[i];
      const double cu = c[0] * ux + c[1] * uy + c[2] * uz;
      const double feq = lattice::w[i] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - uu);
      double fi = b.f[i][w] + omega * (feq - b.f[i][w]);
      if constexpr (forced) {
        const double cF = c[0] * Fx + c[1] * Fy + c[2] * Fz;
        fi += (1.0 - 0.5 * omega) * lattice::w[i] * (3.0 * (cF - uF) + 9.0 * cu * cF);
      }
      b.f[i][w] = fi;
    }
  }
}

// MRT with forcing (eq. 20-24): f <- f + M^-1 [ -S (m - m^eq) + (I - S/2) M Fbar ].
// m^eq uses 1/rho (ERRATA), so MRT with every rate 1/tau is BGK exactly.
template <bool forced, int W>
[[gnu::always_inline]] inline void collide_mrt(Block<W>& b, const BlockMoments<W>& cm, const double tau[W],
                        const CollisionParams& p) {
  using lattice::M;
  using lattice::M_inverse;
  double dm[Q][W];
#pragma GCC unroll 19
  for (int r = 0; r < Q; ++r) {
#pragma omp simd
    for (int w = 0; w < W; ++w) {
      double s = 0;
#pragma GCC unroll 19
      for (int i = 0; i < Q; ++i) s += M[r][i] * b.f[i][w];
      dm[r][w] = s;
    }
  }
  // Rates per cell: s_nu = 1/tau; "magic" relaxes every odd non-conserved
  // moment (q and m) at the rate that makes Lambda = 3/16, as a TRT would,
  // so the bounce-back wall is exactly half-way for any tau.
  double s_nu[W], s_q[W], s_m[W];
  for (int w = 0; w < W; ++w) s_nu[w] = 1.0 / tau[w];
  if (p.mrt_magic) {
    for (int w = 0; w < W; ++w) s_q[w] = s_m[w] = lattice::MrtRates::magic_s_q(tau[w]);
  } else {
    for (int w = 0; w < W; ++w) s_q[w] = p.mrt.s_q, s_m[w] = p.mrt.s_m;
  }
  const double s_e = p.mrt.s_e, s_eps = p.mrt.s_eps, s_pi = p.mrt.s_pi;
#pragma omp simd
  for (int w = 0; w < W; ++w) {
    const double rho = cm.rho[w];
    const double jx = rho * cm.ux[w], jy = rho * cm.uy[w], jz = rho * cm.uz[w];
    const double ir = 1.0 / rho;
    const double jj = (jx * jx + jy * jy + jz * jz) * ir;
    const double pxx3 = (2 * jx * jx - jy * jy - jz * jz) * ir;
    const double pww = (jy * jy - jz * jz) * ir;
    const double sq = s_q[w], sm = s_m[w], sn = s_nu[w];
    // -S (m - m^eq), row by row (m^eq with 1/rho, ERRATA eq. 22).
    dm[0][w] = 0;
    dm[1][w] = -s_e * (dm[1][w] - (-11 * rho + 19 * jj));
    dm[2][w] = -s_eps * (dm[2][w] - (3 * rho - 5.5 * jj));
    dm[3][w] = -(dm[3][w] - jx);
    dm[4][w] = -sq * (dm[4][w] + 2.0 / 3 * jx);
    dm[5][w] = -(dm[5][w] - jy);
    dm[6][w] = -sq * (dm[6][w] + 2.0 / 3 * jy);
    dm[7][w] = -(dm[7][w] - jz);
    dm[8][w] = -sq * (dm[8][w] + 2.0 / 3 * jz);
    dm[9][w] = -sn * (dm[9][w] - pxx3);
    dm[10][w] = -s_pi * (dm[10][w] + 0.5 * pxx3);
    dm[11][w] = -sn * (dm[11][w] - pww);
    dm[12][w] = -s_pi * (dm[12][w] + 0.5 * pww);
    dm[13][w] = -sn * (dm[13][w] - jx * jy * ir);
    dm[14][w] = -sn * (dm[14][w] - jy * jz * ir);
    dm[15][w] = -sn * (dm[15][w] - jx * jz * ir);
    dm[16][w] = -sm * dm[16][w];
    dm[17][w] = -sm * dm[17][w];
    dm[18][w] = -sm * dm[18][w];
    if constexpr (forced) {
      // + (I - S/2) M Fbar, M Fbar in moment space (ERRATA eq. 20/24).
      const double ux = cm.ux[w], uy = cm.uy[w], uz = cm.uz[w];
      const double Fx = b.force[0][w], Fy = b.force[1][w], Fz = b.force[2][w];
      const double uF = ux * Fx + uy * Fy + uz * Fz;
      const double p3 = 2 * (2 * ux * Fx - uy * Fy - uz * Fz);
      const double pw = 2 * (uy * Fy - uz * Fz);
      dm[1][w] += (1 - 0.5 * s_e) * 38 * uF;
      dm[2][w] += (1 - 0.5 * s_eps) * -11 * uF;
      dm[3][w] += 0.5 * Fx;
      dm[4][w] += (1 - 0.5 * sq) * (-2.0 / 3 * Fx);
      dm[5][w] += 0.5 * Fy;
      dm[6][w] += (1 - 0.5 * sq) * (-2.0 / 3 * Fy);
      dm[7][w] += 0.5 * Fz;
      dm[8][w] += (1 - 0.5 * sq) * (-2.0 / 3 * Fz);
      dm[9][w] += (1 - 0.5 * sn) * p3;
      dm[10][w] += (1 - 0.5 * s_pi) * (-0.5 * p3);
      dm[11][w] += (1 - 0.5 * sn) * pw;
      dm[12][w] += (1 - 0.5 * s_pi) * (-0.5 * pw);
      dm[13][w] += (1 - 0.5 * sn) * (ux * Fy + uy * Fx);
      dm[14][w] += (1 - 0.5 * sn) * (uy * Fz + uz * Fy);
      dm[15][w] += (1 - 0.5 * sn) * (ux * Fz + uz * Fx);
    }
  }
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) {
#pragma omp simd
    for (int w = 0; w < W; ++w) {
      double d = 0;
#pragma GCC unroll 19
      for (int r = 0; r < Q; ++r) d += M_inverse[i][r] * dm[r][w];
      b.f[i][w] += d;
    }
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
  if constexpr (Var::collision == Collision::bgk)
    collide_bgk<Var::forced>(b, m, tau);
  else
    collide_mrt<Var::forced>(b, m, tau, p);
}

// Single-cell form.
template <class Var>
inline void collide_cell(double* f, const double* force, const CollisionParams& p,
                         const PowerLawTau& power_law_tau) {
  Block<1> b;
  for (int i = 0; i < Q; ++i) b.f[i][0] = f[i];
  for (int a = 0; a < 3; ++a) b.force[a][0] = Var::forced ? force[a] : 0.0;
  collide_block<Var>(b, p, power_law_tau);
  for (int i = 0; i < Q; ++i) f[i] = b.f[i][0];
}

}  // namespace biofsi::lbm
