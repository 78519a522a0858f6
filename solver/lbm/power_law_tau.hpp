#pragma once
// The local relaxation time of the power-law fluid (eq. 108-113) as a function of
// P = gammadot * tau, the quantity the populations give (collision.hpp):
// tau = 1/2 + 3 m gammadot^(n-1) with gammadot = P / tau, i.e. the root x = gammadot of
// g(x) = x/2 + 3 m x^n - P, clamped to [tau_min, tau_max].
//
// solve_power_law_tau is the reference: safeguarded Newton in ln x, 3-5 iterations of
// three transcendentals each. Called for every cell and step it makes power-law kernels
// 10-16x slower than Newtonian ones (make bench), so the kernel uses PowerLawTau: a cubic
// Hermite table of tau over ln P built once from the reference solve (values and exact
// slopes), evaluated with one log per cell (power-law / Newtonian 2.8-4x, make bench).
// The relative error of the viscosity (tau - 1/2)/3 it gives is
// at most 5e-10 for n in [0.3, 2] and tau in [0.5001, 1e6] with the default 2048
// intervals (tests/lbm/test_power_law_tau.cpp bounds it by 1e-8), far below the scheme's
// truncation error.
#include <cmath>
#include <vector>

#include "lbm/model.hpp"

namespace biofsi::lbm {

// The reference solve (the result is clamped to [tau_min, tau_max]; P <= 0 gives the
// zero-shear limit).
double solve_power_law_tau(double P, const PowerLaw& pl);

class PowerLawTau {
public:
  // Throws std::invalid_argument for m <= 0, n <= 0, tau_min <= 1/2 or tau_max <= tau_min.
  explicit PowerLawTau(const PowerLaw& pl, int intervals = 2048);

  double operator()(double P) const {
    if (!(P > P_lo_ && P < P_hi_)) return outside_table(P);  // P <= 0 and NaN too
    const double s = (std::log(P) - lnP_lo_) * inv_h_;
    const int k = std::min(static_cast<int>(s), intervals_ - 1);
    const double t = s - k, u = 1.0 - t;
    const Node& a = nodes_[k];
    const Node& b = nodes_[k + 1];
    // Cubic Hermite basis on [0, 1], slopes scaled by the interval h.
    return (a.tau * (1 + 2 * t) + a.slope_h * t) * u * u + (b.tau * (3 - 2 * t) - b.slope_h * u) * t * t;
  }

private:
  // The clamped limits beyond the table, or the reference solve where the table stops
  // short of them (|ln P| > 460).
  double outside_table(double P) const;

  struct Node {
    double tau;      // tau at ln P = lnP_lo + k h
    double slope_h;  // h * dtau/dlnP there
  };
  PowerLaw pl_;
  int intervals_ = 0;
  double P_lo_ = 0, P_hi_ = 0;                  // the table spans [P_lo, P_hi]
  double tau_lo_ = 0, tau_hi_ = 0;              // the clamped limits of tau for P -> 0 and P -> inf
  bool lo_clamped_ = true, hi_clamped_ = true;  // tau reaches its limit at P_lo / P_hi
  double lnP_lo_ = 0, inv_h_ = 0;
  std::vector<Node> nodes_;
};

}  // namespace biofsi::lbm
