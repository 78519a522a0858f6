// The pre-flight of `biofsi cilium`: what the scene's numbers make of the lattice, checked
// before the run folder exists, as `biofsi run` checks a fluid scene. Each refusal names the
// key to change and the bound (exit 2).
#include "app/cilium_checks.hpp"

#include "app/fluid_case.hpp"
#include "core/format.hpp"
#include "lattice/d3q19.hpp"
#include "units/cost.hpp"

namespace biofsi::app {
namespace {

// The lattice Mach number of the drive's peak velocity u0 (eq. 101): the same bound as a fluid
// scene's prescribed speeds; far above it the run does not go unstable at once but the
// filament meets a compressible flow, and at Ma ~ 1 the coupling fails with an internal error.
constexpr double max_mach = 0.1;

void check_mach(const io::Scene& scene, const CiliumCase& c, const cilium::LatticeSetup& s) {
  const double mach = lattice::mach_number(s.peak_velocity);
  if (!(mach <= max_mach))
    scene.fail("flow.reynolds_peak",
               "gives the peak lattice velocity u0 = " + core::short_number(s.peak_velocity) +
                   ", Mach u0/c_s = " + core::short_number(mach) + ", above " + core::short_number(max_mach) +
                   " at resolution.cells_per_length = " + std::to_string(c.resolution.cells_per_length) +
                   " and fluid.tau = " + core::short_number(c.resolution.tau) +
                   " (u0 = Re nu / D in lattice units: it grows with tau and shrinks with the cells per "
                   "length): lower it, refine, or lower fluid.tau");
}

void check_tau(const io::Scene& scene, const CiliumCase& c) {
  try {
    units::check_tau(c.resolution.tau);
  } catch (const units::UnitsError& e) {
    scene.fail("fluid.tau", e.what());
  }
}

// Both channels live at once: the cilium's box and the reference column.
void check_memory(const io::Scene& scene, const CiliumCase& c, const cilium::LatticeSetup& s) {
  const auto& e = s.extent;
  const double bytes = fluid_memory_bytes(e) * (1.0 + 1.0 / (double(e.nx) * e.ny));
  try {
    units::check_memory(
        units::estimate_cost({e.nx, e.ny, e.nz}, s.period * c.control.max_periods, bytes / double(e.cells())));
  } catch (const units::UnitsError& error) {
    scene.fail("resolution.cells_per_length", std::string("is too fine for this machine: ") + error.what());
  }
}

}  // namespace

void check_cilium_run(const io::Scene& scene, const CiliumCase& c, const cilium::LatticeSetup& s) {
  check_tau(scene, c);
  check_mach(scene, c, s);
  check_memory(scene, c, s);
}

}  // namespace biofsi::app
