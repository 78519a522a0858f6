#include "structure/hanging_chain.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gsl/gsl_sf_bessel.h>

namespace biofsi::structure {

HangingChainSeries::HangingChainSeries(double length, double gravity, double theta, double relative_tolerance)
    : length_(length), gravity_(std::abs(gravity)), theta_(theta) {
  if (!(std::isfinite(length) && length > 0))
    throw std::invalid_argument("HangingChainSeries: length = " + std::to_string(length) + " must be > 0");
  if (!(std::isfinite(gravity) && gravity != 0))
    throw std::invalid_argument("HangingChainSeries: |g| = " + std::to_string(gravity) + " must be > 0");
  if (!(relative_tolerance > 0 && relative_tolerance < 1))
    throw std::invalid_argument("HangingChainSeries: relative_tolerance = " + std::to_string(relative_tolerance) +
                                " must be in (0, 1)");
  const double amplitude = std::abs(theta * length);
  for (unsigned i = 1;; ++i) {
    const double z = gsl_sf_bessel_zero_J0(i);
    const double j1 = gsl_sf_bessel_J1(z);
    const double c = 4.0 * theta * length * gsl_sf_bessel_Jn(2, z) / (z * z * j1 * j1);
    zeros_.push_back(z);
    coefficients_.push_back(c);
    if (std::abs(c) < relative_tolerance * amplitude || amplitude == 0) break;
  }
}

double HangingChainSeries::displacement(double s, double t) const {
  const double depth = std::sqrt(std::max(0.0, (length_ - s) / length_));
  const double rate = 0.5 * std::sqrt(gravity_ / length_);
  double x = 0.0;
  // Smallest terms first, for a cleaner sum of many small numbers.
  for (std::size_t i = zeros_.size(); i-- > 0;) {
    const double shape = depth == 0.0 ? 1.0 : gsl_sf_bessel_J0(zeros_[i] * depth);
    x += coefficients_[i] * shape * std::cos(zeros_[i] * rate * t);
  }
  return x;
}

double HangingChainSeries::tip_displacement(double t) const { return displacement(length_, t); }

double HangingChainSeries::first_period() const {
  return 2.0 * M_PI / (0.5 * zeros_.front() * std::sqrt(gravity_ / length_));
}

}  // namespace biofsi::structure
