#include "units/cost.hpp"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include "core/format.hpp"

namespace biofsi::units {

CostEstimate estimate_cost(std::array<long, 3> cells, double steps, double bytes_per_cell) {
  for (const long n : cells)
    if (n < 1) throw UnitsError("domain size " + std::to_string(n) + " cells is not allowed: need >= 1");
  if (!(steps >= 0)) throw UnitsError("step count " + core::short_number(steps) + " is not allowed: need >= 0");
  if (!(bytes_per_cell > 0))
    throw UnitsError("bytes per cell " + core::short_number(bytes_per_cell) + " is not allowed: need > 0");
  CostEstimate c;
  c.cells = cells;
  c.cell_count = static_cast<double>(cells[0]) * static_cast<double>(cells[1]) * static_cast<double>(cells[2]);
  c.steps = steps;
  c.cell_updates = c.cell_count * steps;
  c.bytes_per_cell = bytes_per_cell;
  c.bytes = c.cell_count * bytes_per_cell;
  return c;
}

double physical_memory_bytes() {
  return static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
}

double available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  double total = 0;
  for (std::string name; in >> name;) {
    double kib = 0;
    if (!(in >> kib)) break;
    if (name == "MemAvailable:") return kib * 1024.0;
    if (name == "MemTotal:") total = kib * 1024.0;
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return total > 0 ? total : physical_memory_bytes();
}

void check_tau(double tau, double tau_min) {
  if (!(tau > tau_min))
    throw UnitsError("relaxation time tau = " + core::significant(tau, 6) + " is too small: allowed (" +
                     core::significant(tau_min, 6) + ", inf); lattice viscosity (tau - 0.5)/3 = " +
                     core::short_number(lattice::viscosity_of_tau(tau)) + " (eq. 11)");
}

void check_mach(const LatticeUnits& units, double velocity, double mach_max) {
  const double ma = units.mach(velocity);
  if (!(ma <= mach_max))
    throw UnitsError("Mach number u/c_s = " + core::short_number(ma) + " exceeds the bound " +
                     core::short_number(mach_max) + " (u = " + core::short_number(velocity) +
                     " m/s = " + core::short_number(units.to_lattice(velocity, dim::velocity)) +
                     " lattice units, dx = " + core::short_number(units.dx()) +
                     " m, dt = " + core::short_number(units.dt()) + " s): lower dt (a smaller tau) or refine dx");
}

void check_memory(const CostEstimate& cost, std::optional<double> memory_budget) {
  const double budget = memory_budget.value_or(physical_memory_bytes());
  if (cost.bytes > budget)
    throw UnitsError("domain " + std::to_string(cost.cells[0]) + "x" + std::to_string(cost.cells[1]) + "x" +
                     std::to_string(cost.cells[2]) + " cells needs " + core::short_number(cost.bytes) +
                     " bytes, more than the " + core::short_number(budget) + " bytes of " +
                     (memory_budget ? "the memory budget" : "memory"));
}

}  // namespace biofsi::units
