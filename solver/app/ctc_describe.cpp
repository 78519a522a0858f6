// `biofsi ctc-describe SCENE.ini`: a chapter-6 case in the physical and DPD units of Table
// 6.1 (solver/dpd/units.hpp), the fluid's viscosity, and the numbers that decide whether the
// case is resolved: Reynolds and Mach numbers of the steady flow and of the flow this run
// reaches, u dt, the bond spring's and the rates' dt, the memory; then a warning for each
// refusal of the pre-flight (ctc_checks.hpp). Writes nothing.
#include <cmath>

#include <fmt/format.h>
#include <omp.h>

#include "app/commands.hpp"
#include "app/ctc_checks.hpp"
#include "app/ctc_scene.hpp"
#include "app/wall_time.hpp"
#include "ctc/fluid_alone.hpp"
#include "dpd/units.hpp"

namespace biofsi::app {

namespace {

void row(const char* name, double dpd, const dpd::DpdUnits& u, dpd::Dimension d, const char* unit) {
  fmt::print("  {:<34} {:>12.6g}   {:>12.6g} {}\n", name, dpd, u.to_si(dpd, d), unit);
}

// What `biofsi ctc` would refuse, and the compressible flow it runs but warns of.
void print_warnings(const io::Scene& scene, const ctc::CtcParameters& p, const CtcEstimate& e) {
  for (const CtcRefusal& r : ctc_refusals(p, e))
    fmt::print("warning: biofsi ctc refuses this scene: key '{}' = '{}' {}\n", r.key, scene.value_text(r.key), r.why);
  if (e.transit_velocity > e.sound_speed)
    fmt::print("warning: the flow reaches Mach {:.3g} (u / c_s above 1: the DPD fluid is compressible here, as in "
               "Table 6.1's own case, reproductions/chapter6/README.md)\n",
               e.transit_velocity / e.sound_speed);
}

// The fluid alone timed now (20 000 particles, enough to run threaded) times the measured cost
// of the whole step over it (ctc/fluid_alone.hpp), for run.max_time (a transit may end earlier).
void print_wall_time(const ctc::CtcParameters& p, const CtcEstimate& e) {
  constexpr std::size_t probe = 20000;
  dpd::Simulation fluid = ctc::fluid_alone(p, probe);
  const double rate = double(fluid.particles().size()) * measure_steps_per_second([&] { fluid.step(); });
  const double ratio = omp_get_max_threads() > 1 ? ctc::step_over_fluid_more_threads : ctc::step_over_fluid_one_thread;
  const double steps = p.run.max_time / p.fluid.dt;
  fmt::print("  wall time up to run.max_time ({:.3g} steps): {}, x {:g} for the cell, walls and membrane\n", steps,
             wall_time_estimate(e.particles * steps * ratio, rate, "particle-steps",
                                fmt::format("the fluid alone, {} particles", probe)),
             ratio);
}

}  // namespace

int ctc_describe_command(const CommandLine& cl) {
  const io::Scene scene = io::Scene::load(ctc_scene_schema(), cl.scene, cl.overrides);
  const ctc::CtcParameters p = build_ctc_case(scene);
  const dpd::DpdUnits u = dpd::DpdUnits::table_6_1();
  namespace dim = dpd::dimension;
  fmt::print("biofsi ctc-describe {}: {} vessel\n", scene.file().string(), ctc::to_string(p.vessel));
  fmt::print("units: C_l = {:g} m, C_e = {:g} J, C_mu = {:.4g} Pa s, C_t = {:.4g} s (solver/dpd/units.hpp)\n\n",
             u.length(), u.energy(), u.viscosity(), u.time());
  fmt::print("  {:<34} {:>12}   {:>12}\n", "quantity", "DPD", "physical (SI)");
  row("vessel diameter D", p.layout.diameter, u, dim::length, "m");
  row("bend radii R1", p.layout.outer_bend_radius, u, dim::length, "m");
  row("bend radius R2", p.layout.middle_bend_radius, u, dim::length, "m");
  row("cell diameter d_c", p.cell.diameter, u, dim::length, "m");
  row("release height H0", p.cell.release_height, u, dim::length, "m");
  row("force density f", p.fluid.force_density, u, dim::force_density, "N/m^3");
  row("bending modulus K_b", p.cell.membrane.bending_stiffness, u, dim::energy, "J");
  row("shear modulus mu0", p.cell.membrane.wlc.shear_modulus, u, dim::tension, "N/m");
  row("global area constraint K_tot", p.cell.membrane.global_area_modulus, u, dim::tension, "N/m");
  row("local area constraint K_d", p.cell.membrane.local_area_modulus, u, dim::tension, "N/m");
  row("volume constraint K_v", p.cell.membrane.volume_modulus, u, dim::tension, "N/m");
  row("on rate k_on0", p.bonds.k_on0, u, dim::rate, "1/s");
  row("off rate k_off0", p.bonds.k_off0, u, dim::rate, "1/s");
  row("sigma_on", p.bonds.sigma_on, u, dim::tension, "N/m");
  row("sigma_off", p.bonds.sigma_off, u, dim::tension, "N/m");
  row("bond spring K_s", p.bonds.spring_constant, u, dim::tension, "N/m");
  row("d_on", p.bonds.d_on, u, dim::length, "m");
  row("receptor density n_r", p.bonds.receptor_density, u, dim::per_area, "1/m^2");
  row("ligand density n_l", p.bonds.ligand_density, u, dim::per_area, "1/m^2");
  row("time step dt", p.fluid.dt, u, dim::time, "s");

  const CtcEstimate e = estimate_ctc(p);
  const double n = p.fluid.number_density;
  row("viscosity eta (Fan et al.)", e.viscosity, u, dim::viscosity, "Pa s");
  fmt::print("  (measured by reverse Poiseuille flow: 1.62 for the Table 6.1 fluid, validation/dpd_viscosity)\n\n");

  // The steady Poiseuille flow of the driven tube, which the run approaches only over the
  // spin-up time, and the velocity the flow can reach in this run (app/ctc_checks.cpp), which
  // decides the time step and the compressibility of the DPD fluid (Groot & Warren 1997:
  // p = n kBT + alpha a n^2, alpha = 0.101, so c_s^2 = kBT + 2 alpha a n).
  const double R = 0.5 * p.layout.diameter, spin_up = R * R / (5.78 * e.viscosity / n);
  const dpd::Dimension velocity{1, -1, 0};
  fmt::print("steady flow (from rest it approaches this over R^2/(5.78 nu) = {:.3g} time units):\n", spin_up);
  row("centreline velocity f R^2/(4 eta)", e.steady_velocity, u, velocity, "m/s");
  fmt::print("  Reynolds number n u D / eta        {:>12.4g}   (with plasma's density 1000 kg/m^3: {:.3g})\n",
             n * e.steady_velocity * p.layout.diameter / e.viscosity,
             1000.0 * u.to_si(e.steady_velocity, velocity) * u.to_si(p.layout.diameter, dim::length) / 1.2e-3);
  fmt::print("  Mach number u / c_s (c_s = {:.3g})     {:>12.4g}\n", e.sound_speed, e.steady_velocity / e.sound_speed);
  fmt::print("flow in this run (from rest at f/n per unit time, over the transit length and run.max_time):\n");
  row("velocity reached u", e.transit_velocity, u, velocity, "m/s");
  fmt::print("  Mach number u / c_s                {:>12.4g}\n", e.transit_velocity / e.sound_speed);
  fmt::print("time step checks:\n");
  fmt::print("  u dt / r_c                         {:>12.4g}   (biofsi ctc refuses above 0.1)\n", e.step_travel);
  fmt::print("  sqrt(K_s) dt (bond spring)         {:>12.4g}   (velocity Verlet is stable below 2)\n",
             std::sqrt(p.bonds.spring_constant) * p.fluid.dt);
  fmt::print("  omega dt / cell.max_substeps       {:>12.4g}   (membrane and bonds at rest: refused from 2)\n",
             e.fast_phase);
  fmt::print("  k_on0 dt                           {:>12.4g}   (Monte Carlo probability per step, eq. 89)\n",
             p.bonds.k_on0 * p.fluid.dt);
  fmt::print("  particles {:.4g}, about {:.3g} bytes of the {:.3g} available\n", e.particles, e.bytes, e.memory);
  print_wall_time(p, e);
  print_warnings(scene, p, e);
  return exit_code::done;
}

}  // namespace biofsi::app
