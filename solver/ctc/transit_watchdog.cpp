#include "ctc/transit_watchdog.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace biofsi::ctc {
namespace {

const char* type_name(int type) {
  switch (type) {
  case plasma:
    return "plasma";
  case wall:
    return "wall";
  case cytoplasm:
    return "cytoplasm";
  case vertex:
    return "membrane vertex";
  default:
    return "unknown";
  }
}

std::string place(const Vec3& x) { return fmt::format("({:.4g}, {:.4g}, {:.4g})", x.x(), x.y(), x.z()); }

}  // namespace

std::string step_and_time(const CtcSystem& system) {
  return fmt::format("t = {:g} (step {})", system.time(), system.step_count());
}

void TransitWatchdog::after_step() const {
  const dpd::Particles& p = system_.fluid().particles();
  double fastest = 0;
  std::size_t which = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    if (!p.frozen[i] && !(v2 <= fastest)) fastest = v2, which = i;  // a NaN speed is the fastest
  }
  const double dt = system_.parameters().fluid.dt, travel = std::sqrt(fastest) * dt;
  if (!(travel <= max_step_travel))
    throw std::runtime_error(fmt::format(
        "ctc: unstable at {}: a {} particle at {} moves at speed {:.4g}, {:.4g} r_c per step at fluid.dt = {:g} "
        "(the watchdog stops above {:g}, the step took {} membrane sub-steps): the forces blew up; lower fluid.dt "
        "or flow.force_density, or for a membrane vertex cell.substep_phase (now {:g})",
        step_and_time(system_), type_name(p.type[which]), place(system_.to_thesis(p.position(which))),
        std::sqrt(fastest), travel, dt, max_step_travel, system_.fluid().last_fast_substeps(),
        system_.parameters().cell.substep_phase));
}

void TransitWatchdog::after_sample(const CellSample& s) const {
  if (static_cast<int>(s.leaked.size()) <= max_leaks) return;
  const CtcSystem::Leak& first = s.leaked.front();
  throw std::runtime_error(fmt::format(
      "ctc: unstable at {}: {} particles on the wrong side of the membrane (the watchdog allows {}), the first a {} "
      "particle at {}, {:.3g} from the membrane: the membrane folded or a step moved it through the fluid; lower "
      "fluid.dt (leaks.csv lists them)",
      step_and_time(system_), s.leaked.size(), max_leaks, type_name(first.type), place(first.position),
      first.membrane_distance));
}

}  // namespace biofsi::ctc
