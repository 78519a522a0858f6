#pragma once
// The D3Q19 velocity set as constexpr data (thesis Fig. 2.1, eq. 10).
// The ordering follows the columns of the MRT matrix M printed in the thesis
// (after eq. 22), so that M below is exactly the thesis matrix: rest, the six
// faces (+x,-x,+y,-y,+z,-z), then the xy, xz and yz diagonals.
#include <array>
#include <cmath>
#include <cstddef>

namespace biofsi::lattice {

inline constexpr int Q = 19;
inline constexpr double cs2 = 1.0 / 3.0;  // speed of sound squared, c_s^2 = c^2/3

// Eq. 11 in lattice units (dx = dt = 1): nu = (tau - 1/2) c_s^2, and tau from nu.
constexpr double viscosity_of_tau(double tau) { return (tau - 0.5) * cs2; }
constexpr double tau_of_viscosity(double nu) { return 0.5 + nu / cs2; }
// Mach number of a lattice speed, Ma = |u| / c_s: compressibility errors grow like Ma^2.
inline double mach_number(double speed) { return speed / std::sqrt(cs2); }

inline constexpr std::array<std::array<int, 3>, Q> c = {{
    {0, 0, 0},                                       // 0
    {1, 0, 0}, {-1, 0, 0}, {0, 1, 0},  {0, -1, 0},   // 1-4
    {0, 0, 1}, {0, 0, -1},                           // 5-6
    {1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0},  // 7-10
    {1, 0, 1}, {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},  // 11-14
    {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1},  // 15-18
}};

// Exact weights (eq. 10): 1/3 rest, 1/18 faces, 1/36 diagonals.
inline constexpr std::array<double, Q> w = {1.0 / 3,  1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18,
                                            1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36,
                                            1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36};

constexpr int find_direction(int x, int y, int z) {
  for (int i = 0; i < Q; ++i)
    if (c[i][0] == x && c[i][1] == y && c[i][2] == z) return i;
  return -1;
}

// opposite[i]: the direction with c = -c_i (used by bounce-back and the AA pattern).
inline constexpr std::array<int, Q> opposite = [] {
  std::array<int, Q> o{};
  for (int i = 0; i < Q; ++i) o[i] = find_direction(-c[i][0], -c[i][1], -c[i][2]);
  return o;
}();

// mirror[axis][i]: direction i with its component along `axis` reversed
// (specular reflection at a symmetry plane, eq. 30).
inline constexpr std::array<std::array<int, Q>, 3> mirror = [] {
  std::array<std::array<int, Q>, 3> m{};
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < Q; ++i) {
      auto v = c[i];
      v[a] = -v[a];
      m[a][i] = find_direction(v[0], v[1], v[2]);
    }
  return m;
}();

static_assert(opposite[1] == 2 && opposite[7] == 10 && opposite[11] == 14 && opposite[15] == 18);
static_assert([] {
  for (int i = 0; i < Q; ++i)
    if (opposite[opposite[i]] != i || opposite[i] < 0) return false;
  return true;
}());

}  // namespace biofsi::lattice
