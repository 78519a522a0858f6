#pragma once
// The run-time choices of a fluid and the parameters the collision needs.
// The stream-collide kernel is compiled for every combination of
// {BGK, MRT} x {no force, uniform force, force field} x {Newtonian, power-law}
// (flow/fluid.cpp: pick_variant); a scene picks one at run time and pays only for what it uses.
#include <array>
#include <string>

#include "core/enum_names.hpp"
#include "lattice/mrt.hpp"

namespace biofsi::lbm {

enum class Collision { bgk, mrt };
enum class Forcing { none, uniform, field };
enum class Viscosity { newtonian, power_law };

// The names scenes, run records and kernel names use (core/enum_names.hpp).
constexpr std::array<core::Named<Collision>, 2> enum_table(Collision) {
  return {{{Collision::bgk, "bgk"}, {Collision::mrt, "mrt"}}};
}
constexpr std::array<core::Named<Forcing>, 3> enum_table(Forcing) {
  return {{{Forcing::none, "none"}, {Forcing::uniform, "uniform"}, {Forcing::field, "field"}}};
}
constexpr std::array<core::Named<Viscosity>, 2> enum_table(Viscosity) {
  return {{{Viscosity::newtonian, "newtonian"}, {Viscosity::power_law, "power_law"}}};
}
using core::to_string;

// Power-law fluid nu = m gammadot^(n-1) (eq. 108), in lattice units.
// tau is kept inside [tau_min, tau_max]: for n < 1 nu diverges where the shear
// rate vanishes (the channel centre), for n > 1 it vanishes there (INTERPRETATIONS.md:
// Power-law: bounds of the local tau).
struct PowerLaw {
  double m = 1.0 / 6.0;  // consistency index (lattice units, dx^2 dt^(n-2))
  double n = 1.0;        // power-law index
  double tau_min = 0.5 + 1e-3;
  double tau_max = 10.0;
};

struct CollisionParams {
  double tau = 1.0;                      // Newtonian relaxation time, nu = (tau - 1/2)/3 (eq. 11)
  PowerLaw power_law;                    // used when Viscosity::power_law
  lattice::MrtRates mrt;                 // non-hydrodynamic MRT rates (eq. 23)
  bool mrt_magic = false;                // s_q from Lambda = 3/16 instead of the thesis' 1.2
  std::array<double, 3> force{0, 0, 0};  // uniform force density (Forcing::uniform)
};

}  // namespace biofsi::lbm
