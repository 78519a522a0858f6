#include "units/describe.hpp"

#include <algorithm>
#include <vector>

#include "core/format.hpp"
#include "units/cost.hpp"
#include "units/dimensionless.hpp"

namespace biofsi::units {
namespace {

// Four significant digits and the unit, if any.
std::string g(double x, const char* unit = "") { return core::significant(x, 4) + (*unit ? " " : "") + unit; }

struct Row {
  std::string name, si, lattice;
};

std::string aligned(const std::vector<Row>& rows) {
  std::size_t name_width = 0, si_width = 0;
  for (const auto& r : rows)
    name_width = std::max(name_width, r.name.size()), si_width = std::max(si_width, r.si.size());
  std::string out;
  for (const auto& r : rows) {
    std::string line = r.name + std::string(name_width - r.name.size() + 2, ' ') + r.si;
    if (!r.lattice.empty()) line += std::string(si_width - r.si.size() + 2, ' ') + r.lattice;
    out += line + "\n";
  }
  return out;
}

}  // namespace

std::string describe(const LatticeUnits& u, const FlowDescription& flow) {
  const auto lattice = [&](double si, Dimension d, const char* unit = "") { return g(u.to_lattice(si, d), unit); };
  std::vector<Row> rows = {
      {"quantity", "SI", "lattice"},
      {"dx", g(u.dx(), "m"), "1"},
      {"dt", g(u.dt(), "s"), "1"},
      {"density rho", g(u.density(), "kg/m^3"), "1"},
      {"viscosity nu", g(u.viscosity(), "m^2/s"), g(u.lattice_viscosity())},
      {"tau", "", g(u.tau())},
      {"length D", g(flow.length, "m"), lattice(flow.length, dim::length, "cells")},
      {"velocity u0", g(flow.velocity, "m/s"), lattice(flow.velocity, dim::velocity)},
  };
  const double A = pressure_gradient_amplitude(u.density(), flow.velocity, u.viscosity(), flow.length);
  rows.push_back({"Re = u0 D / nu", g(reynolds(flow.velocity, flow.length, u.viscosity())), ""});
  if (flow.frequency) {
    const double f = *flow.frequency;
    rows.push_back({"frequency f", g(f, "Hz"), lattice(f, dim::frequency)});
    rows.push_back({"period 1/f", g(1 / f, "s"), lattice(1 / f, dim::time, "steps")});
    rows.push_back({"Wo = D sqrt(2 pi f / nu)", g(womersley(flow.length, f, u.viscosity())), ""});
    rows.push_back({"dp/dx amplitude A (eq. 102)", g(A, "Pa/m"), lattice(A, dim::pressure_gradient)});
  }
  if (flow.power_law_n && flow.consistency) {
    const double n = *flow.power_law_n, m = *flow.consistency;
    rows.push_back({"power-law n", g(n), ""});
    rows.push_back({"consistency m", g(m, "m^2 s^(n-2)"), lattice(m, dim::power_law_consistency(n))});
    rows.push_back({"Re_PL = u0^(2-n) D^n / m", g(reynolds_power_law(flow.velocity, flow.length, m, n)), ""});
  }
  rows.push_back({"Ma = u0 / c_s", "", g(u.mach(flow.velocity))});
  const CostEstimate cost = estimate_cost(flow.cells, flow.steps, flow.bytes_per_cell > 0 ? flow.bytes_per_cell : 1);
  const std::string cells = std::to_string(flow.cells[0]) + " x " + std::to_string(flow.cells[1]) + " x " +
                            std::to_string(flow.cells[2]) + " = " + core::short_number(cost.cell_count);
  rows.push_back({"cells", cells, ""});
  rows.push_back({"steps", core::short_number(flow.steps) + " (" + g(flow.steps * u.dt(), "s") + ")", ""});
  rows.push_back({"cell updates", core::short_number(cost.cell_updates), ""});
  if (flow.bytes_per_cell > 0)
    rows.push_back(
        {"memory", core::short_number(cost.bytes) + " bytes (" + g(flow.bytes_per_cell) + " bytes/cell)", ""});
  return aligned(rows);
}

}  // namespace biofsi::units
