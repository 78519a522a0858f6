#pragma once
// The cross-key checks of a fluid scene (build_fluid_case runs them). Each
// failure is Scene::fail on the key at fault: one line with its value and
// what is allowed.
#include "app/fluid_case.hpp"
#include "boundary/faces.hpp"
#include "io/scene.hpp"

namespace biofsi::app {

// Which face conditions read which of their keys.
// True when the [units] section is given (check_keys_in_use made sure it is
// all four keys or none).
bool units_given(const io::Scene& scene);

// A key set to something other than its default where the rest of the scene
// makes it meaningless (fluid.power_law_n with viscosity = newtonian, a
// velocity on a periodic face, ...) is an error, not silently ignored. So is
// a [units] section with some keys missing.
void check_keys_in_use(const io::Scene& scene);

// Periodic faces in pairs, on-node faces >= 3 cells across, tau_min <
// tau_max, probes and profile inside the domain, prescribed speeds at
// Ma <= 0.3, memory, wall_shear needs walls at zmin and zmax.
void check_case(const io::Scene& scene, const FluidCase& c);

// The Mach bound of prescribed (initial and boundary) velocities.
inline constexpr double max_prescribed_mach = 0.3;

}  // namespace biofsi::app
