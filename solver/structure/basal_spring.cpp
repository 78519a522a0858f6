#include "structure/basal_spring.hpp"

#include <cmath>

namespace biofsi::structure {

double BasalSpring::moment_per_angle(double theta, double length) const {
  return lever(length) * (k + alpha * std::abs(theta));
}

double BasalSpring::stiffness(double theta, double length) const {
  return lever(length) * (k + 2.0 * alpha * std::abs(theta));
}

double BasalSpring::energy(double theta, double length) const {
  const double a = std::abs(theta);
  return lever(length) * (0.5 * k * a * a + alpha * a * a * a / 3.0);
}

bool BasalSpring::is_restoring(double theta, double length) const { return moment(theta, length) * theta > 0.0; }

}  // namespace biofsi::structure
