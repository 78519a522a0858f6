#include "membrane/wlc_pow.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "membrane/geometry.hpp"

namespace biofsi::membrane {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("WlcPowParameters: " + what);
}

// The bracket of the WLC force, [1/(4(1-x)^2) - 1/4 + x].
double wlc_bracket(double x) { return 0.25 / ((1.0 - x) * (1.0 - x)) - 0.25 + x; }

// l^-m; the usual POW exponent m = 2 (Fedosov 2010) without pow(), which costs ~10% of a
// membrane force evaluation that runs cell.substeps times per DPD step.
double inverse_power(double l, double m) { return m == 2.0 ? 1.0 / (l * l) : std::pow(l, -m); }

void check_extension(double l, double l_max) {
  if (!(l < l_max))
    throw std::domain_error("WLC spring: length " + std::to_string(l) + " reached l_max = " + std::to_string(l_max) +
                            " (x = l/l_max must stay < 1)");
}

}  // namespace

void WlcPowParameters::validate() const {
  require(kBT > 0.0, "kBT = " + std::to_string(kBT) + " must be > 0");
  require(x0 > 0.0 && x0 < 1.0, "x0 = " + std::to_string(x0) + " must lie in (0, 1)");
  require(exponent_m > 1.0, "exponent_m = " + std::to_string(exponent_m) + " must be > 1");
  if (std::isnan(persistence_length))
    require(shear_modulus > 0.0,
            "shear_modulus = " + std::to_string(shear_modulus) + " must be > 0 when persistence_length is not given");
  else
    require(persistence_length > 0.0, "persistence_length = " + std::to_string(persistence_length) + " must be > 0");
}

double wlc_pow_tension(double l, double l_max, double persistence, double k_p, double m, double kBT) {
  check_extension(l, l_max);
  return kBT / persistence * wlc_bracket(l / l_max) - k_p * inverse_power(l, m);
}

double wlc_pow_energy(double l, double l_max, double persistence, double k_p, double m, double kBT) {
  check_extension(l, l_max);
  const double x = l / l_max;
  const double wlc = kBT * l_max / (4.0 * persistence) * (3.0 * x * x - 2.0 * x * x * x) / (1.0 - x);
  return wlc + k_p * l * inverse_power(l, m) / (m - 1.0);
}

double wlc_pow_stiffness(double l, double l_max, double persistence, double k_p, double m, double kBT) {
  check_extension(l, l_max);
  const double s = 1.0 - l / l_max;
  return kBT / (persistence * l_max) * (0.5 / (s * s * s) + 1.0) + m * k_p * inverse_power(l, m) / l;
}

double stress_free_power_coefficient(double l0, double x0, double persistence, double m, double kBT) {
  return std::pow(l0, m) * kBT / persistence * wlc_bracket(x0);
}

double wlc_pow_shear_modulus(double l0, double x0, double persistence, double k_p, double m, double kBT) {
  const double sqrt3 = std::sqrt(3.0), l_max = l0 / x0, s = 1.0 - x0;
  const double wlc = sqrt3 * kBT / (4.0 * persistence * l_max * x0) * (x0 / (2.0 * s * s * s) - 0.25 / (s * s) + 0.25);
  return wlc + sqrt3 * k_p * (m + 1.0) / (4.0 * std::pow(l0, m + 1.0));
}

double persistence_for_shear_modulus(double mu0, double l0, double x0, double m, double kBT) {
  const double k_p_unit = stress_free_power_coefficient(l0, x0, 1.0, m, kBT);
  return wlc_pow_shear_modulus(l0, x0, 1.0, k_p_unit, m, kBT) / mu0;
}

WlcPowSprings::WlcPowSprings(const TriangleMesh& mesh, const WlcPowParameters& parameters)
    : vertex_count_(mesh.vertex_count()), edges_(mesh.edges()), parameters_(parameters) {
  parameters_.validate();
  const auto& x = mesh.vertices();
  const double m = parameters_.exponent_m, x0 = parameters_.x0, kBT = parameters_.kBT;
  for (const auto& [i, j] : edges_) {
    const double l0 = (x.col(j) - x.col(i)).norm();
    const double p = std::isnan(parameters_.persistence_length)
                         ? persistence_for_shear_modulus(parameters_.shear_modulus, l0, x0, m, kBT)
                         : parameters_.persistence_length;
    l0_.push_back(l0);
    p_.push_back(p);
    k_p_.push_back(stress_free_power_coefficient(l0, x0, p, m, kBT));
  }
}

double WlcPowSprings::add_forces(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& forces) const {
  check_columns(x, forces, vertex_count_, "WlcPowSprings");
  const double m = parameters_.exponent_m, kBT = parameters_.kBT;
  double energy = 0.0;
  for (std::size_t s = 0; s < edges_.size(); ++s) {
    const auto [i, j] = edges_[s];
    const Eigen::Vector3d d = x.col(j) - x.col(i);
    const double l = d.norm(), l_max = l0_[s] / parameters_.x0;
    energy += wlc_pow_energy(l, l_max, p_[s], k_p_[s], m, kBT);
    const Eigen::Vector3d f = wlc_pow_tension(l, l_max, p_[s], k_p_[s], m, kBT) / l * d;
    forces.col(i) += f;
    forces.col(j) -= f;
  }
  return energy;
}

double WlcPowSprings::mean_rest_length() const {
  return std::accumulate(l0_.begin(), l0_.end(), 0.0) / static_cast<double>(l0_.size());
}

void WlcPowSprings::add_stiffness_bound(const Eigen::Matrix3Xd& x, Eigen::VectorXd& rows) const {
  const double kBT = parameters_.kBT, m = parameters_.exponent_m;
  for (std::size_t s = 0; s < edges_.size(); ++s) {
    const auto [i, j] = edges_[s];
    const double l = (x.col(j) - x.col(i)).norm(), l_max = l0_[s] / parameters_.x0;
    const double k = 2.0 * spring_block_row_bound(wlc_pow_stiffness(l, l_max, p_[s], k_p_[s], m, kBT),
                                                  wlc_pow_tension(l, l_max, p_[s], k_p_[s], m, kBT) / l);
    rows[i] += k;
    rows[j] += k;
  }
}

double WlcPowSprings::largest_extension(const Eigen::Matrix3Xd& x) const {
  double largest = 0.0;
  for (std::size_t s = 0; s < edges_.size(); ++s) {
    const auto [i, j] = edges_[s];
    largest = std::max(largest, (x.col(j) - x.col(i)).norm() * parameters_.x0 / l0_[s]);
  }
  return largest;
}

}  // namespace biofsi::membrane
