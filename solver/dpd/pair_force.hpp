#pragma once
// The DPD pair force F_ij = F^C + F^D + F^R along r_hat_ij (eq. 78-81; INTERPRETATIONS.md:
// DPD: conservative force, DPD: random force and weights):
//   F^C = a_ij q,  F^D = -gamma w_D (r_hat . v_ij),  F^R = sigma w_R xi_ij / sqrt(dt),
// q = 1 - r/r_c, w_D = w_R^2 = q^s, sigma^2 = 2 gamma kBT. Written once for a scalar
// (double) and for a block of pairs (Eigen arrays, the pair kernel). The weight is a
// functor so the kernel is specialised at compile time for each exponent (no branch or pow
// per pair for s = 1/2 and s = 2).
#include <cmath>

namespace biofsi::dpd {

// w_R(q) for s = 1/2 (thesis eq. 81, Fan et al. 2006): q^(1/4) as two square roots.
struct WeightHalf {
  template <class T>
  T operator()(const T& q) const {
    using std::sqrt;
    return T(sqrt(sqrt(q)));
  }
};
// w_R(q) for s = 2 (Groot & Warren 1997): q.
struct WeightGrootWarren {
  template <class T>
  T operator()(const T& q) const {
    return q;
  }
};
// w_R(q) = q^(s/2) for any other s.
struct WeightGeneral {
  double half_exponent;
  template <class T>
  T operator()(const T& q) const {
    using std::pow;
    return T(pow(q, half_exponent));
  }
};

struct PairCoefficients {
  double a = 0.0;
  double gamma = 0.0;
  double sigma_over_sqrt_dt = 0.0;  // sqrt(2 gamma kBT / dt)
};

// Magnitude F with F_ij = F r_hat_ij; q = 1 - r/r_c in [0, 1] (0 beyond the cut-off),
// rv = r_hat_ij . v_ij, xi the pair random number; T is double or an Eigen array.
template <class T, class Weight>
T pair_force_magnitude(const T& q, const T& rv, const T& xi, const T& a, const T& gamma, const T& sigma_over_sqrt_dt,
                       Weight weight) {
  const T wr = weight(q);
  return T(a * q - gamma * (wr * wr) * rv + sigma_over_sqrt_dt * wr * xi);
}

template <class Weight>
double pair_force_magnitude(double q, double rv, double xi, const PairCoefficients& c, Weight weight) {
  return pair_force_magnitude<double>(q, rv, xi, c.a, c.gamma, c.sigma_over_sqrt_dt, weight);
}

}  // namespace biofsi::dpd
