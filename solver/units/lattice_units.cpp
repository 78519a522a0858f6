#include "units/lattice_units.hpp"

#include <cmath>

#include "core/format.hpp"

namespace biofsi::units {
namespace {

std::string g(double x) { return core::significant(x, 6); }

void require_positive(const char* name, double value, const char* unit) {
  if (!(value > 0) || !std::isfinite(value))
    throw UnitsError(std::string(name) + " = " + g(value) + (*unit ? std::string(" ") + unit : "") +
                     " is not allowed: need a finite value > 0");
}

double dx_of(LengthScale length) {
  require_positive("reference length", length.metres, "m");
  require_positive("cells per reference length", length.cells, "cells");
  return length.metres / length.cells;
}

}  // namespace

LatticeUnits LatticeUnits::from_tau(LengthScale length, double viscosity, double density, double tau) {
  const double dx = dx_of(length);
  require_positive("viscosity nu", viscosity, "m^2/s");
  require_positive("density rho", density, "kg/m^3");
  if (!(tau > 0.5) || !std::isfinite(tau))
    throw UnitsError("relaxation time tau = " + g(tau) +
                     " is not allowed: need tau > 0.5 (nu = (tau - 0.5) c_s^2 dt, eq. 11, must be positive)");
  const double dt = lattice::viscosity_of_tau(tau) * dx * dx / viscosity;
  return LatticeUnits(dx, dt, density, viscosity, tau);
}

LatticeUnits LatticeUnits::from_mach(LengthScale length, double viscosity, double density, double velocity,
                                     double mach) {
  const double dx = dx_of(length);
  require_positive("viscosity nu", viscosity, "m^2/s");
  require_positive("density rho", density, "kg/m^3");
  require_positive("reference velocity", velocity, "m/s");
  require_positive("Mach number", mach, "");
  const double dt = mach * std::sqrt(cs2) * dx / velocity;
  const double tau = 0.5 + viscosity * dt / (cs2 * dx * dx);
  return LatticeUnits(dx, dt, density, viscosity, tau);
}

double LatticeUnits::scale(Dimension d) const {
  return std::pow(dx_, d.length) * std::pow(dt_, d.time) * std::pow(rho_ * dx_ * dx_ * dx_, d.mass);
}

double LatticeUnits::mach(double velocity) const { return to_lattice(velocity, dim::velocity) / std::sqrt(cs2); }

}  // namespace biofsi::units
