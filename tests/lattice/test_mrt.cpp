// The MRT matrix's symmetry under c -> -c (lattice/mrt.hpp).
#include <gtest/gtest.h>

#include <array>

#include "lattice/mrt.hpp"

// The inversion symmetry the MRT kernel's half-size transforms rely on (lattice/mrt.hpp).
TEST(MrtMatrix, RowsAreEvenOrOddUnderInversion) {
  using namespace biofsi::lattice;
  std::array<int, Q> seen{};
  seen[0] = 1;
  for (int i : pair_first) {
    ++seen[i];
    ++seen[opposite[i]];
  }
  for (int i = 0; i < Q; ++i) EXPECT_EQ(seen[i], 1) << "direction " << i << " in exactly one pair";
  int even = 0;
  for (int r = 0; r < Q; ++r) {
    even += even_row[r];
    const double sign = even_row[r] ? 1.0 : -1.0;
    for (int i = 0; i < Q; ++i) {
      EXPECT_EQ(M[r][opposite[i]], sign * M[r][i]) << "row " << r << ", direction " << i;
      EXPECT_EQ(M_inverse[opposite[i]][r], sign * M_inverse[i][r]) << "column " << r << ", direction " << i;
    }
  }
  EXPECT_EQ(even, 10);  // rho, e, eps, 3pxx, 3pixx, pww, piww, pxy, pyz, pxz
}
