#include "cilium/parameters.hpp"

#include "core/checks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace biofsi::cilium {

namespace {
void require(bool ok, std::string_view name, double value, std::string_view range) {
  require_in_range(ok, "cilium", name, value, range);
}
int cells(double metres, double dx, const char* name) {
  const double n = metres / dx;
  const int rounded = int(std::lround(n));
  if (rounded < 4 || std::abs(n - rounded) > 1e-6 * n) {
    throw std::invalid_argument(
        fmt::format("cilium box: {} = {:g} cells is not a whole number >= 4 at this resolution", name, n));
  }
  return rounded;
}
}  // namespace

double PhysicalParameters::effective_alpha() const {
  switch (spring_quadratic) {
  case SpringQuadratic::as_printed:
    return spring_alpha;
  case SpringQuadratic::stiffening:
    return std::abs(spring_alpha);
  case SpringQuadratic::none:
    return 0.0;
  }
  return spring_alpha;
}

double PhysicalParameters::rho_d() const {
  const double area = std::numbers::pi * cilium_diameter * cilium_diameter / 4;
  switch (linear_density) {
  case LinearDensity::excess:
    return (cilium_density - fluid_density) * area;
  case LinearDensity::printed:
    return 8.72e-12;  // Table 4.1 as printed
  case LinearDensity::total:
    return cilium_density * area;
  }
  return 0;
}

double PhysicalParameters::peak_velocity() const { return reynolds_peak * viscosity / plate_distance; }

double PhysicalParameters::consistency() const {
  const double n = power_law_index, D = plate_distance;
  return std::pow(peak_velocity(), 2 - n) * std::pow(D, n) / reynolds_peak;  // eq. 114
}

double PhysicalParameters::drive_amplitude() const {
  const double n = power_law_index, u0 = peak_velocity(), D = plate_distance;
  if (!power_law()) return 8 * fluid_density * u0 * viscosity / (D * D);  // eq. 102
  // eq. 115 at the centre: u0 = (A / rho m)^(1/n) n/(n+1) (D/2)^((n+1)/n).
  return fluid_density * consistency() * std::pow(u0 * (n + 1) / n, n) / std::pow(D / 2, n + 1);
}

double PhysicalParameters::frequency() const {
  return womersley * womersley * viscosity / (2 * std::numbers::pi * plate_distance * plate_distance);
}

void PhysicalParameters::validate() const {
  for (auto [name, v] : {std::pair{"plate_distance", plate_distance},
                         {"cilium_length", cilium_length},
                         {"cilium_diameter", cilium_diameter},
                         {"spacing_x", spacing_x},
                         {"spacing_y", spacing_y},
                         {"fluid_density", fluid_density},
                         {"viscosity", viscosity},
                         {"bending", bending},
                         {"stretching", stretching},
                         {"reynolds_peak", reynolds_peak}})
    require(std::isfinite(v) && v > 0, name, v, "(0, inf)");
  require(std::isfinite(power_law_index) && power_law_index > 0, "power_law_index", power_law_index, "(0, inf)");
  require(std::isfinite(womersley) && womersley >= 0, "womersley", womersley, "[0, inf) (0 = steady)");
  require(cilium_density > fluid_density || linear_density != LinearDensity::excess, "cilium_density", cilium_density,
          "(fluid_density, inf) with the excess linear density (eq. 50 needs rho_d > 0)");
  require(cilium_length < 0.5 * plate_distance, "cilium_length", cilium_length,
          "(0, D/2): the cilium must fit below the symmetry plane");
}

LatticeSetup lattice_setup(const PhysicalParameters& p, const Resolution& r) {
  p.validate();
  require(r.cells_per_length >= 4, "cells_per_length", r.cells_per_length, "[4, inf)");
  require(r.tau > 0.5, "tau", r.tau, "(0.5, inf)");
  const auto u =
      units::LatticeUnits::from_tau({p.cilium_length, double(r.cells_per_length)}, p.viscosity, p.fluid_density, r.tau);
  LatticeSetup s{u, {}, 0, 0, 0, 1, lbm::Viscosity::newtonian, lbm::PowerLaw{}, structure::FilamentParameters{}};
  const double dx = u.dx();
  s.extent = {cells(p.spacing_x, dx, "L_d"), cells(p.spacing_y, dx, "W_d"),
              cells(0.5 * p.plate_distance, dx, "H_d = D/2")};
  s.drive_amplitude = u.to_lattice(p.drive_amplitude(), units::dim::force_density);
  s.peak_velocity = u.to_lattice(p.peak_velocity(), units::dim::velocity);
  s.period = p.womersley > 0 ? 1.0 / u.to_lattice(p.frequency(), units::dim::frequency) : 0.0;
  require(r.min_delta_width >= 0, "min_delta_width", r.min_delta_width, "[0, inf)");
  s.h = std::max({1.0, p.radius() / dx, r.min_delta_width * r.cells_per_length});
  if (p.power_law()) {
    s.viscosity = lbm::Viscosity::power_law;
    s.power_law.n = p.power_law_index;
    s.power_law.m = u.to_lattice(p.consistency(), units::dim::power_law_consistency(p.power_law_index));
  }

  auto& f = s.filament;
  f.length = r.cells_per_length;
  f.segments = r.cells_per_length;  // ds = dx
  f.stretching = u.to_lattice(p.stretching, units::dim::force);
  f.bending = u.to_lattice(p.bending, units::dim::bending_rigidity);
  f.excess_linear_density = u.to_lattice(p.rho_d(), {-1, 0, 1});
  f.base = structure::BaseCondition::RotationalSpring;
  f.spring_angle = structure::SpringAngle::AtWall;
  f.spring.units = p.spring_units;
  const units::Dimension spring_dim =
      p.spring_units == structure::SpringUnits::ForceAtLength ? units::dim::force : units::dim::energy;
  f.spring.k = u.to_lattice(p.spring_k, spring_dim);
  f.spring.alpha = u.to_lattice(p.effective_alpha(), spring_dim);
  // Centre of the bottom plate, on the half-way wall (z = -1/2).
  f.base_position = Eigen::Vector3d(0.5 * s.extent.nx, 0.5 * s.extent.ny, -0.5);
  f.base_normal = Eigen::Vector3d::UnitZ();
  f.reference_direction = Eigen::Vector3d::UnitX();  // the flow direction
  f.validate();
  return s;
}

}  // namespace biofsi::cilium
