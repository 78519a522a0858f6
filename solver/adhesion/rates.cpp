#include "adhesion/rates.hpp"

#include <cmath>

namespace biofsi::adhesion {

double on_rate(const AdhesionParameters& p, double length) {
  const double stretch = length - p.rest_length;
  return p.k_on0 * std::exp(-p.sigma_on * stretch * stretch / (2.0 * p.kBT));
}

double off_rate(const AdhesionParameters& p, double length) {
  const double stretch = length - p.rest_length;
  if (p.rupture_law == RuptureLaw::bell) {
    const double tension = p.spring_constant * std::abs(stretch);
    return p.k_off0 * std::exp(p.bell_length * tension / p.kBT);
  }
  return p.k_off0 * std::exp(p.sigma_off * stretch * stretch / (2.0 * p.kBT));
}

namespace {
// 1 - exp(-k dt) without cancellation for small k dt.
double event_probability(double rate, double dt) { return -std::expm1(-rate * dt); }
}  // namespace

double on_probability(const AdhesionParameters& p, double length) {
  return length < p.d_on ? event_probability(on_rate(p, length), p.dt) : 0.0;
}

double off_probability(const AdhesionParameters& p, double length) {
  return length < p.d_off ? event_probability(off_rate(p, length), p.dt) : 1.0;
}

double bond_energy(const AdhesionParameters& p, double length) {
  const double stretch = length - p.rest_length;
  return 0.5 * p.spring_constant * stretch * stretch;
}

Eigen::Vector3d bond_force_on_receptor(const AdhesionParameters& p, const Eigen::Vector3d& d) {
  const double length = d.norm();
  if (length == 0.0) return Eigen::Vector3d::Zero();
  return -p.spring_constant * (length - p.rest_length) / length * d;
}

}  // namespace biofsi::adhesion
