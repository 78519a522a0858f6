#include "analysis/wall_shear.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace biofsi::analysis {

std::array<double, 2> WallShearField::mean() const {
  double sx = 0, sy = 0;
  for (std::size_t k = 0; k < tx.size(); ++k) sx += tx[k], sy += ty[k];
  const double n = double(tx.size());
  return {sx / n + 0.0, sy / n + 0.0};  // + 0.0: no "-0" in the CSV files
}

double WallShearField::mean_magnitude() const {
  double s = 0;
  for (std::size_t k = 0; k < tx.size(); ++k) s += std::hypot(tx[k], ty[k]);
  return s / double(tx.size());
}

WallShearField wall_shear(const flow::Fluid& fluid, boundary::Face wall) {
  const auto& e = fluid.extent();
  if (wall != boundary::Face::zmin && wall != boundary::Face::zmax)
    throw std::invalid_argument("wall shear: only the z walls are supported, not " + boundary::to_string(wall));
  if (e.nz < 2) throw std::invalid_argument("wall shear: needs nz >= 2, nz = " + std::to_string(e.nz));
  const bool bottom = wall == boundary::Face::zmin;
  const int z0 = bottom ? 0 : e.nz - 1, z1 = bottom ? 1 : e.nz - 2;
  const double n_z = bottom ? 1.0 : -1.0;  // unit normal into the fluid
  constexpr int yz = 4, xz = 5;            // deviatoric_stress order: xx yy zz xy yz xz
  WallShearField f{e.nx, e.ny, std::vector<double>(std::size_t(e.nx) * e.ny),
                   std::vector<double>(std::size_t(e.nx) * e.ny)};
  for (int y = 0; y < e.ny; ++y)
    for (int x = 0; x < e.nx; ++x) {
      const auto s0 = fluid.deviatoric_stress(x, y, z0), s1 = fluid.deviatoric_stress(x, y, z1);
      // T = sigma n with n = (0, 0, n_z); its tangential part is (sigma_xz, sigma_yz) n_z.
      const std::size_t k = std::size_t(x) + std::size_t(e.nx) * y;
      f.tx[k] = n_z * (1.5 * s0[xz] - 0.5 * s1[xz]);
      f.ty[k] = n_z * (1.5 * s0[yz] - 0.5 * s1[yz]);
    }
  return f;
}

void OsiAccumulator::add(const WallShearField& field, double dt) {
  if (integral_tx_.empty()) {
    integral_tx_.assign(field.tx.size(), 0.0);
    integral_abs_tx_.assign(field.tx.size(), 0.0);
    integral_mag_.assign(field.tx.size(), 0.0);
  }
  if (field.tx.size() != integral_tx_.size()) throw std::invalid_argument("OSI accumulator: the wall changed size");
  for (std::size_t k = 0; k < field.tx.size(); ++k) {
    integral_tx_[k] += field.tx[k] * dt;
    integral_abs_tx_[k] += std::abs(field.tx[k]) * dt;
    integral_mag_[k] += std::hypot(field.tx[k], field.ty[k]) * dt;
  }
  duration_ += dt;
}

void OsiAccumulator::reset() { *this = OsiAccumulator{}; }

std::vector<double> OsiAccumulator::osi() const {
  std::vector<double> o(integral_tx_.size(), 0.5);
  for (std::size_t k = 0; k < o.size(); ++k)
    if (integral_abs_tx_[k] > 0) o[k] = 0.5 * (1.0 - std::abs(integral_tx_[k]) / integral_abs_tx_[k]);
  return o;
}

std::vector<double> OsiAccumulator::mean_tx() const {
  std::vector<double> m(integral_tx_.size());
  for (std::size_t k = 0; k < m.size(); ++k) m[k] = integral_tx_[k] / duration_;
  return m;
}

std::vector<double> OsiAccumulator::mean_magnitude() const {
  std::vector<double> m(integral_mag_.size());
  for (std::size_t k = 0; k < m.size(); ++k) m[k] = integral_mag_[k] / duration_;
  return m;
}

double OsiAccumulator::area_fraction_below(double threshold) const {
  const auto o = osi();
  double below = 0;
  for (double v : o) below += v < threshold ? 1.0 : 0.0;
  return o.empty() ? 0.0 : below / double(o.size());
}

}  // namespace biofsi::analysis
