#include "adhesion/parameters.hpp"

#include "core/checks.hpp"

#include <cmath>
#include <stdexcept>

namespace biofsi::adhesion {

namespace {

void require(bool ok, std::string_view field, double value, std::string_view range) {
  require_in_range(ok, "adhesion", field, value, range);
}

bool non_negative(double v) { return v >= 0.0 && std::isfinite(v); }
bool positive(double v) { return v > 0.0 && std::isfinite(v); }

}  // namespace

void AdhesionParameters::validate() const {
  require(non_negative(k_on0), "k_on0", k_on0, "[0, inf)");
  require(non_negative(k_off0), "k_off0", k_off0, "[0, inf)");
  require(non_negative(sigma_on), "sigma_on", sigma_on, "[0, inf)");
  require(non_negative(sigma_off), "sigma_off", sigma_off, "[0, inf)");
  require(positive(d_on), "d_on", d_on, "(0, inf)");
  // A bond formed at d_off <= l < d_on would have to break in the next step.
  require(std::isfinite(d_off) && d_off >= d_on, "d_off", d_off, "[d_on, inf)");
  require(non_negative(spring_constant), "spring_constant", spring_constant, "[0, inf)");
  require(non_negative(rest_length), "rest_length", rest_length, "[0, inf)");
  require(positive(receptor_density), "receptor_density", receptor_density, "(0, inf)");
  require(positive(ligand_density), "ligand_density", ligand_density, "(0, inf)");
  require(positive(dt), "dt", dt, "(0, inf)");
  require(positive(kBT), "kBT", kBT, "(0, inf)");
  require(non_negative(bell_length), "bell_length", bell_length, "[0, inf)");
}

}  // namespace biofsi::adhesion
