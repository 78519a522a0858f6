#pragma once
// Sums with the lattice's constant coefficients (c_i components, the MRT
// matrix), keeping only the terms that are not zero. The compiler may not drop
// 0 * x or turn x + 0 into x by itself (IEEE signed zeros, NaN), so a plain
// sum over all 19 directions does every multiply and add; once the loops are
// unrolled, the coefficients below are compile-time constants and the branches
// vanish.
#include "lattice/d3q19.hpp"

namespace biofsi::lattice {

// acc += coefficient * v, for a constant coefficient (0: nothing, +-1: an add).
template <class T>
[[gnu::always_inline]] inline void add_term(T& acc, double coefficient, const T& v) {
  if (coefficient == 1.0)
    acc += v;
  else if (coefficient == -1.0)
    acc -= v;
  else if (coefficient != 0.0)
    acc += coefficient * v;
}

// c_i . (x, y, z) with only the nonzero components of c_i (at most two in D3Q19).
template <class T>
[[gnu::always_inline]] inline T dot_c(int i, const T& x, const T& y, const T& z) {
  const T v[3] = {x, y, z};
  T sum{};
  bool first = true;
  for (int a = 0; a < 3; ++a) {
    const int ca = c[i][a];
    if (ca == 0) continue;
    const T term = ca > 0 ? v[a] : -v[a];
    sum = first ? term : sum + term;
    first = false;
  }
  return sum;
}

}  // namespace biofsi::lattice
