#pragma once
// The flexible rope pendulum of thesis 3.2: L = 1, linear density 1, |g| = 10, no fluid,
// hinged top, free tip. Shared by check.cpp and write_reference.cpp.
#include <vector>

namespace biofsi::validation::pendulum {

constexpr double length = 1.0;
constexpr double density = 1.0;  // rho_d: no fluid, so the whole linear density
constexpr double gravity = 10.0;

// Fig. 3.2c: K_b = 0, theta = 0.01, compared with eq. 96 (time factor restored,
// INTERPRETATIONS.md: Pendulum: eq. 96 time factor).
constexpr double small_angle = 0.01;
constexpr double sample_interval = 0.005;  // also the "fluid step" given to advance()
constexpr double periods = 2.2;            // at least two periods, 5.2255 sqrt(L/g) each

// Fig. 3.2b: K_b = 1e-3, theta = 0.15 pi, one cycle.
constexpr double swing_bending = 1e-3;
constexpr double swing_angle = 0.15 * 3.14159265358979323846;
constexpr int swing_segments = 64;
constexpr double snapshot_interval = 0.05;

// K_s = 1e5 (rho g L = 10): stretch ~ 1e-4, an extensibility error two orders below the
// discretisation error at N_b = 1024 (checked by the K_s = 1e6 sensitivity row).
constexpr double stretching = 1e5;

inline std::vector<double> sample_times(double first_period) {
  std::vector<double> t;
  for (int k = 0; k * sample_interval <= periods * first_period + 1e-12; ++k) t.push_back(k * sample_interval);
  return t;
}

}  // namespace biofsi::validation::pendulum
