#pragma once
// Kinetic-theory viscosity of a DPD fluid with w_D = (1 - r/r_c)^s (Fan et al., Phys.
// Fluids 18, 063102, 2006; INTERPRETATIONS.md: DPD: number density and viscosity):
//   eta = 3 m kBT (s+1)(s+2)(s+3) / (16 pi gamma r_c^3)
//       + 16 pi gamma n^2 r_c^5 / (5 (s+1)(s+2)(s+3)(s+4)(s+5)),
// the kinetic and the dissipative contribution. It ignores the conservative force, which
// adds a collisional part: measure eta (validation/dpd_viscosity) rather than trust it.
#include <cmath>

namespace biofsi::dpd {

inline double fan_viscosity(double s, double gamma, double density, double kBT, double rc, double mass = 1.0) {
  const double p3 = (s + 1) * (s + 2) * (s + 3);
  const double kinetic = 3.0 * mass * kBT * p3 / (16.0 * M_PI * gamma * rc * rc * rc);
  const double dissipative = 16.0 * M_PI * gamma * density * density * std::pow(rc, 5) / (5.0 * p3 * (s + 4) * (s + 5));
  return kinetic + dissipative;
}

}  // namespace biofsi::dpd
