#pragma once
// Shared set-ups of the filament tests: a swinging rope pendulum and a damped relaxation
// to a static state.
#include <cmath>

#include "structure/filament.hpp"

namespace biofsi::structure::testing {

// Unit length, bending stiffness and linear density; K_s = 1e3, a softening basal spring.
inline FilamentParameters unit_filament(int segments, BaseCondition base) {
  FilamentParameters p;
  p.segments = segments;
  p.length = 1.0;
  p.bending = 1.0;
  p.stretching = 1e3;
  p.excess_linear_density = 1.0;
  p.base = base;
  p.spring = BasalSpring{1.0, -0.5, SpringUnits::MomentPerRadian};
  return p;
}

// Hinged rope of length 1, linear density 1, hanging along -z under g = 10, released at
// rest from the axially pre-stretched straight line at angle theta towards +x.
inline FilamentParameters pendulum_parameters(int segments, double stretching, double bending) {
  FilamentParameters p;
  p.length = 1.0;
  p.segments = segments;
  p.stretching = stretching;
  p.bending = bending;
  p.excess_linear_density = 1.0;
  p.base = BaseCondition::Hinged;
  p.base_normal = -Eigen::Vector3d::UnitZ();
  p.reference_direction = Eigen::Vector3d::UnitX();
  return p;
}

inline Filament released_pendulum(const FilamentParameters& p, double theta, double g = 10.0) {
  const Eigen::Vector3d direction(std::sin(theta), 0.0, -std::cos(theta));
  Filament f(p, prestretched_configuration(p, direction, p.excess_linear_density * g * std::cos(theta)));
  f.set_uniform_external_force_density(Eigen::Vector3d(0.0, 0.0, -p.excess_linear_density * g));
  return f;
}

inline double total_energy(const Filament& f) {
  const auto d = f.diagnostics();
  return d.kinetic_energy + d.elastic_energy() + f.constant_force_potential();
}

// Runs the damped filament (p.damping > 0) until `duration` has passed.
inline void relax(Filament& f, double duration) {
  const double dt = f.stable_time_step();
  const auto steps = static_cast<long>(std::ceil(duration / dt));
  for (long k = 0; k < steps; ++k) f.step(dt);
}

}  // namespace biofsi::structure::testing
