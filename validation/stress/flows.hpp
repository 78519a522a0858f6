#pragma once
// The two flows of the stress sweep, each run at one sweep point and compared
// with its analytic solution:
//  * channel: a body force between half-way bounce-back plates across z,
//    periodic along x and y (thesis 3.1, eq. 94-95), H = 16 cells, a 2 x 2
//    cross-section (1 x 1 would hide every mode that varies along the plates);
//    error = relative L2 of the cross-section mean u_x(z) against the parabola.
//  * shear wave: u_x = U sin(2 pi z / N) decaying in a periodic 1 x 1 x N box,
//    N = 32; error = |A(t) - U exp(-nu k^2 t)| / (U exp(-nu k^2 t)) for the
//    amplitude A of the sine mode, shape error = relative L2 of the rest.
#include <cmath>
#include <string>

#include "sweep.hpp"

namespace biofsi::stress {

struct PointResult {
  std::string status = "stable";  // stable | unstable | error (an exception: a bug, not physics)
  long failed_step = -1;          // unstable: step of the scan that caught it
  double error = NAN;             // stable: see above
  double shape_error = NAN;       // shear wave only
  long steps = 0;                 // steps run
  double run_length = NAN;        // steps in the flow's viscous time: H^2/nu or 1/(nu k^2)
  double seconds = 0;
  std::string detail;  // unstable: Instability::describe; error: the exception
};

inline constexpr int channel_height = 16;
inline constexpr int channel_side = 2;
inline constexpr int wave_length = 32;

// Run length of a point: its viscous time (H^2/nu, or 1/(nu k^2)) times the
// limits' multiple, capped at limits.max_steps.
long planned_steps(const SweepPoint& point, const SweepLimits& limits);
double planned_cell_updates(const SweepPoint& point, const SweepLimits& limits);

PointResult run_channel(const SweepPoint& point, const SweepLimits& limits);
PointResult run_shear_wave(const SweepPoint& point, const SweepLimits& limits);

// Runs the point's flow and times it; never throws (see PointResult::status).
PointResult run_point(const SweepPoint& point, const SweepLimits& limits);

}  // namespace biofsi::stress
