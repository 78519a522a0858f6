#pragma once
// What chapter 4 measures on a cilium state and on a periodic cycle:
// per sample (Fig. 4.4-4.6) and per cycle (phase lags by a Fourier fit
// against the drive, stroke symmetry).
#include <string>
#include <vector>

#include "structure/filament.hpp"

namespace biofsi::cilium {

// One sample of the cilium, lengths scaled by L, angles in degrees,
// curvatures as kappa L, the tip angular speed in rad per drive period.
struct CiliumSample {
  double tip_deflection = 0, tip_angular_speed = 0, height = 0, basal_angle_deg = 0;
  double max_curvature = 0, mts_location = 0;
  double curvature_a = 0, curvature_b = 0, curvature_c = 0;  // sites at s = L/4, L/2, 3L/4 (Fig. 4.6a)
  int stretch_state = 1;  // 1 + number of sign changes of the curvature along s (Fig. 4.3)
};

// steps_per_period converts the lattice angular speed (rad/step) to rad/period.
CiliumSample sample_cilium(const structure::Filament& f, double steps_per_period);

// s(t) ~ a0 + R sin(w t - lag) over whole periods (t in periods, uniform samples):
// the lag behind the drive sin(w t), in degrees in (-180, 180].
double phase_lag_deg(const std::vector<double>& t, const std::vector<double>& s);

// Mirror symmetry of a stroke pair: max_t |s(t) + s(t + T/2)| / max |s| over one
// period of uniform samples (0 = forward and backward strokes mirror each other).
double stroke_asymmetry(const std::vector<double>& s);

}  // namespace biofsi::cilium
