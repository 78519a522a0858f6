#include "app/describe.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "app/case_checks.hpp"
#include "app/wall_time.hpp"
#include "core/format.hpp"
#include "units/cost.hpp"
#include "units/describe.hpp"
#include "units/dimensionless.hpp"

namespace biofsi::app {
namespace {

// Four significant digits: the description is read, not parsed.
std::string g(double x) { return core::significant(x, 4); }

std::string interval(double a, double b) { return fmt::format("[{}, {}]", g(a), g(b)); }

// Two aligned columns: quantity, value.
class Table {
public:
  void add(std::string name, std::string value) { rows_.push_back({std::move(name), std::move(value)}); }
  void print(std::ostream& out) const {
    std::size_t width = 0;
    for (const auto& r : rows_) width = std::max(width, r.first.size());
    for (const auto& r : rows_)
      out << "  " << r.first << std::string(width - r.first.size() + 2, ' ') << r.second << "\n";
  }

private:
  std::vector<std::pair<std::string, std::string>> rows_;
};

bool power_law(const FluidCase& c) { return c.setup.viscosity == lbm::Viscosity::power_law; }

// The viscosity of Re and Wo: nu, or for the power-law fluid the viscosity
// at the characteristic shear rate u0/D, nu_c = m (u0/D)^(n-1), with which
// u0 D / nu_c is Re_PL of eq. 114.
double characteristic_viscosity(const FluidCase& c) {
  if (!power_law(c)) return lattice::viscosity_of_tau(c.setup.params.tau);
  const auto& pl = c.setup.params.power_law;
  if (!(c.reference.velocity > 0)) return pl.m;
  return pl.m * std::pow(c.reference.velocity / c.reference.length, pl.n - 1);
}

std::string faces_text(const FluidCase& c) {
  std::string text;
  for (int a = 0; a < 3; ++a) {
    const char* names[] = {"x", "y", "z"};
    const auto lo = boundary::to_string(c.setup.faces[2 * a].type),
               hi = boundary::to_string(c.setup.faces[2 * a + 1].type);
    if (!text.empty()) text += "; ";
    text += std::string(names[a]) + ": " + (lo == hi ? lo : lo + " / " + hi);
  }
  return text;
}

void add_model(Table& t, const io::Scene& scene, const FluidCase& c) {
  const auto& e = c.setup.extent;
  t.add("cells", std::to_string(e.nx) + " x " + std::to_string(e.ny) + " x " + std::to_string(e.nz) + " = " +
                     core::short_number(double(c.cells())));
  t.add("model", scene.choice("fluid.collision") + ", " + scene.choice("fluid.viscosity") + ", force " +
                     scene.choice("forcing.type"));
  t.add("faces", faces_text(c));
}

// Where nu = m gammadot^(n-1) leaves [nu(tau_min), nu(tau_max)] and is clamped.
void add_tau_bounds(Table& t, const FluidCase& c) {
  if (!power_law(c)) {
    t.add("tau", g(c.setup.params.tau) + " (nu = " + g(lattice::viscosity_of_tau(c.setup.params.tau)) + ")");
    return;
  }
  const auto& pl = c.setup.params.power_law;
  const double nu_lo = lattice::viscosity_of_tau(pl.tau_min), nu_hi = lattice::viscosity_of_tau(pl.tau_max);
  t.add("power law (eq. 108)", "nu = m gammadot^(n-1), m = " + g(pl.m) + ", n = " + g(pl.n));
  t.add("tau bounds", interval(pl.tau_min, pl.tau_max) + " -> nu in " + interval(nu_lo, nu_hi));
  if (pl.n != 1) {
    const double at_lo = std::pow(nu_lo / pl.m, 1 / (pl.n - 1)), at_hi = std::pow(nu_hi / pl.m, 1 / (pl.n - 1));
    // Shear thinning reaches tau_min at high shear, thickening at low shear.
    const std::string lo_side = pl.n < 1 ? "gammadot > " : "gammadot < ", hi_side = pl.n < 1 ? " or < " : " or > ";
    t.add("clamped where", lo_side + g(at_lo) + " (tau_min)" + hi_side + g(at_hi) + " (tau_max)");
  }
}

// The steady plane channel the force drives: the wall shear rate from the
// force balance sigma_w = a D / 2 = rho nu(gammadot_w) gammadot_w, and its tau.
void add_channel_wall(Table& t, const FluidCase& c) {
  if (c.forcing.type == ForcingType::none) return;
  const double a = c.forcing.peak_magnitude() / c.reference_density, D = c.reference.length;
  const double m = power_law(c) ? c.setup.params.power_law.m : lattice::viscosity_of_tau(c.setup.params.tau);
  const double n = power_law(c) ? c.setup.params.power_law.n : 1.0;
  const double rate = std::pow(a * D / (2 * m), 1 / n);
  double tau = lattice::tau_of_viscosity(m * std::pow(rate, n - 1));
  if (power_law(c)) tau = std::clamp(tau, c.setup.params.power_law.tau_min, c.setup.params.power_law.tau_max);
  t.add("channel wall", "shear stress " + g(a * D / 2 * c.reference_density) + ", shear rate " + g(rate) + ", tau " +
                            g(tau) + " (steady plane channel, walls D apart)");
}

void add_numbers(Table& t, const io::Scene& scene, const FluidCase& c) {
  const auto& r = c.reference;
  const double nu = characteristic_viscosity(c), D = r.length, u0 = r.velocity;
  t.add("length D", g(D) + " cells" + (scene.real("reference.length") > 0 ? "" : " (domain.nz)"));
  t.add("velocity u0", g(u0) + " (" + r.velocity_source + ")");
  if (power_law(c)) {
    const auto& pl = c.setup.params.power_law;
    t.add("Re_PL = u0^(2-n) D^n / m", g(units::reynolds_power_law(u0, D, pl.m, pl.n)) + " (eq. 114)");
    t.add("nu_c = m (u0/D)^(n-1)", g(nu) + " (tau " + g(lattice::tau_of_viscosity(nu)) + "; Re = u0 D / nu_c = Re_PL)");
  } else {
    t.add("Re = u0 D / nu", g(units::reynolds(u0, D, nu)));
  }
  if (c.forcing.type == ForcingType::oscillating) {
    const double f = 1 / c.forcing.period;
    t.add("period", g(c.forcing.period) + " steps (" + g(double(c.run.steps) / c.forcing.period) + " periods run)");
    t.add(power_law(c) ? "Wo = D sqrt(2 pi f / nu_c)" : "Wo = D sqrt(2 pi f / nu)", g(units::womersley(D, f, nu)));
  }
  const double mach = u0 * std::sqrt(3.0);
  t.add("Ma = u0 / c_s", g(mach) + (mach > 0.1 ? " (above 0.1: compressibility error ~ Ma^2)" : ""));
  double prescribed = std::hypot(c.initial_velocity[0], c.initial_velocity[1], c.initial_velocity[2]);
  for (const auto& fc : c.setup.faces)
    if (boundary::reads_velocity(fc.type))
      prescribed = std::max(prescribed, std::hypot(fc.velocity[0], fc.velocity[1], fc.velocity[2]));
  t.add("Ma of prescribed speeds",
        g(prescribed * std::sqrt(3.0)) + " (initial and boundary; allowed <= " + g(max_prescribed_mach) + ")");
  const double viscous_time = D * D / nu;
  t.add("viscous time D^2/nu",
        g(viscous_time) + " steps (run.steps = " + g(double(c.run.steps) / viscous_time) + " of them)");
}

// Cell updates per second of the scene's own kernel variant and boundaries, measured now on at
// most 64^3 of its cells (the scene's box may not fit: describe only reads).
std::string measured_wall_time(const FluidCase& c, double cell_updates) {
  flow::FluidSetup probe = c.setup;
  auto& e = probe.extent;
  e.nx = std::min(e.nx, 64), e.ny = std::min(e.ny, 64), e.nz = std::min(e.nz, 64);
  flow::Fluid fluid(probe);
  fluid.initialize_uniform(1.0, {0.0, 0.0, 0.0});
  const double rate = double(e.cells()) * measure_steps_per_second([&] { fluid.step(); });
  return wall_time_estimate(cell_updates, rate, "cell updates",
                            fmt::format("this kernel on {} x {} x {} cells", e.nx, e.ny, e.nz));
}

void add_cost(Table& t, const FluidCase& c) {
  const auto& e = c.setup.extent;
  const auto cost = units::estimate_cost({e.nx, e.ny, e.nz}, double(c.run.steps), c.bytes_per_cell);
  t.add("steps", std::to_string(c.run.steps));
  t.add("cell updates", core::short_number(cost.cell_updates));
  t.add("wall time", measured_wall_time(c, cost.cell_updates));
  t.add("memory", core::short_number(cost.bytes) + " bytes (" + g(c.bytes_per_cell) +
                      " bytes/cell: 19 doubles with ghost layers + 5 output doubles; " +
                      core::short_number(units::physical_memory_bytes()) + " bytes here)");
}

void describe_si(const FluidCase& c, std::ostream& out) {
  const units::LatticeUnits& u = *c.units;
  units::FlowDescription flow;
  flow.length = u.to_si(c.reference.length, units::dim::length);
  flow.velocity = u.to_si(c.reference.velocity, units::dim::velocity);
  if (c.forcing.type == ForcingType::oscillating) flow.frequency = u.to_si(1 / c.forcing.period, units::dim::frequency);
  if (power_law(c)) {
    const auto& pl = c.setup.params.power_law;
    flow.power_law_n = pl.n;
    flow.consistency = u.to_si(pl.m, units::dim::power_law_consistency(pl.n));
  }
  const auto& e = c.setup.extent;
  flow.cells = {e.nx, e.ny, e.nz};
  flow.steps = double(c.run.steps);
  flow.bytes_per_cell = c.bytes_per_cell;
  out << "\nSI units ([units]; Re uses units.viscosity_m2s):\n" << units::describe(u, flow);
  if (c.forcing.type != ForcingType::none) {
    out << fmt::format("{:<29}{:<31}{}\n", "force density |F| (peak)",
                       g(u.to_si(c.forcing.peak_magnitude(), units::dim::force_density)) + " N/m^3",
                       g(c.forcing.peak_magnitude()));
  }
}

}  // namespace

void describe_case(const io::Scene& scene, const FluidCase& c, std::ostream& out) {
  scene.write_resolved(out);
  out << "\nlattice units (dx = dt = 1):\n";
  Table t;
  add_model(t, scene, c);
  add_tau_bounds(t, c);
  add_channel_wall(t, c);
  add_numbers(t, scene, c);
  add_cost(t, c);
  t.print(out);
  if (c.units) describe_si(c, out);
}

}  // namespace biofsi::app
