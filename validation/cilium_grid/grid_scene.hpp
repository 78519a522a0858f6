#pragma once
// The scene of the grid-independence study (thesis 3.4), shared by validate_cilium_grid and
// validate_cilium_equilibrium: the chapter 4 channel in steady flow at Re = 0.02 with one
// cilium (see cilium_grid/check.cpp for the choices), on a grid of n cells per cilium length
// with dt/dx fixed.
#include <cmath>

#include "cilium/channel.hpp"

namespace biofsi::validation::grid_scene {

constexpr int coarsest = 10;
constexpr double coarsest_tau = 0.8;
// The delta width held fixed in L across the grids, h = L / coarsest (one cell on the
// coarsest grid, 3 on N = 30).
constexpr double fixed_delta_width = 1.0 / coarsest;

inline cilium::PhysicalParameters steady_flow() {
  cilium::PhysicalParameters p;
  p.reynolds_peak = 0.02;
  p.womersley = 0.0;  // steady drive
  return p;
}

// min_delta_width: h >= this many L (Resolution::min_delta_width); 0 is the thesis rule.
inline cilium::Resolution grid(int n, double min_delta_width) {
  cilium::Resolution r;
  r.cells_per_length = n;
  r.tau = 0.5 + (coarsest_tau - 0.5) * n / coarsest;  // dt/dx fixed
  r.min_delta_width = min_delta_width;
  return r;
}

inline double signed_tip_deflection(const cilium::CiliumChannel& channel, int n) {
  return channel.filament().diagnostics().tip_deflection_signed / n;
}

// Viscous times H^2 / nu as fluid steps.
inline long steps_of(const cilium::CiliumChannel& channel, double viscous_times) {
  const double nu = channel.setup().units.lattice_viscosity(), h = channel.setup().extent.nz;
  return long(std::ceil(viscous_times * h * h / nu));
}

}  // namespace biofsi::validation::grid_scene
