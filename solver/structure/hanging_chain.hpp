#pragma once
// Small-angle swing of a hanging, perfectly flexible chain (K_b = 0) pivoted at its top
// and released at rest as a straight rope rotated by theta from the downward vertical:
// the analytic reference of thesis 3.2, eq. 96, with the time factor the printed
// equation lost (INTERPRETATIONS.md: Pendulum: eq. 96 time factor):
//
//   x(s,t) = sum_i (4 theta L / z_i^2) (J2(z_i) / J1(z_i)^2) J0(z_i sqrt((L - s)/L))
//                  cos((z_i / 2) sqrt(|g| / L) t),
//
// s from the pivot (s = L is the tip, where J0(0) = 1), z_i the zeros of J0 (GSL).
// The coefficients decay like i^-2.5, so many terms are needed: the series is summed
// until a term's coefficient falls below relative_tolerance * theta L.
#include <cstddef>
#include <vector>

namespace biofsi::structure {

class HangingChainSeries {
public:
  HangingChainSeries(double length, double gravity, double theta, double relative_tolerance = 1e-12);

  // Horizontal displacement of the point at arc length s (0 = pivot, L = tip) at time t.
  double displacement(double s, double t) const;
  double tip_displacement(double t) const;
  // First period 2 pi / omega_1 = (4 pi / z_1) sqrt(L / |g|) = 5.2255 sqrt(L / |g|).
  double first_period() const;
  std::size_t terms() const { return zeros_.size(); }

private:
  double length_, gravity_, theta_;
  std::vector<double> zeros_;         // z_i
  std::vector<double> coefficients_;  // 4 theta L J2(z_i) / (z_i^2 J1(z_i)^2)
};

}  // namespace biofsi::structure
