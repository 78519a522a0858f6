// The pre-flight of `biofsi ctc` (ctc_checks.hpp). The bounds and why each is where it is:
//  * memory: the particle count from n x the volume of the tube and its wall layer, at
//    bytes_per_particle, against the memory this machine has available;
//  * u dt / r_c <= 0.1: a particle carried by the flow moves at most a tenth of the cutoff per
//    step (the quick chapter-6 profile's bound, chapter6/sweep.conf); beyond it the pair forces
//    are sampled too coarsely along a path and the run heats and breaks. u is the most the flow
//    can reach in this run, not the steady Poiseuille velocity: from rest the fluid accelerates
//    at most at a = f/(n m) (the walls only slow it), so within the transit length L and
//    run.max_time u <= min(f R^2/(4 eta), sqrt(2 a L), a t_max). The steady value is 257 for
//    Table 6.1 (f = 30, D = 14), which the flow would reach after R^2/(5.78 nu) = 18 time units,
//    longer than the transit: the transit velocity is the number that decides the step;
//  * omega dt / cell.max_substeps < 2: velocity Verlet is unstable above 2, and the adaptive
//    sub-cycling of the membrane and bond forces cannot take finer sub-steps than that;
//    omega is the stiffest vertex's frequency at rest (it only grows as springs stretch).
// The Mach number u / c_s is not refused: Table 6.1's own flow has Mach ~ 16 over its transit
// (a DPD fluid of a = 25, n = 3 has c_s = 4.0), the compressible inertial flow the chapter-6
// report describes; ctc-describe warns of it.
#include "app/ctc_checks.hpp"

#include <algorithm>
#include <cmath>

#include "core/format.hpp"
#include "dpd/viscosity.hpp"
#include "units/cost.hpp"

namespace biofsi::app {
namespace {

constexpr double max_step_travel = 0.1;
constexpr double max_fast_phase = 2.0;
// Measured: 149 MB resident for the 171258 particles of the curved Table 6.1 vessel (870 bytes
// each, the program included); 1000 leaves room for the neighbour list's growth.
constexpr double bytes_per_particle = 1000.0;
constexpr double wall_layer = 1.0;  // ctc/system.cpp: frozen wall particles in 0 <= phi < r_c
constexpr double groot_warren_alpha = 0.101;

using core::short_number;

double transit_length(const ctc::CtcParameters& p) { return p.run.transit_fraction * p.layout.centreline_length(); }

// The largest f for which the transit velocity stays within max_step_travel r_c per step.
double largest_force_density(const ctc::CtcParameters& p, const CtcEstimate& e) {
  const double u = max_step_travel / p.fluid.dt, R = 0.5 * p.layout.diameter, n = p.fluid.number_density;
  const double steady = 4.0 * e.viscosity * u / (R * R), accelerating = n * u * u / (2.0 * transit_length(p));
  return std::max({steady, accelerating, n * u / p.run.max_time});
}

// Blames the number density or the diameter, whichever is further above Table 6.1's, with the
// largest value of it that fits.
CtcRefusal memory_refusal(const ctc::CtcParameters& p, const CtcEstimate& e) {
  const ctc::CtcParameters standard;
  const double n = p.fluid.number_density, L = p.layout.centreline_length();
  const double most = e.memory / bytes_per_particle;
  const bool density = n / standard.fluid.number_density >= std::pow(p.layout.diameter / standard.layout.diameter, 2);
  const std::string allowed =
      density ? "fluid.number_density at most " + short_number(n * most / e.particles)
              : "vessel.diameter at most " + short_number(2.0 * (std::sqrt(most / (n * M_PI * L)) - wall_layer));
  return {density ? "fluid.number_density" : "vessel.diameter",
          "needs " + short_number(e.particles) + " particles (n pi (D/2 + 1)^2 x centreline length " + short_number(L) +
              "), about " + short_number(e.bytes) + " bytes at " + short_number(bytes_per_particle) +
              " per particle, more than the " + short_number(e.memory) +
              " bytes this machine has available (allowed: " + allowed + "): lower it"};
}

CtcRefusal step_refusal(const ctc::CtcParameters& p, const CtcEstimate& e) {
  return {"flow.force_density",
          "drives the flow to u = " + short_number(e.transit_velocity) +
              " over the transit (min of f R^2/(4 eta), sqrt(2 f L / n) and f t_max / n), u dt / r_c = " +
              short_number(e.step_travel) + " at fluid.dt = " + short_number(p.fluid.dt) + ", above " +
              short_number(max_step_travel) + " (allowed: f in [0, " + short_number(largest_force_density(p, e)) +
              "] at this dt): lower it or fluid.dt"};
}

CtcRefusal stiffness_refusal(const ctc::CtcParameters& p, const CtcEstimate& e) {
  const bool bond = e.fast.bond > e.fast.membrane;
  return {bond ? "adhesion.spring_constant" : "cell.shear_modulus",
          "makes the stiffest membrane vertex's frequency omega = " + short_number(e.fast.total) + " at rest (" +
              (bond ? "one bond spring: " + short_number(e.fast.bond) : "membrane: " + short_number(e.fast.membrane)) +
              "), so even cell.max_substeps = " + std::to_string(p.cell.max_substeps) +
              " sub-steps of fluid.dt = " + short_number(p.fluid.dt) + " give omega h = " + short_number(e.fast_phase) +
              " (allowed: below 2, where velocity Verlet is stable): lower it, raise cell.max_substeps or lower "
              "fluid.dt"};
}

}  // namespace

CtcEstimate estimate_ctc(const ctc::CtcParameters& p) {
  CtcEstimate e;
  const double n = p.fluid.number_density, R = 0.5 * p.layout.diameter, a = p.fluid.force_density / n;
  e.viscosity = dpd::fan_viscosity(0.5, p.fluid.friction, n, p.fluid.kBT, 1.0);
  e.sound_speed = std::sqrt(p.fluid.kBT + 2.0 * groot_warren_alpha * p.fluid.repulsion * n);
  e.steady_velocity = p.fluid.force_density * R * R / (4.0 * e.viscosity);
  e.transit_velocity = std::min({e.steady_velocity, std::sqrt(2.0 * a * transit_length(p)), a * p.run.max_time});
  e.step_travel = e.transit_velocity * p.fluid.dt;
  e.particles = n * M_PI * std::pow(R + wall_layer, 2) * p.layout.centreline_length();
  e.bytes = e.particles * bytes_per_particle;
  e.memory = units::available_memory_bytes();
  if (e.bytes <= e.memory) {  // the membrane's mesh is built only for a run that fits
    e.fast = ctc::cell_force_frequency_at_rest(p);
    e.fast_phase = e.fast.total * p.fluid.dt / p.cell.max_substeps;
  }
  return e;
}

std::vector<CtcRefusal> ctc_refusals(const ctc::CtcParameters& p, const CtcEstimate& e) {
  std::vector<CtcRefusal> out;
  if (!(e.bytes <= e.memory)) out.push_back(memory_refusal(p, e));
  if (!(e.step_travel <= max_step_travel)) out.push_back(step_refusal(p, e));
  if (!(e.fast_phase < max_fast_phase)) out.push_back(stiffness_refusal(p, e));
  return out;
}

void check_ctc_run(const io::Scene& scene, const ctc::CtcParameters& p) {
  const std::vector<CtcRefusal> refusals = ctc_refusals(p, estimate_ctc(p));
  if (!refusals.empty()) scene.fail(refusals.front().key, refusals.front().why);
}

}  // namespace biofsi::app
