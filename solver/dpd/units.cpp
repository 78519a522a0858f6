#include "dpd/units.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace biofsi::dpd {

DpdUnits::DpdUnits(double length_m, double viscosity_pa_s, double energy_j)
    : length_(length_m), viscosity_(viscosity_pa_s), energy_(energy_j) {
  auto require = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("dpd: unit scale ") + name + " = " + std::to_string(v) +
                                  " is outside the allowed range (0, inf)");
  };
  require(length_m, "length"), require(viscosity_pa_s, "viscosity"), require(energy_j, "energy");
}

DpdUnits DpdUnits::table_6_1() {
  const double length = 1e-6, energy = 4.28e-21;
  const double time = 4.9e-5 / 2.5e-4;  // Table 6.1 time step: physical / simulation input
  return DpdUnits(length, time * energy / (length * length * length), energy);
}

double DpdUnits::scale(Dimension d) const {
  return std::pow(length_, d.length) * std::pow(time(), d.time) * std::pow(energy_, d.energy);
}

}  // namespace biofsi::dpd
