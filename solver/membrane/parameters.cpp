#include "membrane/parameters.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace biofsi::membrane {

void MembraneParameters::validate() const {
  const std::pair<const char*, double> moduli[] = {{"bending_stiffness", bending_stiffness},
                                                   {"global_area_modulus", global_area_modulus},
                                                   {"local_area_modulus", local_area_modulus},
                                                   {"volume_modulus", volume_modulus}};
  for (const auto& [name, value] : moduli)
    if (!(value >= 0.0))
      throw std::invalid_argument(std::string("MembraneParameters: ") + name + " = " + std::to_string(value) +
                                  " must be >= 0");
  if (!std::isnan(spontaneous_angle) && !(std::abs(spontaneous_angle) <= std::numbers::pi))
    throw std::invalid_argument("MembraneParameters: spontaneous_angle = " + std::to_string(spontaneous_angle) +
                                " must lie in [-pi, pi]");
  if (springs) wlc.validate();
}

}  // namespace biofsi::membrane
