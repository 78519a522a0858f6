#pragma once
// The D3Q19 MRT moment basis of d'Humieres et al. (2002), thesis eq. 20-23
// (the printed moment list is garbled, INTERPRETATIONS.md: LBM: MRT moment order and velocity
// order; the rows of M are, in order,
// rho, e, eps, jx, qx, jy, qy, jz, qz, 3pxx, 3pixx, pww, piww, pxy, pyz, pxz,
// mx, my, mz). Each row is a polynomial in the velocity components, so M is
// built from the formulas rather than typed in; a unit test compares it with
// the matrix printed in the thesis.
#include <array>

#include "lattice/d3q19.hpp"

namespace biofsi::lattice {

using Matrix19 = std::array<std::array<double, Q>, Q>;

constexpr double moment_polynomial(int row, int i) {
  const double x = c[i][0], y = c[i][1], z = c[i][2];
  const double c2 = x * x + y * y + z * z;
  switch (row) {
  case 0:
    return 1;
  case 1:
    return 19 * c2 - 30;
  case 2:
    return (21 * c2 * c2 - 53 * c2 + 24) / 2;
  case 3:
    return x;
  case 4:
    return (5 * c2 - 9) * x;
  case 5:
    return y;
  case 6:
    return (5 * c2 - 9) * y;
  case 7:
    return z;
  case 8:
    return (5 * c2 - 9) * z;
  case 9:
    return 3 * x * x - c2;
  case 10:
    return (3 * c2 - 5) * (3 * x * x - c2);
  case 11:
    return y * y - z * z;
  case 12:
    return (3 * c2 - 5) * (y * y - z * z);
  case 13:
    return x * y;
  case 14:
    return y * z;
  case 15:
    return x * z;
  case 16:
    return (y * y - z * z) * x;
  case 17:
    return (z * z - x * x) * y;
  case 18:
    return (x * x - y * y) * z;
  }
  return 0;
}

inline constexpr Matrix19 M = [] {
  Matrix19 m{};
  for (int r = 0; r < Q; ++r)
    for (int i = 0; i < Q; ++i) m[r][i] = moment_polynomial(r, i);
  return m;
}();

// The rows of M are orthogonal, so M^-1 = M^T diag(1/|row|^2).
inline constexpr Matrix19 M_inverse = [] {
  Matrix19 inv{};
  for (int r = 0; r < Q; ++r) {
    double norm2 = 0;
    for (int i = 0; i < Q; ++i) norm2 += M[r][i] * M[r][i];
    for (int i = 0; i < Q; ++i) inv[i][r] = M[r][i] / norm2;
  }
  return inv;
}();

// Inversion symmetry c -> -c of D3Q19: the rest population (direction 0) and nine pairs
// (i, opposite[i]). Each row of M is even (M[r][opposite i] = M[r][i]: density, energy,
// stresses) or odd (= -M[r][i], and M[r][0] = 0: momentum, heat fluxes, third order), and
// M^-1 = M^T diag(1/|row|^2) inherits it column by column. So an even moment needs only
// f_i + f_-i and the rest population, an odd one only f_i - f_-i, and back, f_i and f_-i
// are the sum and the difference of the even and odd parts of (M^-1 dm)_i: half the
// multiply-adds of the dense transforms (lbm/collision.hpp, collide_mrt).
static_assert(opposite[0] == 0, "direction 0 is the rest population");
inline constexpr std::array<int, 9> pair_first = [] {
  std::array<int, 9> first{};
  int k = 0;
  for (int i = 1; i < Q; ++i)
    if (i < opposite[i]) first[k++] = i;
  return first;
}();
inline constexpr std::array<bool, Q> even_row = [] {
  std::array<bool, Q> even{};
  for (int r = 0; r < Q; ++r) {
    even[r] = true;
    for (int i = 0; i < Q; ++i) even[r] = even[r] && M[r][opposite[i]] == M[r][i];
  }
  return even;
}();

// Relaxation rates of the thesis (after eq. 23; INTERPRETATIONS.md: LBM: MRT relaxation rates
// and the magic wall): conserved moments 1
// (needed with forcing), s1 = 1.19, s2 = s10 = s12 = 1.4, s4 = s6 = s8 = 1.2,
// s16..s18 = 1.98; the shear rates s9, s11, s13, s14, s15 = 1/tau are set per cell.
struct MrtRates {
  double s_e = 1.19, s_eps = 1.4, s_q = 1.2, s_pi = 1.4, s_m = 1.98;

  // The "magic" TRT-like choice Lambda = (1/s_nu - 1/2)(1/s_q - 1/2) = 3/16
  // puts the half-way bounce-back wall exactly half a cell out for any tau.
  // T: a double, or a pack of cells' values (lbm/pack.hpp).
  template <class T>
  static T magic_s_q(const T& tau) {
    return 1.0 / (0.5 + (3.0 / 16.0) / (tau - 0.5));
  }
};

// Shear moments (3pxx, pww, pxy, pyz, pxz) relaxed with 1/tau: rows 9, 11, 13, 14, 15.
inline constexpr std::array<int, 5> shear_rows = {9, 11, 13, 14, 15};

}  // namespace biofsi::lattice
