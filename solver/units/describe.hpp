#pragma once
// A plain-text summary of a flow set-up, printed by `biofsi describe` before a
// run: SI and lattice values side by side, Re, Wo, Ma, tau and the cost.
#include <array>
#include <optional>
#include <string>

#include "units/lattice_units.hpp"

namespace biofsi::units {

struct FlowDescription {
  double length;                       // characteristic length D, m
  double velocity;                     // reference (peak) velocity u0, m/s
  std::optional<double> frequency;     // oscillation frequency f, Hz (oscillating flows)
  std::optional<double> power_law_n;   // power-law index n (non-Newtonian flows) ...
  std::optional<double> consistency;   // ... and consistency m, m^2 s^(n-2) (eq. 108)
  std::array<long, 3> cells{1, 1, 1};  // domain size
  double steps = 0;                    // planned time steps
  double bytes_per_cell = 0;           // memory per cell of the chosen kernel
};

// One "name  SI value  lattice value" line per quantity, columns aligned.
std::string describe(const LatticeUnits& units, const FlowDescription& flow);

}  // namespace biofsi::units
