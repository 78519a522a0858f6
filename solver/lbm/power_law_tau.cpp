#include "lbm/power_law_tau.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace biofsi::lbm {

double solve_power_law_tau(double P, const PowerLaw& pl) {
  if (!(P > 0)) return pl.n < 1 ? pl.tau_max : pl.tau_min;
  // Newton on h(y) = ln(x/2 + 3 m x^n) - ln P with y = ln x: h has slope
  // between min(n, 1) and max(n, 1), nearly constant, so a few iterations
  // from the smaller single-term root reach 1e-12.
  const double lnP = std::log(P), a = 3.0 * pl.m;
  double y = std::min(std::log(2.0 * P), (lnP - std::log(a)) / pl.n);
  for (int it = 0; it < 30; ++it) {
    const double x = std::exp(y), t1 = 0.5 * x, t2 = a * std::exp(pl.n * y);
    const double step = (std::log(t1 + t2) - lnP) * (t1 + t2) / (t1 + pl.n * t2);
    y -= step;
    if (std::abs(step) < 1e-12) break;
  }
  return std::clamp(P / std::exp(y), pl.tau_min, pl.tau_max);
}

namespace {

void require(bool ok, const char* key, double value, const char* range) {
  if (!ok)
    throw std::invalid_argument(std::string("power law: ") + key + " = " + std::to_string(value) + " is outside " +
                                range);
}

// ln P at which the unclamped tau equals `tau`: gammadot = ((tau - 1/2) / 3m)^(1/(n-1)).
double ln_P_at(double tau, const PowerLaw& pl) {
  return std::log((tau - 0.5) / (3.0 * pl.m)) / (pl.n - 1.0) + std::log(tau);
}

}  // namespace

PowerLawTau::PowerLawTau(const PowerLaw& pl, int intervals) : pl_(pl), intervals_(intervals) {
  require(pl.m > 0, "m", pl.m, "(0, inf)");
  require(pl.n > 0, "n", pl.n, "(0, inf)");
  require(pl.tau_min > 0.5, "tau_min", pl.tau_min, "(0.5, inf)");
  require(pl.tau_max > pl.tau_min, "tau_max", pl.tau_max, "(tau_min, inf)");
  require(intervals >= 2, "intervals", intervals, "[2, inf)");
  tau_lo_ = solve_power_law_tau(0.0, pl);        // the zero-shear limit
  tau_hi_ = pl.n < 1 ? pl.tau_min : pl.tau_max;  // the high-shear limit
  if (pl.n == 1.0) {                             // tau does not depend on P: no table, every P is outside it
    P_lo_ = P_hi_ = std::numeric_limits<double>::infinity();
    tau_lo_ = tau_hi_ = std::clamp(0.5 + 3.0 * pl.m, pl.tau_min, pl.tau_max);
    return;
  }
  // tau is monotone in P and reaches its limits at these two points; the table spans
  // them, cut at |ln P| = 460 (an n close to 1 pushes them towards overflow).
  constexpr double ln_P_limit = 460.0;
  const double lnP_lo = ln_P_at(tau_lo_, pl), lnP_hi = ln_P_at(tau_hi_, pl);
  lo_clamped_ = lnP_lo >= -ln_P_limit;
  hi_clamped_ = lnP_hi <= ln_P_limit;
  lnP_lo_ = std::max(lnP_lo, -ln_P_limit);
  const double lnP_end = std::min(lnP_hi, ln_P_limit);
  P_lo_ = std::exp(lnP_lo_);
  P_hi_ = std::exp(lnP_end);
  const double h = (lnP_end - lnP_lo_) / intervals;
  inv_h_ = 1.0 / h;
  nodes_.resize(intervals + 1);
  for (int k = 0; k <= intervals; ++k) {
    const double P = std::exp(k == intervals ? lnP_end : lnP_lo_ + k * h);
    const double tau = solve_power_law_tau(P, pl);
    // dtau/dlnP = tau dz/dlnP with z = ln tau = ln P - ln x, where dln x/dlnP = (t1 + t2) /
    // (t1 + n t2) at the root (t1 = x/2, t2 = 3 m x^n = P - t1): the slope inside the
    // clamp range, also at the two ends where the clamp begins.
    const double t1 = 0.5 * P / tau, t2 = P - t1;
    nodes_[k] = {tau, tau * (pl.n - 1.0) * t2 / (t1 + pl.n * t2) * h};
  }
}

double PowerLawTau::outside_table(double P) const {
  if (!(P > 0)) return tau_lo_;
  if (P >= P_hi_) return hi_clamped_ ? tau_hi_ : solve_power_law_tau(P, pl_);
  return lo_clamped_ ? tau_lo_ : solve_power_law_tau(P, pl_);
}

}  // namespace biofsi::lbm
