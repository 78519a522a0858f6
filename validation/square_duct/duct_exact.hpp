#pragma once
// Fully developed flow in a square duct driven by a body force (White, Viscous Fluid Flow,
// eq. 3-48, the rectangular duct with a = b): nu (u_yy + u_zz) = -g, u = 0 on the walls.
// With the walls at y, z = 0 and H and a = H/2, Y = y - a, Z = z - a, and the series of
// the "1" (the Fourier series of the plates' parabola, sum (-1)^((i-1)/2) cos(k Y) / i^3 =
// pi^3/32 (1 - Y^2/a^2)) summed in closed form:
//   u = g/(2 nu) (a^2 - Y^2) - (16 a^2 g / (nu pi^3)) sum_{i = 1, 3, 5, ...} (-1)^((i-1)/2)
//         cosh(k Z) / cosh(k a) cos(k Y) / i^3,   k = i pi / (2a).
// Dependency free: the Palabos side of the accuracy-cost benchmark includes it too.
#include <cmath>
#include <numbers>

namespace biofsi::validation::square_duct {

// u(y, z) of the duct of side H for g / nu = force / viscosity.
inline double exact_velocity(double y, double z, double H, double g_over_nu) {
  const double pi = std::numbers::pi, a = 0.5 * H, Y = y - a, Z = std::abs(z - a);
  double sum = 0;
  for (int i = 1;; i += 2) {
    const double k = i * pi / (2 * a);
    // cosh(k Z) / cosh(k a) without overflow; it falls as exp(-k (a - |Z|)).
    const double ratio = std::exp(k * (Z - a)) * (1 + std::exp(-2 * k * Z)) / (1 + std::exp(-2 * k * a));
    const double term = ratio / (double(i) * i * i);
    sum += (((i - 1) / 2) % 2 ? -term : term) * std::cos(k * Y);
    // Successive terms fall by at least exp(-pi (a - |Z|) / a), so the rest is below
    // term / (1 - exp(-pi (a - |Z|) / a)): at 1e-17 of the first term that is < 2e-15 of it
    // at the nodes half a cell from a wall for a <= 256; on the wall itself (no node sits
    // there) i stops at 20001, where the series is ~1e-9 short of its sum.
    if (term < 1e-17 || i > 20000) break;
  }
  return g_over_nu * (0.5 * (a * a - Y * Y) - 16 * a * a / (pi * pi * pi) * sum);
}

// u at the centre over g H^2 / nu (0.07367): sets the force for a given centre speed.
inline double centre_factor() { return exact_velocity(0.5, 0.5, 1.0, 1.0); }

}  // namespace biofsi::validation::square_duct
